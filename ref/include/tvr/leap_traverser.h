// tvr::BrickScan / tvr::BrickMap: per-brick [min, max] of the volume (bricks of B^3 voxels
// from the origin, the last ones partial), built by one scan. Twin of tvr_brick_scan.
// tvr::LeapTraverser: the bundle interval and the walk with space leaping (ref/README.md
// sections 4 and 5), emitting SAMPLE and LEAP beats. Twin of tvr_leap_traverser.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "tvr/compositor.h"
#include "tvr/frame_config.h"
#include "tvr/ray_dispatch.h"
#include "tvr/template_gen.h"
#include "tvr/volume.h"

namespace tvr {

constexpr uint32_t kBrickLog2 = 3;  // B = 8, the RTL's BrickLog2 default

struct BrickMap {
  uint32_t lb = kBrickLog2;
  std::array<uint32_t, 3> bdims{0, 0, 0};  // bricks along x, y, z
  std::vector<uint8_t> min, max;           // [bx + bdims.x * (by + bdims.y * bz)]
  size_t index(uint32_t bx, uint32_t by, uint32_t bz) const { return bx + size_t(bdims[0]) * (by + size_t(bdims[1]) * bz); }
};

class BrickScan {
 public:
  static BrickMap run(const Volume& vol, uint32_t lb = kBrickLog2);
};

struct Beat {
  enum class Kind : uint8_t { Sample, Leap } kind = Kind::Sample;
  uint32_t s = 0;     // step
  uint32_t n = 0;     // Leap: steps leaped
  uint32_t mask = 0;  // Sample: lanes inside the volume (bit l)
  int32_t a_lo = 0;   // a of lane 0 at s (lane l: a_lo + l)
  int32_t b = 0;      // b at s
  uint32_t k = 0;     // k at s
};

class LeapTraverser {
 public:
  LeapTraverser(const FrameConfig& cfg, const TemplateGen& tpl, const BrickMap& bricks);

  struct Interval {
    uint32_t s_start = 0, s_end = 0;  // empty when s_start >= s_end
  };
  // Section 4: the steps at which the bundle meets the volume.
  Interval interval(const Bundle& b) const;

  void begin(const Bundle& b);
  // The next beat; `comp` supplies the lanes' done flags and running max/min.
  // False once the bundle is finished.
  bool next(const Compositor& comp, Beat& beat);
  // The bundle ended before s_end because every lane was done.
  bool early_terminated() const { return early_term_; }

 private:
  bool lane_inside(uint32_t l, int32_t a_lo) const { int32_t a = a_lo + int32_t(l); return a >= 0 && a < na_; }
  uint32_t boundary(uint32_t s, int32_t a_lo, int32_t b) const;  // s_next before min with s_end
  bool empty(const Compositor& comp, int32_t a_lo, int32_t b, uint32_t k) const;
  bool brick_empty(uint32_t ba, uint32_t bb, uint32_t bk, uint32_t lane, const Compositor& comp) const;
  void fill(Beat& beat, uint32_t s) const;

  const FrameConfig& cfg_;
  const TemplateGen& tpl_;
  const BrickMap& bricks_;
  uint32_t k_axis_, a_axis_, b_axis_;
  int32_t na_, nb_, nk_;
  uint32_t lb_, lanes_;
  std::array<uint32_t, 257> alpha_prefix_{};  // pc[v] = # TF entries < v with alpha > 0

  Bundle bundle_;
  uint32_t s_ = 0, s_end_ = 0, run_end_ = 0;  // [s_, run_end_): samples of a non-empty brick run
  bool early_term_ = false;
  bool after_leap_ = false;  // the last beat was a LEAP (sub-voxel firsthit samples its last step)
};

}  // namespace tvr
