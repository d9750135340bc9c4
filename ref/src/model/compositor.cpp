// tvr::Compositor: the five ray operators (ref/README.md section 7). Twin of tvr_compositor.
#include "tvr/compositor.h"

#include <algorithm>

namespace tvr {

Compositor::Compositor(const FrameConfig& cfg) : cfg_(cfg), lanes_(cfg.lanes) {}

void Compositor::reset(uint32_t live) {
  for (uint32_t l = 0; l < lanes_.size(); ++l) {
    lanes_[l] = Lane{};
    lanes_[l].done = l >= live;
  }
}

bool Compositor::all_done() const {
  for (const Lane& l : lanes_)
    if (!l.done) return false;
  return true;
}

uint32_t Compositor::mean88(uint32_t sum, uint32_t count) {
  return count ? (sum * 256u + count / 2) / count : 0;
}

void Compositor::set_hit(Lane& l, uint32_t s, uint32_t a, uint32_t b, uint32_t k) const {
  l.depth = uint16_t(s);
  l.hit_a = uint16_t(a);
  l.hit_b = uint16_t(b);
  l.hit_k = uint16_t(k);
}

void Compositor::sample(uint32_t lane, uint32_t v, uint32_t s, uint32_t a, uint32_t b, uint32_t k) {
  Lane& l = lanes_[lane];
  if (l.done) return;
  switch (cfg_.mode) {
    case Mode::FirstHit:
      if (v >= cfg_.threshold) {
        l.value = v;
        set_hit(l, s, a, b, k);
        l.done = true;
        if (cfg_.subvoxel) {
          // The crossing lies (v - thr) / (v - prev) of a step before the hit; the sample
          // before is the last one below the threshold, or 0 (outside the volume) if none.
          const bool has_prev = l.prev_s + 1 == int32_t(s);
          const uint32_t pv = has_prev ? l.prev_v : 0;
          const uint32_t back = cfg_.threshold > pv ? ((v - cfg_.threshold) << 8) / (v - pv) : 0;
          l.depth = uint16_t(s * 256 > back ? s * 256 - back : 0);
          if (has_prev) {
            l.step_a = int8_t(int32_t(a) - int32_t(l.prev_a));
            l.step_b = int8_t(int32_t(b) - int32_t(l.prev_b));
          }
        }
      } else {
        l.prev_s = int32_t(s);
        l.prev_v = v;
        l.prev_a = a;
        l.prev_b = b;
      }
      break;
    case Mode::Average:
      l.sum += v;
      l.count += 1;
      break;
    case Mode::Mip:
      if (v > l.max) {
        l.max = v;
        set_hit(l, s, a, b, k);
      }
      break;
    case Mode::MinIp:
      l.seen = true;
      if (v < l.min) {
        l.min = v;
        set_hit(l, s, a, b, k);
      }
      break;
    case Mode::Composite: {
      const uint32_t e = cfg_.tf[v];
      const uint32_t alpha = e >> 24;
      if (alpha > 0 && l.depth == kNoDepth) set_hit(l, s, a, b, k);
      const uint32_t t = 65536u - l.acc_a;
      const uint32_t w = (t * q8(alpha)) >> 8;
      l.acc_r += (w * q8(e & 255u)) >> 8;
      l.acc_g += (w * q8((e >> 8) & 255u)) >> 8;
      l.acc_b += (w * q8((e >> 16) & 255u)) >> 8;
      l.acc_a += w;
      if (l.acc_a >= cfg_.opacity_limit) l.done = true;
      break;
    }
  }
}

void Compositor::leap(uint32_t lane, uint32_t n) {
  Lane& l = lanes_[lane];
  if (l.done) return;
  if (cfg_.mode == Mode::Average) l.count += n;
  if (cfg_.mode == Mode::MinIp) l.seen = true;
}

BpPixel Compositor::pixel(uint32_t lane) const {
  const Lane& l = lanes_[lane];
  BpPixel p;
  p.depth = l.depth;
  p.hit_a = l.hit_a;
  p.hit_b = l.hit_b;
  p.hit_k = l.hit_k;
  p.step_a = l.step_a;
  p.step_b = l.step_b;
  switch (cfg_.mode) {
    case Mode::FirstHit:
      p.rgba = gray_rgba(l.value);
      break;
    case Mode::Average:
      p.mean88 = uint16_t(mean88(l.sum, l.count));
      p.rgba = gray_rgba(std::min<uint32_t>(255, (p.mean88 + 128u) >> 8));
      p.depth = kNoDepth;
      break;
    case Mode::Mip:
      p.rgba = gray_rgba(l.max);
      break;
    case Mode::MinIp:
      p.rgba = gray_rgba(l.seen ? l.min : 0);
      break;
    case Mode::Composite:
      p.rgba = pack_rgba(to8(l.acc_r), to8(l.acc_g), to8(l.acc_b), to8(l.acc_a));
      break;
  }
  return p;
}

}  // namespace tvr
