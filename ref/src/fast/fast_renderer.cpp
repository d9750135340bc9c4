// tvr::FastRenderer (fast_renderer.h): the stage model's frame made fast, bit for bit.
// The bundle walk below is LeapTraverser::next and render_rows of renderer.cpp folded into
// one loop per mode; every decision (interval, brick boundary, emptiness, early termination)
// is the model's, so the pixels and the counters are the model's.
#include "tvr/fast_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <thread>

#include "thread_pool.h"
#include "tvr/compositor.h"
#include "tvr/error.h"
#include "tvr/shade.h"
#include "tvr/slice.h"
#include "tvr/template_gen.h"

namespace tvr {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

uint32_t cl(int32_t t) { return uint32_t(std::clamp(t, 0, 256)); }

// One thread's counters, on a cache line of its own.
struct alignas(64) Counters {
  FrameStats s;
};

// (a, b, k) of a principal axis: a = (k+1) mod 3, b = (k+2) mod 3.
struct Axes {
  uint32_t a, b, k;
  explicit Axes(uint32_t k_axis) : a((k_axis + 1) % 3), b((k_axis + 2) % 3), k(k_axis) {}
};

constexpr int32_t kNoHit = -1;

// Per-frame tables of a render.
struct Frame {
  const FrameConfig& cfg;
  int32_t na, nb, nk;
  uint32_t lanes, lb;
  const uint8_t* vox;               // the volume in (a, b, k) order (PreparedVolume::permuted)
  std::vector<int32_t> tpl_a, tpl_b;
  std::vector<uint32_t> k_of_s;     // k at step s
  std::vector<ptrdiff_t> offset;    // tpl_a[s] + Na * (tpl_b[s] + Nb * k(s))
  CrossTable cross_a, cross_b;
  uint32_t nba, nbb;                // bricks along a, b (and k)
  bool narrow;                      // P <= B: a bundle spans at most two bricks along a
  std::vector<uint8_t> bmin, bmax;  // brick min/max in (a, b, k) brick order
  std::vector<uint8_t> bempty;      // firsthit, average, composite: the brick is empty
  struct Q8 {
    uint16_t a, r, g, b;
  };
  std::array<Q8, 256> q8{};  // composite: q8 of the TF entry's alpha, r, g, b

  Frame(const FrameConfig& c, const BrickMap& bricks, const PreparedVolume::Permuted& voxels) : cfg(c), vox(voxels.vox) {
    const Axes ax(cfg.k_axis);
    na = int32_t(cfg.dims[ax.a]);
    nb = int32_t(cfg.dims[ax.b]);
    nk = int32_t(cfg.dims[ax.k]);
    lanes = cfg.lanes;
    lb = bricks.lb;
    narrow = lanes <= (1u << lb);
    const TemplateGen tpl(cfg);
    tpl_a.assign(tpl.tpl_a().begin(), tpl.tpl_a().end());
    tpl_b.assign(tpl.tpl_b().begin(), tpl.tpl_b().end());
    cross_a = tpl.cross_a();
    cross_b = tpl.cross_b();
    k_of_s.resize(size_t(nk));
    offset.resize(size_t(nk));
    for (int32_t s = 0; s < nk; ++s) {
      const uint32_t k = cfg.k_dir ? uint32_t(nk - 1 - s) : uint32_t(s);
      k_of_s[size_t(s)] = k;
      offset[size_t(s)] = ptrdiff_t(tpl_a[size_t(s)]) + ptrdiff_t(na) * tpl_b[size_t(s)] + ptrdiff_t(voxels.slice * k);
    }

    std::array<uint32_t, 257> alpha_prefix{};
    for (int v = 0; v < 256; ++v)
      alpha_prefix[size_t(v) + 1] = alpha_prefix[size_t(v)] + ((cfg.tf[size_t(v)] >> 24) > 0 ? 1 : 0);
    nba = bricks.bdims[ax.a];
    nbb = bricks.bdims[ax.b];
    const uint32_t nbk = bricks.bdims[ax.k];
    const size_t n = size_t(nba) * nbb * nbk;
    bmin.resize(n);
    bmax.resize(n);
    bempty.resize(n);
    std::array<uint32_t, 3> p{};
    size_t i = 0;
    for (uint32_t bk = 0; bk < nbk; ++bk)
      for (uint32_t bb = 0; bb < nbb; ++bb)
        for (uint32_t ba = 0; ba < nba; ++ba, ++i) {
          p[ax.a] = ba;
          p[ax.b] = bb;
          p[ax.k] = bk;
          const size_t src = bricks.index(p[0], p[1], p[2]);
          const uint32_t mn = bricks.min[src], mx = bricks.max[src];
          bmin[i] = uint8_t(mn);
          bmax[i] = uint8_t(mx);
          bool empty = false;
          switch (cfg.mode) {
            case Mode::FirstHit: empty = mx < cfg.threshold; break;
            case Mode::Average: empty = mx == 0; break;
            case Mode::Composite: empty = alpha_prefix[mx + 1] == alpha_prefix[mn]; break;
            case Mode::Mip:
            case Mode::MinIp: break;  // against the lanes' running max/min
          }
          bempty[i] = empty;
        }
    for (int v = 0; v < 256; ++v) {
      const uint32_t e = cfg.tf[size_t(v)];
      q8[size_t(v)] = {uint16_t(Compositor::q8(e >> 24)), uint16_t(Compositor::q8(e & 255u)),
                       uint16_t(Compositor::q8((e >> 8) & 255u)), uint16_t(Compositor::q8((e >> 16) & 255u))};
    }
  }
};

struct Lane {
  bool done = false;
  bool seen = false;  // minip: a sample or leap happened
  uint32_t max = 0, min = 255;
  uint32_t sum = 0, count = 0;
  uint32_t acc_a = 0, acc_r = 0, acc_g = 0, acc_b = 0;
  uint32_t value = 0;
  int32_t hit_s = kNoHit;
  // Sub-voxel firsthit: the last sample below the threshold; at the hit, how far back the
  // crossing lies (1/256 step) and whether the sample before the hit was read.
  int32_t prev_s = -2;
  uint32_t prev_v = 0;
  uint32_t back = 0;
  bool has_prev = false;
};

constexpr uint32_t kMaxLanes = 8;

// Compositor::sample for mode M (SV: firsthit with the sub-voxel hit); not_done counts the
// lanes still running. A lane that is done changes nothing. MIP, MinIP and composite decide
// without branches on the voxel (a branch that goes either way at random costs more than the
// work it skips).
template <Mode M, bool SV>
inline void sample(const Frame& f, Lane& l, uint32_t v, uint32_t s, uint32_t& not_done) {
  if constexpr (M == Mode::FirstHit) {
    if (l.done) return;
    if (v >= f.cfg.threshold) {
      l.value = v;
      l.hit_s = int32_t(s);
      l.done = true;
      --not_done;
      if constexpr (SV) {
        l.has_prev = l.prev_s + 1 == int32_t(s);
        const uint32_t pv = l.has_prev ? l.prev_v : 0;
        l.back = f.cfg.threshold > pv ? ((v - f.cfg.threshold) << 8) / (v - pv) : 0;
      }
    } else if constexpr (SV) {
      l.prev_s = int32_t(s);
      l.prev_v = v;
    }
  } else if constexpr (M == Mode::Average) {
    if (l.done) return;
    l.sum += v;
    l.count += 1;
  } else if constexpr (M == Mode::Mip) {
    // The lanes past the base plane's edge sample too, unseen: empty() counts them as the
    // model's lanes that never sample (max 0).
    const int32_t more = -int32_t(v > l.max);  // all ones or zero
    l.hit_s ^= (l.hit_s ^ int32_t(s)) & more;
    l.max = std::max(l.max, v);
  } else if constexpr (M == Mode::MinIp) {
    // As MIP: the lanes past the edge count as never sampled (min 255) in empty().
    l.seen = true;
    const int32_t less = -int32_t(v < l.min);
    l.hit_s ^= (l.hit_s ^ int32_t(s)) & less;
    l.min = std::min(l.min, v);
  } else {
    // Alpha 0 (or a lane that is done) gives w = 0 and adds nothing, as in the model.
    const Frame::Q8 q = f.q8[v];
    const uint32_t qa = l.done ? 0u : q.a;
    const int32_t first = -int32_t((l.hit_s == kNoHit) & (qa != 0));
    l.hit_s = (l.hit_s & ~first) | (int32_t(s) & first);
    const uint32_t w = ((65536u - l.acc_a) * qa) >> 8;
    l.acc_r += (w * q.r) >> 8;
    l.acc_g += (w * q.g) >> 8;
    l.acc_b += (w * q.b) >> 8;
    l.acc_a += w;
    if (!l.done && l.acc_a >= f.cfg.opacity_limit) {
      l.done = true;
      --not_done;
    }
  }
}

template <Mode M, uint32_t P>
inline void leap(Lane* lanes, uint32_t n) {
  for (uint32_t l = 0; l < P; ++l) {
    if constexpr (M == Mode::Average) lanes[l].count += lanes[l].done ? 0 : n;
    if constexpr (M == Mode::MinIp) lanes[l].seen = true;
  }
}

// A bundle's lanes: reset, a step of every lane or of one, a leap, each lane's result.
template <Mode M, bool SV, uint32_t P>
struct Lanes {
  Lane lane[P];

  void reset(uint32_t live) {
    for (uint32_t l = 0; l < P; ++l) {
      lane[l] = Lane{};
      lane[l].done = l >= live;
    }
  }
  void sample(const Frame& f, const uint8_t* v, uint32_t s, uint32_t& not_done) {
    for (uint32_t l = 0; l < P; ++l) tvr::sample<M, SV>(f, lane[l], v[l], s, not_done);
  }
  void sample_one(const Frame& f, uint32_t l, uint32_t v, uint32_t s, uint32_t& not_done) {
    tvr::sample<M, SV>(f, lane[l], v, s, not_done);
  }
  void leap(uint32_t n) { tvr::leap<M, P>(lane, n); }
  const Lane* lanes() const { return lane; }
  Lane result(uint32_t l) const { return lane[l]; }
};

constexpr uint32_t pow2_at_least(uint32_t n) { return n <= 1 ? 1 : 2 * pow2_at_least((n + 1) / 2); }

// V lanes of int32 as one vector (GCC's vector extension), V = 1, 2, 4 or 8.
template <uint32_t V>
struct VecOf;
template <>
struct VecOf<1> {
  typedef int32_t type __attribute__((vector_size(4)));
};
template <>
struct VecOf<2> {
  typedef int32_t type __attribute__((vector_size(8)));
};
template <>
struct VecOf<4> {
  typedef int32_t type __attribute__((vector_size(16)));
};
template <>
struct VecOf<8> {
  typedef int32_t type __attribute__((vector_size(32)));
};

// Composite: each quantity of every lane in one vector (of V >= P lanes, the lanes from P on
// done from the start), so that a step of the bundle is vector arithmetic; the same integers
// as sample<Composite> (every value below 2^25). done is all ones or zero.
template <uint32_t P>
struct Lanes<Mode::Composite, false, P> {
  static constexpr uint32_t V = pow2_at_least(P);
  using Vec = typename VecOf<V>::type;
  Vec acc_a, acc_r, acc_g, acc_b, hit_s, done;

  void reset(uint32_t live) {
    acc_a = acc_r = acc_g = acc_b = Vec{};
    hit_s = Vec{} + kNoHit;
    int32_t d[V];
    for (uint32_t l = 0; l < V; ++l) d[l] = l >= live ? -1 : 0;
    std::memcpy(&done, d, sizeof done);
  }
  // Alpha 0 (or a lane that is done) gives w = 0 and adds nothing, as in the model.
  void add(const Frame& f, const Vec& alpha, const Vec& qr, const Vec& qg, const Vec& qb, int32_t s, uint32_t& not_done) {
    const Vec qa = alpha & ~done;
    const Vec first = (hit_s == kNoHit) & (qa != 0);
    hit_s = (hit_s & ~first) | (s & first);
    const Vec w = ((65536 - acc_a) * qa) >> 8;
    acc_r += (w * qr) >> 8;
    acc_g += (w * qg) >> 8;
    acc_b += (w * qb) >> 8;
    acc_a += w;
    const Vec now = ~done & (acc_a >= int32_t(f.cfg.opacity_limit));
    done |= now;
    int32_t ended = 0;
    for (uint32_t l = 0; l < V; ++l) ended -= now[l];
    not_done -= uint32_t(ended);
  }
  void sample(const Frame& f, const uint8_t* v, uint32_t s, uint32_t& not_done) {
    if constexpr (P == 4) {
      // The four entries (a, r, g, b in 16 bits each) transposed by interleaving.
      typedef uint64_t U64x2 __attribute__((vector_size(16)));
      typedef int16_t I16x8 __attribute__((vector_size(16)));
      uint64_t e[4];
      for (uint32_t l = 0; l < 4; ++l) std::memcpy(&e[l], &f.q8[v[l]], sizeof e[l]);
      const I16x8 x = I16x8(U64x2{e[0], e[1]}), y = I16x8(U64x2{e[2], e[3]}), zero{};
      const I16x8 lo = __builtin_shuffle(x, y, I16x8{0, 8, 1, 9, 2, 10, 3, 11});   // a0 a2 r0 r2 g0 g2 b0 b2
      const I16x8 hi = __builtin_shuffle(x, y, I16x8{4, 12, 5, 13, 6, 14, 7, 15});  // a1 a3 r1 r3 g1 g3 b1 b3
      const I16x8 ar = __builtin_shuffle(lo, hi, I16x8{0, 8, 1, 9, 2, 10, 3, 11});  // a0 a1 a2 a3 r0 r1 r2 r3
      const I16x8 gb = __builtin_shuffle(lo, hi, I16x8{4, 12, 5, 13, 6, 14, 7, 15});
      const I16x8 widen_lo{0, 8, 1, 9, 2, 10, 3, 11}, widen_hi{4, 12, 5, 13, 6, 14, 7, 15};
      add(f, Vec(__builtin_shuffle(ar, zero, widen_lo)), Vec(__builtin_shuffle(ar, zero, widen_hi)),
          Vec(__builtin_shuffle(gb, zero, widen_lo)), Vec(__builtin_shuffle(gb, zero, widen_hi)), int32_t(s), not_done);
      return;
    }
    Vec qa{}, qr{}, qg{}, qb{};
    for (uint32_t l = 0; l < P; ++l) {
      const Frame::Q8 q = f.q8[v[l]];
      qa[l] = q.a;
      qr[l] = q.r;
      qg[l] = q.g;
      qb[l] = q.b;
    }
    add(f, qa, qr, qg, qb, int32_t(s), not_done);
  }
  void sample_one(const Frame& f, uint32_t l, uint32_t v, uint32_t s, uint32_t& not_done) {
    const Frame::Q8 q = f.q8[v];
    Vec qa{}, qr{}, qg{}, qb{};
    qa[l] = q.a;
    qr[l] = q.r;
    qg[l] = q.g;
    qb[l] = q.b;
    add(f, qa, qr, qg, qb, int32_t(s), not_done);
  }
  void leap(uint32_t) {}
  const Lane* lanes() const { return nullptr; }  // empty() reads only the brick map
  Lane result(uint32_t l) const {
    Lane r;
    r.acc_a = uint32_t(acc_a[l]);
    r.acc_r = uint32_t(acc_r[l]);
    r.acc_g = uint32_t(acc_g[l]);
    r.acc_b = uint32_t(acc_b[l]);
    r.hit_s = hit_s[l];
    return r;
  }
};

// LeapTraverser::empty for the bricks of a bundle at (a_lo, b, k): P lanes span at most two
// bricks along a when P <= B (f.narrow), looked up without a loop. full: every lane is on the
// base plane (else, for MIP and MinIP, the lanes past its edge hold the start values 0 and 255).
template <Mode M, uint32_t P>
inline bool empty(const Frame& f, const Lane* lanes, bool full, int32_t a_lo, int32_t b, uint32_t k) {
  const uint32_t ba_lo = uint32_t(a_lo) >> f.lb, ba_hi = uint32_t(a_lo + int32_t(P) - 1) >> f.lb;
  const size_t row = size_t(f.nba) * ((uint32_t(b) >> f.lb) + size_t(f.nbb) * (k >> f.lb));
  if constexpr (M == Mode::Mip) {
    uint32_t lowest = 255;
    for (uint32_t l = 0; l < P; ++l) lowest = std::min(lowest, lanes[l].max);
    if (!full) lowest = 0;
    if (f.narrow) return std::max(f.bmax[row + ba_lo], f.bmax[row + ba_hi]) <= lowest;
    for (uint32_t ba = ba_lo; ba <= ba_hi; ++ba)
      if (f.bmax[row + ba] > lowest) return false;
  } else if constexpr (M == Mode::MinIp) {
    uint32_t highest = 0;
    for (uint32_t l = 0; l < P; ++l) highest = std::max(highest, lanes[l].min);
    if (!full) highest = 255;
    if (f.narrow) return std::min(f.bmin[row + ba_lo], f.bmin[row + ba_hi]) >= highest;
    for (uint32_t ba = ba_lo; ba <= ba_hi; ++ba)
      if (f.bmin[row + ba] < highest) return false;
  } else {
    if (f.narrow) return (f.bempty[row + ba_lo] & f.bempty[row + ba_hi]) != 0;
    for (uint32_t ba = ba_lo; ba <= ba_hi; ++ba)
      if (!f.bempty[row + ba]) return false;
  }
  return true;
}

// LeapTraverser::boundary: the step at which the bundle enters the next brick.
inline uint32_t boundary(const Frame& f, uint32_t s, int32_t i_lo, int32_t j, int32_t a_lo, int32_t b) {
  const uint32_t lb = f.lb;
  const int32_t i_hi = i_lo + int32_t(f.lanes) - 1, a_hi = a_lo + int32_t(f.lanes) - 1;
  const int32_t k = f.cfg.k_dir ? f.nk - 1 - int32_t(s) : int32_t(s);
  const uint32_t s_k = f.cfg.k_dir ? uint32_t(f.nk - ((k >> lb) << lb)) : uint32_t(((k >> lb) + 1) << lb);
  uint32_t s_a, s_b;
  if (!f.cfg.line_a.neg) {
    s_a = f.cross_a[cl(std::min(((a_hi >> lb) + 1) << lb, f.na) - i_hi)];
  } else {
    s_a = f.cross_a[cl(i_lo - (((a_lo >> lb) << lb) - 1))];
  }
  if (!f.cfg.line_b.neg) {
    s_b = f.cross_b[cl(std::min(((b >> lb) + 1) << lb, f.nb) - j)];
  } else {
    s_b = f.cross_b[cl(j - (((b >> lb) << lb) - 1))];
  }
  return std::min({s_k, s_a, s_b});
}

template <Mode M, bool SV>
inline BpPixel pixel(const Frame& f, const Lane& l, int32_t a, int32_t j) {
  BpPixel p;
  if (l.hit_s != kNoHit) {
    const size_t s = size_t(l.hit_s);
    p.depth = uint16_t(l.hit_s);
    p.hit_a = uint16_t(a + f.tpl_a[s]);
    p.hit_b = uint16_t(j + f.tpl_b[s]);
    p.hit_k = uint16_t(f.k_of_s[s]);
    if constexpr (SV) {
      // U8.8 depth of the crossing; the step from the sample before the hit to the hit.
      p.depth = uint16_t(s * 256 > l.back ? s * 256 - l.back : 0);
      if (l.has_prev) {
        p.step_a = int8_t(f.tpl_a[s] - f.tpl_a[s - 1]);
        p.step_b = int8_t(f.tpl_b[s] - f.tpl_b[s - 1]);
      }
    }
  }
  if constexpr (M == Mode::FirstHit) {
    p.rgba = gray_rgba(l.value);
  } else if constexpr (M == Mode::Average) {
    p.mean88 = uint16_t(Compositor::mean88(l.sum, l.count));
    p.rgba = gray_rgba(std::min<uint32_t>(255, (p.mean88 + 128u) >> 8));
    p.depth = kNoDepth;
  } else if constexpr (M == Mode::Mip) {
    p.rgba = gray_rgba(l.max);
  } else if constexpr (M == Mode::MinIp) {
    p.rgba = gray_rgba(l.seen ? l.min : 0);
  } else {
    p.rgba = pack_rgba(Compositor::to8(l.acc_r), Compositor::to8(l.acc_g), Compositor::to8(l.acc_b), Compositor::to8(l.acc_a));
  }
  return p;
}

// Consecutive bundles of a row sample the same cache lines (one per step, each a different
// slice), and every row new ones: the walk would wait on memory at the first bundle of each
// line. Asking at every sample for the line one ahead along a has it there in time.
inline void prefetch_ahead(const uint8_t* v) { __builtin_prefetch(v + 64); }

// Base-plane rows r0 .. r1-1 with P lanes: every bundle walked as LeapTraverser walks it (SV:
// sub-voxel firsthit, whose first SAMPLE after a LEAP re-reads the leap's last step).
template <Mode M, uint32_t P, bool SV = false>
void render_rows(const Frame& f, uint32_t r0, uint32_t r1, BasePlaneImage& bp, FrameStats& st) {
  const FrameConfig& cfg = f.cfg;
  const uint32_t per_row = (cfg.bp_w + P - 1) / P;
  const int32_t na = f.na, nb = f.nb;
  Lanes<M, SV, P> lanes;
  uint64_t samples = 0, leaps = 0, leap_steps = 0, early = 0;
  for (uint32_t r = r0; r < r1; ++r) {
    const int32_t j = cfg.j0 + int32_t(r);
    BpPixel* out = &bp.px[size_t(r) * bp.w];
    for (uint32_t n = 0; n < per_row; ++n) {
      const uint32_t col = n * P;
      const int32_t i_lo = cfg.i0 + int32_t(col), i_hi = i_lo + int32_t(P) - 1;
      const uint32_t live = std::min(P, cfg.bp_w - col);
      lanes.reset(live);
      uint32_t not_done = live;

      // Section 4: the interval.
      uint32_t in_a, out_a, in_b, out_b;
      if (!cfg.line_a.neg) {
        in_a = f.cross_a[cl(-i_hi)];
        out_a = f.cross_a[cl(na - i_lo)];
      } else {
        in_a = f.cross_a[cl(i_lo - (na - 1))];
        out_a = f.cross_a[cl(i_hi + 1)];
      }
      if (!cfg.line_b.neg) {
        in_b = f.cross_b[cl(-j)];
        out_b = f.cross_b[cl(nb - j)];
      } else {
        in_b = f.cross_b[cl(j - (nb - 1))];
        out_b = f.cross_b[cl(j + 1)];
      }
      uint32_t s = std::max(in_a, in_b);
      const uint32_t s_end = std::min(out_a, out_b);
      uint32_t run_end = s;
      bool after_leap = false;
      const ptrdiff_t base = ptrdiff_t(i_lo) + ptrdiff_t(na) * j;

      // Section 5: the walk. A bundle with every lane inside the volume decides at each brick
      // boundary: leap an empty brick, else sample up to the boundary (run_end) without
      // deciding again; a bundle across the volume's a edge samples its inside lanes step by step.
      while (s < s_end) {
        if (not_done == 0) {
          ++early;
          break;
        }
        if (s < run_end) {
          do {
            const uint8_t* v = f.vox + (base + f.offset[s]);
            prefetch_ahead(v);
            lanes.sample(f, v, s, not_done);
            samples += P;
            ++s;
          } while (s < run_end && not_done != 0);
          continue;
        }
        const int32_t a_lo = i_lo + f.tpl_a[s];
        if (cfg.leap && a_lo >= 0 && a_lo + int32_t(P) <= na) {
          const int32_t b = j + f.tpl_b[s];
          const uint32_t s_next = std::min(boundary(f, s, i_lo, j, a_lo, b), s_end);
          if (empty<M, P>(f, lanes.lanes(), live == P, a_lo, b, f.k_of_s[s])) {
            ++leaps;
            leap_steps += s_next - s;
            lanes.leap(s_next - s);
            s = s_next;
            after_leap = SV;
            continue;
          }
          run_end = s_next;
        }
        if (SV && after_leap) {  // every lane was inside at the leap's last step
          after_leap = false;
          const uint8_t* v = f.vox + (base + f.offset[s - 1]);
          lanes.sample(f, v, s - 1, not_done);
          samples += P;
          continue;
        }
        if (run_end > s) continue;  // a brick run was found just now
        const ptrdiff_t at = base + f.offset[s];
        prefetch_ahead(f.vox + at);
        const uint32_t l0 = uint32_t(std::clamp(-a_lo, 0, int32_t(P))), l1 = uint32_t(std::clamp(na - a_lo, 0, int32_t(P)));
        for (uint32_t l = l0; l < l1; ++l) lanes.sample_one(f, l, f.vox[at + ptrdiff_t(l)], s, not_done);
        samples += l1 > l0 ? l1 - l0 : 0;
        ++s;
      }
      for (uint32_t l = 0; l < live; ++l) out[col + l] = pixel<M, SV>(f, lanes.result(l), i_lo + int32_t(l), j);
    }
  }
  st.bundles += uint64_t(r1 - r0) * per_row;
  st.samples += samples;
  st.leaps += leaps;
  st.leap_steps += leap_steps;
  st.early_term += early;
  st.voxels_visited += samples + uint64_t(P) * leap_steps;
}

// render_rows for the frame's mode and lane count.
using RowsFn = void (*)(const Frame&, uint32_t, uint32_t, BasePlaneImage&, FrameStats&);

template <Mode M, bool SV = false>
RowsFn rows_for_lanes(uint32_t lanes) {
  switch (lanes) {
    case 1: return render_rows<M, 1, SV>;
    case 2: return render_rows<M, 2, SV>;
    case 3: return render_rows<M, 3, SV>;
    case 4: return render_rows<M, 4, SV>;
    case 5: return render_rows<M, 5, SV>;
    case 6: return render_rows<M, 6, SV>;
    case 7: return render_rows<M, 7, SV>;
    default: return render_rows<M, 8, SV>;
  }
}

RowsFn rows_for(const FrameConfig& cfg) {
  switch (cfg.mode) {
    case Mode::FirstHit:
      return cfg.subvoxel ? rows_for_lanes<Mode::FirstHit, true>(cfg.lanes) : rows_for_lanes<Mode::FirstHit>(cfg.lanes);
    case Mode::Average: return rows_for_lanes<Mode::Average>(cfg.lanes);
    case Mode::Mip: return rows_for_lanes<Mode::Mip>(cfg.lanes);
    case Mode::MinIp: return rows_for_lanes<Mode::MinIp>(cfg.lanes);
    case Mode::Composite: break;
  }
  return rows_for_lanes<Mode::Composite>(cfg.lanes);
}

void check(const FrameConfig& cfg, const Volume& vol) {
  if (const std::string e = cfg.validate(); !e.empty()) throw Error(e);
  for (int i = 0; i < 3; ++i)
    if (uint32_t(vol.dims[i]) != cfg.dims[i] || vol.data.size() != vol.size())
      throw Error("render: volume '" + vol.name + "' does not match the frame configuration's dims");
}

// The base plane's rgba and depth as the warp reads them: planes with a border of one
// background pixel, so that a tap within the border needs no bounds check, and a bilinear
// footprint that does not fit in the bordered plane lies wholly outside the base plane (four
// background taps, rgba 0).
struct Planes {
  int64_t pw, ph;  // the base plane's size + 2
  std::unique_ptr<uint32_t[]> rgba;
  std::unique_ptr<uint16_t[]> depth;

  explicit Planes(const BasePlaneImage& bp)
      : pw(bp.w + 2), ph(bp.h + 2), rgba(new uint32_t[size_t(pw * ph)]), depth(new uint16_t[size_t(pw * ph)]) {
    for (int64_t r = 0; r < ph; ++r)
      for (int64_t c : {int64_t(0), pw - 1}) background(r * pw + c);
    for (int64_t c = 0; c < pw; ++c) {
      background(c);
      background((ph - 1) * pw + c);
    }
  }
  void background(int64_t i) {
    rgba[size_t(i)] = 0;
    depth[size_t(i)] = kNoDepth;
  }
  // Base-plane rows r0 .. r1-1, as they are.
  void put(const BasePlaneImage& bp, int r0, int r1) {
    for (int r = r0; r < r1; ++r) {
      const BpPixel* in = &bp.px[size_t(r) * size_t(bp.w)];
      const size_t at = size_t((r + 1) * pw + 1);
      for (int c = 0; c < bp.w; ++c) {
        rgba[at + size_t(c)] = in[c].rgba;
        depth[at + size_t(c)] = in[c].depth;
      }
    }
  }
};

// Shade::run on base-plane rows r0 .. r1-1 (SMOOTH: from the unsmoothed normals n of every
// row; else the normals computed here), the shaded rows into bp and the planes.
void shade_rows(const Shade& shade, const Volume& vol, const Normal* n, int r0, int r1, BasePlaneImage& bp, Planes& planes) {
  for (int r = r0; r < r1; ++r) {
    BpPixel* row = &bp.px[size_t(r) * size_t(bp.w)];
    for (int c = 0; c < bp.w; ++c) {
      if (!row[c].hit()) continue;
      row[c].rgba = shade.lit(row[c].rgba, n ? shade.smooth_at(bp, n, c, r) : shade.normal_at(bp, vol, c, r));
    }
  }
  planes.put(bp, r0, r1);
}

// The four bytes of an rgba word, each in a 16-bit slot.
inline uint64_t spread16(uint32_t p) {
  uint64_t x = p;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  return (x | (x << 8)) & 0x00FF00FF00FF00FFull;
}

// warp_image's bilinear tap, every channel (s = w0 p0 + w1 p1 + w2 p2 + w3 p3 with the weights
// (256 - fx)(256 - fy), fx (256 - fy), (256 - fx) fy, fx fy; out (s + 2^15) >> 16), as
// (256 - fy) top + fy bottom with top = (256 - fx) p0 + fx p1 (at most 65280: four channels in
// 16-bit slots of one word), then channels 0 and 2, 1 and 3 in 32-bit slots: the same integers.
inline uint32_t bilinear(uint32_t p0, uint32_t p1, uint32_t p2, uint32_t p3, uint64_t fx, uint64_t fy) {
  constexpr uint64_t kLow16 = 0x0000FFFF0000FFFFull, kRound = 0x0000800000008000ull, kByte = 0x000000FF000000FFull;
  const uint64_t top = (256 - fx) * spread16(p0) + fx * spread16(p1);
  const uint64_t bottom = (256 - fx) * spread16(p2) + fx * spread16(p3);
  const uint64_t even = (256 - fy) * (top & kLow16) + fy * (bottom & kLow16);
  const uint64_t odd = (256 - fy) * ((top >> 16) & kLow16) + fy * ((bottom >> 16) & kLow16);
  const uint64_t e = ((even + kRound) >> 16) & kByte, o = ((odd + kRound) >> 16) & kByte;
  return uint32_t(e | (e >> 16) | (o << 8) | (o >> 8));
}

// The pixels x0 .. x1-1 of a row (x1 <= x0: none) outside which u0 + m x lies out of
// [lo, hi]: a superset, widened by two pixels against rounding.
std::pair<int, int> span_within(int64_t u0, int64_t m, int64_t lo, int64_t hi, int w) {
  if (m == 0) return u0 >= lo && u0 <= hi ? std::pair<int, int>(0, w) : std::pair<int, int>(0, 0);
  const double a = double(lo - u0) / double(m), b = double(hi - u0) / double(m);
  const double x0 = std::floor(std::min(a, b)) - 2, x1 = std::ceil(std::max(a, b)) + 3;
  return {int(std::clamp(x0, 0.0, double(w))), int(std::clamp(x1, 0.0, double(w)))};
}

// warp_image on output rows y0 .. y1-1, the map evaluated by increments along each row; the
// pixels whose map falls well outside the bordered planes are background at once.
void warp_rows(const FrameConfig& cfg, const Planes& planes, int y0, int y1, Image& img) {
  const int64_t pw = planes.pw, ph = planes.ph;
  const uint32_t* rgba = planes.rgba.get();
  const uint16_t* depth = planes.depth.get();
  const int64_t m00 = cfg.warp_m[0], m01 = cfg.warp_m[1], m10 = cfg.warp_m[2], m11 = cfg.warp_m[3];
  for (int64_t y = y0; y < y1; ++y) {
    const int64_t u0 = int64_t(cfg.warp_t[0]) + m01 * y, v0 = int64_t(cfg.warp_t[1]) + m11 * y;
    uint32_t* out_rgba = &img.rgba[size_t(y) * size_t(img.w)];
    uint16_t* out_depth = &img.depth[size_t(y) * size_t(img.w)];
    // Every tap of the bordered plane has u, v in [-2, p + 1) pixels of 65536.
    const auto [ua, ub] = span_within(u0, m00, -2 * 65536, (pw + 1) * 65536, img.w);
    const auto [va, vb] = span_within(v0, m10, -2 * 65536, (ph + 1) * 65536, img.w);
    const int x0 = std::max(ua, va), x1 = std::max(x0, std::min(ub, vb));
    std::fill(out_rgba, out_rgba + x0, 0u);
    std::fill(out_depth, out_depth + x0, kNoDepth);
    std::fill(out_rgba + x1, out_rgba + img.w, 0u);
    std::fill(out_depth + x1, out_depth + img.w, kNoDepth);
    int64_t u = u0 + m00 * x0, v = v0 + m10 * x0;
    for (int x = x0; x < x1; ++x, u += m00, v += m10) {
      const int64_t nc = ((u + (1 << 15)) >> 16) + 1, nr = ((v + (1 << 15)) >> 16) + 1;  // bordered plane
      const bool near_in = uint64_t(nc) < uint64_t(pw) && uint64_t(nr) < uint64_t(ph);
      const size_t near = size_t(nr * pw + nc);
      out_depth[x] = near_in ? depth[near] : kNoDepth;
      if (!cfg.bilinear) {
        out_rgba[x] = near_in ? rgba[near] : 0;
        continue;
      }
      const int64_t c0 = (u >> 16) + 1, r0 = (v >> 16) + 1;
      if (uint64_t(c0) >= uint64_t(pw - 1) || uint64_t(r0) >= uint64_t(ph - 1)) {
        out_rgba[x] = 0;
        continue;
      }
      const uint32_t* q = &rgba[size_t(r0 * pw + c0)];
      const uint32_t p0 = q[0], p1 = q[1], p2 = q[pw], p3 = q[pw + 1];
      if ((p0 | p1 | p2 | p3) == 0) {  // background all round: 0 whatever the weights
        out_rgba[x] = 0;
        continue;
      }
      const uint64_t fx = uint64_t(u >> 8) & 255, fy = uint64_t(v >> 8) & 255;
      out_rgba[x] = bilinear(p0, p1, p2, p3, fx, fy);
    }
  }
}

constexpr uint32_t kRayRowsPerTask = 4, kRowsPerTask = 8;

// The frame's stages as phases of one job on the pool: ray rows, shading (normals, then
// smoothing and Phong when smoothing, else both in one pass), warp rows.
void render_image(const Frame& f, const Volume& vol, ThreadPool& pool, FrameResult& res) {
  const FrameConfig& cfg = f.cfg;
  if (cfg.out_w < 1 || cfg.out_w > 1024 || cfg.out_h < 1 || cfg.out_h > 1024)
    throw Error("warp: viewport " + std::to_string(cfg.out_w) + "x" + std::to_string(cfg.out_h) + " is out of range (1..1024 each)");
  BasePlaneImage& bp = res.bp;
  bp.w = int(cfg.bp_w);
  bp.h = int(cfg.bp_h);
  bp.px.resize(size_t(bp.w) * bp.h);
  const Shade shade(cfg);
  if (cfg.shade) shade.check(bp, vol);
  const bool smoothing = cfg.shade && shade.smoothing();
  std::unique_ptr<Normal[]> normals(smoothing ? new Normal[bp.px.size()] : nullptr);
  Planes planes(bp);
  Image& img = res.image;
  img.w = int(cfg.out_w);
  img.h = int(cfg.out_h);
  img.rgba.resize(size_t(img.w) * img.h);
  img.depth.resize(size_t(img.w) * img.h);
  std::vector<Counters> part(size_t(pool.threads()));
  const RowsFn rays = rows_for(cfg);
  const auto blocks = [](uint32_t rows, uint32_t per_task) { return size_t((rows + per_task - 1) / per_task); };
  const auto block = [](size_t t, uint32_t rows, uint32_t per_task) {
    const uint32_t r0 = uint32_t(t) * per_task;
    return std::pair<int, int>(int(r0), int(std::min(rows, r0 + per_task)));
  };
  pool.run([&](ThreadPool::Team& team) {
    team.tasks(blocks(cfg.bp_h, kRayRowsPerTask), [&](size_t t) {
      const auto [r0, r1] = block(t, cfg.bp_h, kRayRowsPerTask);
      rays(f, uint32_t(r0), uint32_t(r1), bp, part[size_t(team.worker())].s);
      if (!cfg.shade) planes.put(bp, r0, r1);
    });
    if (smoothing) {
      team.tasks(blocks(cfg.bp_h, kRowsPerTask), [&](size_t t) {
        const auto [r0, r1] = block(t, cfg.bp_h, kRowsPerTask);
        for (int r = r0; r < r1; ++r)
          for (int c = 0; c < bp.w; ++c) normals[size_t(r) * size_t(bp.w) + size_t(c)] = shade.normal_at(bp, vol, c, r);
      });
    }
    if (cfg.shade) {
      // Without smoothing a row's normals read its neighbours' depths and hit positions,
      // which shading leaves as they are.
      team.tasks(blocks(cfg.bp_h, kRowsPerTask), [&](size_t t) {
        const auto [r0, r1] = block(t, cfg.bp_h, kRowsPerTask);
        shade_rows(shade, vol, normals.get(), r0, r1, bp, planes);
      });
    }
    team.tasks(blocks(cfg.out_h, kRowsPerTask), [&](size_t t) {
      const auto [y0, y1] = block(t, cfg.out_h, kRowsPerTask);
      warp_rows(cfg, planes, y0, y1, img);
    });
  });
  for (const Counters& c : part) {
    res.stats.samples += c.s.samples;
    res.stats.leaps += c.s.leaps;
    res.stats.leap_steps += c.s.leap_steps;
    res.stats.bundles += c.s.bundles;
    res.stats.early_term += c.s.early_term;
    res.stats.voxels_visited += c.s.voxels_visited;
  }
}

}  // namespace

const BrickMap& PreparedVolume::bricks() {
  if (!have_bricks_) {
    const auto t0 = Clock::now();
    bricks_ = BrickScan::run(vol_);
    have_bricks_ = true;
    prepare_ms_ += ms_since(t0);
  }
  return bricks_;
}

PreparedVolume::Permuted PreparedVolume::permuted(uint32_t k_axis) {
  const Axes ax(k_axis);
  const size_t n[3] = {size_t(vol_.dims[0]), size_t(vol_.dims[1]), size_t(vol_.dims[2])};
  const size_t na = n[ax.a], nb = n[ax.b], nk = n[ax.k];
  // A whole number of cache lines, odd: a walk's steps from slice to slice (at a power-of-two
  // distance, as Na Nb often is) would fall into a few cache sets and evict each other.
  const size_t lines = (na * nb + 63) / 64, slice = (lines | 1) * 64;
  std::vector<uint8_t>& p = permuted_[k_axis % 3];
  if (p.empty() && vol_.size() > 0) {
    const auto t0 = Clock::now();
    const size_t stride[3] = {1, n[0], n[0] * n[1]};
    const size_t sa = stride[ax.a], sb = stride[ax.b], sk = stride[ax.k];
    p.resize(slice * nk);
    for (size_t k = 0; k < nk; ++k) {
      uint8_t* out = p.data() + k * slice;
      for (size_t b = 0; b < nb; ++b) {
        const uint8_t* in = vol_.data.data() + k * sk + b * sb;
        if (sa == 1) {  // k along z: the rows as they are
          std::memcpy(out, in, na);
          out += na;
        } else {
          for (size_t a = 0; a < na; ++a) *out++ = in[a * sa];
        }
      }
    }
    prepare_ms_ += ms_since(t0);
  }
  return {p.data(), slice};
}

FastRenderer::FastRenderer(const Volume& vol, int threads) : prepared_(vol) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  pool_ = std::make_unique<ThreadPool>(threads);
}

FastRenderer::~FastRenderer() = default;

FrameResult FastRenderer::render(const FrameConfig& cfg) {
  const auto t0 = Clock::now();
  const Volume& vol = prepared_.volume();
  FrameResult res;
  check(cfg, vol);
  if (cfg.op == Op::Slice) {
    res.image = slice_image(cfg, vol);
  } else {
    if (cfg.lanes < 1 || cfg.lanes > kMaxLanes) throw Error("render: P = " + std::to_string(cfg.lanes) + " lanes is out of range");
    const Frame f(cfg, prepared_.bricks(), prepared_.permuted(cfg.k_axis));
    render_image(f, vol, *pool_, res);
  }
  res.stats.ms = ms_since(t0);
  return res;
}

}  // namespace tvr
