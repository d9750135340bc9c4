// tvr::BrickScan and tvr::LeapTraverser (ref/README.md sections 4 and 5).
// Twins of tvr_brick_scan and tvr_leap_traverser.
#include "tvr/leap_traverser.h"

#include <algorithm>

namespace tvr {

BrickMap BrickScan::run(const Volume& vol, uint32_t lb) {
  BrickMap m;
  m.lb = lb;
  const uint32_t b = 1u << lb;
  for (int i = 0; i < 3; ++i) m.bdims[i] = (uint32_t(vol.dims[i]) + b - 1) >> lb;
  const size_t n = size_t(m.bdims[0]) * m.bdims[1] * m.bdims[2];
  m.min.assign(n, 255);
  m.max.assign(n, 0);
  // Row by row; each row's voxels of one brick folded first, then into the brick.
  const size_t nx = size_t(vol.nx());
  for (int z = 0; z < vol.nz(); ++z)
    for (int y = 0; y < vol.ny(); ++y) {
      const uint8_t* row = vol.data.data() + nx * (size_t(y) + size_t(vol.ny()) * size_t(z));
      const size_t first = m.index(0, uint32_t(y) >> lb, uint32_t(z) >> lb);
      for (uint32_t bx = 0; bx < m.bdims[0]; ++bx) {
        const size_t x0 = size_t(bx) << lb, x1 = std::min(nx, x0 + b);
        uint8_t lo = 255, hi = 0;
        for (size_t x = x0; x < x1; ++x) {
          lo = std::min(lo, row[x]);
          hi = std::max(hi, row[x]);
        }
        m.min[first + bx] = std::min(m.min[first + bx], lo);
        m.max[first + bx] = std::max(m.max[first + bx], hi);
      }
    }
  return m;
}

namespace {
uint32_t cl(int32_t t) { return uint32_t(std::clamp(t, 0, 256)); }
}  // namespace

LeapTraverser::LeapTraverser(const FrameConfig& cfg, const TemplateGen& tpl, const BrickMap& bricks)
    : cfg_(cfg),
      tpl_(tpl),
      bricks_(bricks),
      k_axis_(cfg.k_axis),
      a_axis_((cfg.k_axis + 1) % 3),
      b_axis_((cfg.k_axis + 2) % 3),
      na_(int32_t(cfg.dims[a_axis_])),
      nb_(int32_t(cfg.dims[b_axis_])),
      nk_(int32_t(cfg.dims[k_axis_])),
      lb_(bricks.lb),
      lanes_(cfg.lanes) {
  alpha_prefix_[0] = 0;
  for (int v = 0; v < 256; ++v) alpha_prefix_[size_t(v) + 1] = alpha_prefix_[size_t(v)] + ((cfg.tf[size_t(v)] >> 24) > 0 ? 1 : 0);
}

LeapTraverser::Interval LeapTraverser::interval(const Bundle& bd) const {
  const int32_t i_lo = bd.i_lo, i_hi = bd.i_lo + int32_t(lanes_) - 1;
  const CrossTable& ca = tpl_.cross_a();
  const CrossTable& cb = tpl_.cross_b();
  uint32_t in_a, out_a, in_b, out_b;
  if (!cfg_.line_a.neg) {
    in_a = ca[cl(-i_hi)];
    out_a = ca[cl(na_ - i_lo)];
  } else {
    in_a = ca[cl(i_lo - (na_ - 1))];
    out_a = ca[cl(i_hi + 1)];
  }
  if (!cfg_.line_b.neg) {
    in_b = cb[cl(-bd.j)];
    out_b = cb[cl(nb_ - bd.j)];
  } else {
    in_b = cb[cl(bd.j - (nb_ - 1))];
    out_b = cb[cl(bd.j + 1)];
  }
  return {std::max(in_a, in_b), std::min(out_a, out_b)};
}

void LeapTraverser::begin(const Bundle& b) {
  bundle_ = b;
  const Interval iv = interval(b);
  s_ = iv.s_start;
  s_end_ = iv.s_end;
  run_end_ = s_;
  early_term_ = false;
  after_leap_ = false;
}

void LeapTraverser::fill(Beat& beat, uint32_t s) const {
  beat.s = s;
  beat.a_lo = bundle_.i_lo + tpl_.tpl_a()[s];
  beat.b = bundle_.j + tpl_.tpl_b()[s];
  beat.k = cfg_.k_dir ? uint32_t(nk_ - 1) - s : s;
}

uint32_t LeapTraverser::boundary(uint32_t s, int32_t a_lo, int32_t b) const {
  const int32_t i_lo = bundle_.i_lo, i_hi = bundle_.i_lo + int32_t(lanes_) - 1;
  const int32_t a_hi = a_lo + int32_t(lanes_) - 1;
  const int32_t k = cfg_.k_dir ? nk_ - 1 - int32_t(s) : int32_t(s);
  uint32_t s_k = cfg_.k_dir ? uint32_t(nk_ - ((k >> lb_) << lb_)) : uint32_t(((k >> lb_) + 1) << lb_);
  uint32_t s_a, s_b;
  if (!cfg_.line_a.neg) {
    const int32_t t = std::min(((a_hi >> lb_) + 1) << lb_, na_);
    s_a = tpl_.cross_a()[cl(t - i_hi)];
  } else {
    const int32_t t = ((a_lo >> lb_) << lb_) - 1;
    s_a = tpl_.cross_a()[cl(i_lo - t)];
  }
  const int32_t j = bundle_.j;
  if (!cfg_.line_b.neg) {
    const int32_t t = std::min(((b >> lb_) + 1) << lb_, nb_);
    s_b = tpl_.cross_b()[cl(t - j)];
  } else {
    const int32_t t = ((b >> lb_) << lb_) - 1;
    s_b = tpl_.cross_b()[cl(j - t)];
  }
  return std::min({s_k, s_a, s_b});
}

bool LeapTraverser::brick_empty(uint32_t ba, uint32_t bb, uint32_t bk, uint32_t lane, const Compositor& comp) const {
  std::array<uint32_t, 3> p{};
  p[a_axis_] = ba;
  p[b_axis_] = bb;
  p[k_axis_] = bk;
  const size_t i = bricks_.index(p[0], p[1], p[2]);
  const uint32_t mn = bricks_.min[i], mx = bricks_.max[i];
  switch (cfg_.mode) {
    case Mode::FirstHit: return mx < cfg_.threshold;
    case Mode::Average: return mx == 0;
    case Mode::Mip: return mx <= comp.running_max(lane);
    case Mode::MinIp: return mn >= comp.running_min(lane);
    case Mode::Composite: return alpha_prefix_[mx + 1] == alpha_prefix_[mn];
  }
  return false;
}

bool LeapTraverser::empty(const Compositor& comp, int32_t a_lo, int32_t b, uint32_t k) const {
  const uint32_t bb = uint32_t(b) >> lb_, bk = k >> lb_;
  const uint32_t ba_lo = uint32_t(a_lo) >> lb_, ba_hi = uint32_t(a_lo + int32_t(lanes_) - 1) >> lb_;
  // MIP, MinIP: each lane against its own running max/min, for both bricks, since a lane may
  // move from its own brick into the other one during the leap.
  const uint32_t checked_lanes = (cfg_.mode == Mode::Mip || cfg_.mode == Mode::MinIp) ? lanes_ : 1;
  for (uint32_t l = 0; l < checked_lanes; ++l)
    for (uint32_t ba = ba_lo; ba <= ba_hi; ++ba)
      if (!brick_empty(ba, bb, bk, l, comp)) return false;
  return true;
}

bool LeapTraverser::next(const Compositor& comp, Beat& beat) {
  if (s_ >= s_end_) return false;
  if (comp.all_done()) {
    early_term_ = true;
    s_ = s_end_;
    return false;
  }
  fill(beat, s_);
  const uint32_t all = lanes_ == 32 ? ~0u : (1u << lanes_) - 1;
  if (s_ < run_end_) {  // inside a run of a non-empty brick: every lane is inside
    beat.kind = Beat::Kind::Sample;
    beat.mask = all;
    ++s_;
    return true;
  }
  bool all_inside = true;
  uint32_t mask = 0;
  for (uint32_t l = 0; l < lanes_; ++l) {
    if (lane_inside(l, beat.a_lo)) mask |= 1u << l;
    else all_inside = false;
  }
  if (cfg_.leap && all_inside) {
    const uint32_t s_next = std::min(boundary(s_, beat.a_lo, beat.b), s_end_);
    if (empty(comp, beat.a_lo, beat.b, beat.k)) {
      beat.kind = Beat::Kind::Leap;
      beat.n = s_next - s_;
      beat.mask = all;
      s_ = s_next;
      after_leap_ = true;
      return true;
    }
    run_end_ = s_next;
  }
  // Sub-voxel firsthit needs the sample before a hit: after a leap, the first SAMPLE is of the
  // leap's last step (every lane was inside there), then the walk goes on at s.
  if (after_leap_ && cfg_.subvoxel && cfg_.mode == Mode::FirstHit) {
    after_leap_ = false;
    fill(beat, s_ - 1);
    beat.kind = Beat::Kind::Sample;
    beat.mask = all;
    return true;
  }
  after_leap_ = false;
  beat.kind = Beat::Kind::Sample;
  beat.mask = mask;
  ++s_;
  return true;
}

}  // namespace tvr
