// tvr::RayDispatch: bundles of P rays in row order of the base plane (ref/README.md
// section 3): row r = 0..Hb-1 (j = j0 + r), bottom-up (Hb-1 .. 0) when bp_bottom_up(cfg),
// columns c = 0, P, 2P, .. < Wb, lane l is ray i = i0 + c + l, dead when c + l >= Wb.
// Twin of tvr_ray_dispatch.
#pragma once
#include <cstdint>

#include "tvr/frame_config.h"

namespace tvr {

struct Bundle {
  uint32_t row = 0, col = 0;  // base-plane row r and first column c
  int32_t i_lo = 0;           // i of lane 0 (i_hi = i_lo + P - 1)
  int32_t j = 0;
  uint32_t live = 0;          // lanes 0 .. live-1 produce pixels
};

// The base plane goes bottom-up (rows Hb-1 .. 0) when the warp's M11 < 0: the viewport's
// first rows need its last rows. The order of the bundles, and of the base-plane pixel stream
// from the compositor through shading to the warp; no pixel depends on it.
inline bool bp_bottom_up(const FrameConfig& cfg) { return cfg.warp_m[3] < 0; }

// The image row of the n-th row in stream order (n = 0 .. Hb-1).
inline uint32_t bp_stream_row(const FrameConfig& cfg, uint32_t n) {
  return bp_bottom_up(cfg) ? cfg.bp_h - 1 - n : n;
}

class RayDispatch {
 public:
  explicit RayDispatch(const FrameConfig& cfg) : cfg_(cfg) {}

  uint32_t bundles_per_row() const { return (cfg_.bp_w + cfg_.lanes - 1) / cfg_.lanes; }
  uint32_t bundles() const { return bundles_per_row() * cfg_.bp_h; }
  // Bundle number n of row r (n = 0 .. bundles_per_row()-1).
  Bundle bundle(uint32_t row, uint32_t n) const;

  // Stepper in stream order: the next bundle, false after the last.
  bool next(Bundle& out);

 private:
  const FrameConfig& cfg_;
  uint32_t row_ = 0, n_ = 0;
};

}  // namespace tvr
