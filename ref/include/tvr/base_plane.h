// Images between the stages: the base-plane image (ray results in raster order of the base
// plane) and the output image (viewport or slice).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tvr {

constexpr uint16_t kNoDepth = 0xFFFF;

// One ray's result (ref/README.md section 7): what tvr_pkg::bp_pixel_t carries, plus the
// U8.8 mean of `average` for --base-plane-out.
struct BpPixel {
  uint32_t rgba = 0;  // r in bits 7:0, g 15:8, b 23:16, a 31:24
  uint16_t depth = kNoDepth;
  uint16_t hit_a = 0, hit_b = 0, hit_k = 0;
  uint16_t mean88 = 0;
  // Sub-voxel firsthit: the step from the voxel before the hit to the hit voxel along a and b
  // (-1, 0, 1; 0 when the ray entered the volume at the hit).
  int8_t step_a = 0, step_b = 0;
  bool hit() const { return depth != kNoDepth; }
};

struct BasePlaneImage {
  int w = 0, h = 0;
  std::vector<BpPixel> px;  // row-major, w*h
  BpPixel& at(int c, int r) { return px[size_t(r) * w + c]; }
  const BpPixel& at(int c, int r) const { return px[size_t(r) * w + c]; }
};

struct Image {
  int w = 0, h = 0;
  std::vector<uint32_t> rgba;   // as BpPixel::rgba
  std::vector<uint16_t> depth;  // kNoDepth where nothing was hit
};

inline uint32_t pack_rgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a) { return r | (g << 8) | (b << 16) | (a << 24); }
inline uint32_t gray_rgba(uint32_t v) { return pack_rgba(v, v, v, 255); }

}  // namespace tvr
