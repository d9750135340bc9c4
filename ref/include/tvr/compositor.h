// tvr::Compositor: the five ray operators of ref/README.md section 7 (firsthit, average, mip,
// minip, composite) for the P lanes of a bundle, fed in order of s with SAMPLE and LEAP beats.
// Twin of tvr_compositor.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "tvr/base_plane.h"
#include "tvr/frame_config.h"

namespace tvr {

class Compositor {
 public:
  explicit Compositor(const FrameConfig& cfg);

  // New bundle: lanes 0 .. live-1 start fresh, lanes live .. P-1 are dead (done, no pixel).
  void reset(uint32_t live);
  // Voxel value v at step s, voxel (a, b, k). Ignored for a done lane.
  void sample(uint32_t lane, uint32_t v, uint32_t s, uint32_t a, uint32_t b, uint32_t k);
  // n steps leaped through empty bricks. Ignored for a done lane.
  void leap(uint32_t lane, uint32_t n);

  bool done(uint32_t lane) const { return lanes_[lane].done; }
  bool all_done() const;
  uint32_t running_max(uint32_t lane) const { return lanes_[lane].max; }
  uint32_t running_min(uint32_t lane) const { return lanes_[lane].min; }
  uint32_t lanes() const { return uint32_t(lanes_.size()); }

  // The lane's base-plane pixel (its value once the bundle has ended).
  BpPixel pixel(uint32_t lane) const;

  // q(x) = x + (x >> 7): 8-bit 0..255 -> 0..256.
  static uint32_t q8(uint32_t x) { return x + (x >> 7); }
  // U0.16-ish accumulator 0..65536 -> 8 bits: min(255, (X*255 + 32768) >> 16).
  static uint32_t to8(uint32_t x) { return std::min<uint32_t>(255, (x * 255u + 32768u) >> 16); }
  // Average's U8.8 mean: count ? (sum*256 + count/2) / count : 0.
  static uint32_t mean88(uint32_t sum, uint32_t count);

 private:
  struct Lane {
    bool done = false;
    bool seen = false;  // minip: a sample or leap happened
    uint32_t max = 0, min = 255;
    uint32_t sum = 0, count = 0;
    uint32_t acc_a = 0, acc_r = 0, acc_g = 0, acc_b = 0;  // composite
    uint32_t value = 0;
    uint16_t depth = kNoDepth;
    uint16_t hit_a = 0, hit_b = 0, hit_k = 0;
    // firsthit: the last sample below the threshold (sub-voxel hit position).
    int32_t prev_s = -2;
    uint32_t prev_v = 0, prev_a = 0, prev_b = 0;
    int8_t step_a = 0, step_b = 0;
  };
  void set_hit(Lane& l, uint32_t s, uint32_t a, uint32_t b, uint32_t k) const;

  const FrameConfig& cfg_;
  std::vector<Lane> lanes_;
};

}  // namespace tvr
