// Pixel-exact comparison of two output images (rgba and depth), and a diff image for eyes.
#pragma once
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "tvr/base_plane.h"

namespace tvr_tb {

struct PixelDiff {
  int x = 0, y = 0;
  uint32_t rtl_rgba = 0, ref_rgba = 0;
  uint16_t rtl_depth = 0, ref_depth = 0;
};

inline size_t count_differences(const tvr::Image& rtl, const tvr::Image& ref) {
  if (rtl.w != ref.w || rtl.h != ref.h) return size_t(std::max(rtl.w * rtl.h, ref.w * ref.h));
  size_t n = 0;
  for (size_t i = 0; i < ref.rgba.size(); ++i) n += rtl.rgba[i] != ref.rgba[i] || rtl.depth[i] != ref.depth[i];
  return n;
}

// The first differing pixel in raster order (sizes must match).
inline std::optional<PixelDiff> first_difference(const tvr::Image& rtl, const tvr::Image& ref) {
  for (int y = 0; y < ref.h; ++y)
    for (int x = 0; x < ref.w; ++x) {
      const size_t i = size_t(y) * ref.w + x;
      if (rtl.rgba[i] != ref.rgba[i] || rtl.depth[i] != ref.depth[i])
        return PixelDiff{x, y, rtl.rgba[i], ref.rgba[i], rtl.depth[i], ref.depth[i]};
    }
  return std::nullopt;
}

// |rtl - ref| per channel, times 4; pixels that differ only in depth are magenta.
inline tvr::Image diff_image(const tvr::Image& rtl, const tvr::Image& ref) {
  tvr::Image d;
  d.w = ref.w;
  d.h = ref.h;
  d.rgba.resize(ref.rgba.size());
  d.depth.assign(ref.rgba.size(), tvr::kNoDepth);
  for (size_t i = 0; i < ref.rgba.size(); ++i) {
    uint32_t c[3];
    for (int k = 0; k < 3; ++k) {
      const int a = (rtl.rgba[i] >> (8 * k)) & 255, b = (ref.rgba[i] >> (8 * k)) & 255;
      c[k] = uint32_t(std::min(255, 4 * std::abs(a - b)));
    }
    if (rtl.rgba[i] == ref.rgba[i] && rtl.depth[i] != ref.depth[i]) c[0] = 255, c[1] = 0, c[2] = 255;
    d.rgba[i] = tvr::pack_rgba(c[0], c[1], c[2], 255);
  }
  return d;
}

}  // namespace tvr_tb
