// tvr::warp_image and configure_warp (ref/README.md section 9): the affine map from viewport
// pixels to base-plane image coordinates (host, float -> Q15.16) and the nearest / bilinear
// resampling of the base-plane image into the viewport. Twin: rtl/tvr_warp.sv.
#include "tvr/warp.h"

#include <cmath>
#include <string>

#include "tvr/error.h"
#include "tvr/view.h"
#include "tvr/volume.h"

namespace tvr {

namespace {

constexpr int64_t kQ16 = 65536;

int32_t to_q16(double x, const char* name) {
  const double q = std::round(x * double(kQ16));
  if (!std::isfinite(q) || q < -2147483648.0 || q > 2147483647.0)
    throw Error(std::string("warp: ") + name + " = " + std::to_string(x) + " does not fit Q15.16");
  return int32_t(q);
}

BpPixel background() { return BpPixel{}; }  // rgba 0, depth kNoDepth

}  // namespace

void configure_warp(FrameConfig& cfg, const Volume& vol, const View& view, const ViewBasis& basis) {
  if (view.viewport_w < 1 || view.viewport_w > 1024 || view.viewport_h < 1 || view.viewport_h > 1024)
    throw Error("warp: viewport " + std::to_string(view.viewport_w) + "x" + std::to_string(view.viewport_h) +
                " is out of range (1..1024 each)");
  if (cfg.k_axis > 2) throw Error("warp: k_axis = " + std::to_string(cfg.k_axis) + " is not an axis (set the axes first)");
  const int ka = int(cfg.k_axis), aa = (ka + 1) % 3, ba = (ka + 2) % 3;
  const double sa = vol.spacing[aa], sb = vol.spacing[ba], sk = vol.spacing[ka];
  const int nk = int(cfg.dims[ka]);

  // Ray (i, j) starts at index point (a = i, b = j, k = k(0)) and projects on the view plane at
  // (u, v) = A (i, j) + t0.
  glm::dvec3 p0(0.0);
  p0[ka] = (cfg.k_dir ? nk - 1 : 0) * sk;
  const glm::dvec3 d0 = p0 - basis.vrp;
  const double a00 = sa * basis.u[aa], a01 = sb * basis.u[ba];
  const double a10 = sa * basis.v[aa], a11 = sb * basis.v[ba];
  const double t0u = glm::dot(d0, basis.u), t0v = glm::dot(d0, basis.v);
  const double det = a00 * a11 - a01 * a10;
  if (!(std::abs(det) > 1e-12 * sa * sb)) throw Error("warp: the view plane is parallel to the principal axis");

  // Pixel (x, y) -> (u, v): centres at x + 0.5, y + 0.5, y down.
  const auto& win = basis.window;
  const double du = (win[1] - win[0]) / view.viewport_w, dv = (win[3] - win[2]) / view.viewport_h;
  if (!(du > 0.0) || !(dv > 0.0)) throw Error("warp: the window is empty");
  // (u, v) = (umin + 0.5 du, vmax - 0.5 dv) + (du, 0) x + (0, -dv) y
  const double u0 = win[0] + 0.5 * du - t0u, v0 = win[3] - 0.5 * dv - t0v;
  // (i, j) = A^-1 (u - t0u, v - t0v); column = i - i0, row = j - j0.
  const double b00 = a11 / det, b01 = -a01 / det, b10 = -a10 / det, b11 = a00 / det;
  const double m00 = b00 * du, m01 = -b01 * dv, m10 = b10 * du, m11 = -b11 * dv;
  const double tc = b00 * u0 + b01 * v0 - cfg.i0, tr = b10 * u0 + b11 * v0 - cfg.j0;

  cfg.warp_m = {to_q16(m00, "M00"), to_q16(m01, "M01"), to_q16(m10, "M10"), to_q16(m11, "M11")};
  cfg.warp_t = {to_q16(tc, "T0"), to_q16(tr, "T1")};
  cfg.out_w = uint32_t(view.viewport_w);
  cfg.out_h = uint32_t(view.viewport_h);

  // The map is evaluated in int32: every viewport corner must stay in range.
  for (int64_t y : {int64_t(0), int64_t(cfg.out_h - 1)})
    for (int64_t x : {int64_t(0), int64_t(cfg.out_w - 1)}) {
      const int64_t u = cfg.warp_t[0] + cfg.warp_m[0] * x + cfg.warp_m[1] * y;
      const int64_t v = cfg.warp_t[1] + cfg.warp_m[2] * x + cfg.warp_m[3] * y;
      if (u < INT32_MIN || u > INT32_MAX || v < INT32_MIN || v > INT32_MAX)
        throw Error("warp: the viewport maps outside the Q15.16 range of the base plane (window too large)");
    }
}

Image warp_image(const FrameConfig& cfg, const BasePlaneImage& bp) {
  if (cfg.out_w < 1 || cfg.out_w > 1024 || cfg.out_h < 1 || cfg.out_h > 1024)
    throw Error("warp: viewport " + std::to_string(cfg.out_w) + "x" + std::to_string(cfg.out_h) + " is out of range (1..1024 each)");
  if (bp.w < 0 || bp.h < 0 || bp.px.size() != size_t(bp.w) * size_t(bp.h))
    throw Error("warp: base-plane image size does not match its pixels");
  Image img;
  img.w = int(cfg.out_w);
  img.h = int(cfg.out_h);
  img.rgba.assign(size_t(img.w) * img.h, 0);
  img.depth.assign(size_t(img.w) * img.h, kNoDepth);
  const BpPixel bg = background();
  auto tap = [&](int64_t c, int64_t r) -> const BpPixel& {
    return (c < 0 || r < 0 || c >= bp.w || r >= bp.h) ? bg : bp.at(int(c), int(r));
  };
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) {
      const int64_t u = int64_t(cfg.warp_t[0]) + int64_t(cfg.warp_m[0]) * x + int64_t(cfg.warp_m[1]) * y;
      const int64_t v = int64_t(cfg.warp_t[1]) + int64_t(cfg.warp_m[2]) * x + int64_t(cfg.warp_m[3]) * y;
      const BpPixel& near = tap((u + (1 << 15)) >> 16, (v + (1 << 15)) >> 16);
      const size_t o = size_t(y) * img.w + x;
      img.depth[o] = near.depth;
      if (!cfg.bilinear) {
        img.rgba[o] = near.rgba;
        continue;
      }
      const int64_t c0 = u >> 16, r0 = v >> 16, fx = (u >> 8) & 255, fy = (v >> 8) & 255;
      const BpPixel* p[4] = {&tap(c0, r0), &tap(c0 + 1, r0), &tap(c0, r0 + 1), &tap(c0 + 1, r0 + 1)};
      const int64_t wt[4] = {(256 - fx) * (256 - fy), fx * (256 - fy), (256 - fx) * fy, fx * fy};
      uint32_t out = 0;
      for (int ch = 0; ch < 4; ++ch) {
        int64_t s = 0;
        for (int t = 0; t < 4; ++t) s += wt[t] * ((p[t]->rgba >> (8 * ch)) & 255);
        out |= uint32_t((s + (1 << 15)) >> 16) << (8 * ch);
      }
      img.rgba[o] = out;
    }
  return img;
}

}  // namespace tvr
