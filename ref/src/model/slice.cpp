// tvr::make_slice_config and tvr::slice_image (ref/README.md section 10): the host maths that
// places an axial / coronal / sagittal / oblique plane in the viewport, and the nearest /
// trilinear resampling of the volume on it. Twin: rtl/tvr_slice.sv.
#include "tvr/slice.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/glm.hpp>

#include "tvr/error.h"

namespace tvr {

namespace {

int32_t to_q16(double x, const std::string& name) {
  const double q = std::round(x * 65536.0);
  if (!std::isfinite(q) || q < -2147483648.0 || q > 2147483647.0)
    throw Error("slice: " + name + " = " + std::to_string(x) + " does not fit Q15.16");
  return int32_t(q);
}

glm::dvec3 arr(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

void check_slice_axes(const std::array<double, 6>& axes) {
  const glm::dvec3 s_dir(axes[0], axes[1], axes[2]), t_dir(axes[3], axes[4], axes[5]);
  const double ls = glm::length(s_dir), lt = glm::length(t_dir);
  if (!(ls > 1e-12) || !std::isfinite(ls)) throw Error("slice: --axes: the first direction is zero");
  if (!(lt > 1e-12) || !std::isfinite(lt)) throw Error("slice: --axes: the second direction is zero");
  const glm::dvec3 su = s_dir / ls;
  if (!(glm::length(t_dir - glm::dot(t_dir, su) * su) > 1e-9 * lt)) throw Error("slice: --axes: the two directions are parallel");
}

FrameConfig make_slice_config(const Volume& vol, const SliceOptions& options, uint32_t lanes) {
  for (int c = 0; c < 3; ++c) {
    if (vol.dims[c] < 1 || vol.dims[c] > kMaxDim)
      throw Error("slice: volume " + vol.name + " dims must be 1..256 per axis");
    if (!(vol.spacing[c] > 0.0 && std::isfinite(vol.spacing[c])))
      throw Error("slice: volume " + vol.name + " has a spacing that is not positive");
  }
  if (lanes != 1 && lanes != 2 && lanes != 4 && lanes != 8)
    throw Error("slice: lanes " + std::to_string(lanes) + " is not 1, 2, 4 or 8");
  if (options.viewport_w < 1 || options.viewport_w > 1024 || options.viewport_h < 1 || options.viewport_h > 1024)
    throw Error("slice: viewport " + std::to_string(options.viewport_w) + "x" + std::to_string(options.viewport_h) +
                " is out of range (1..1024 each)");
  if (options.preset && options.axes) throw Error("slice: --preset and --axes both given; choose one");
  if (!(options.position >= 0.0 && options.position <= 1.0))
    throw Error("slice: position " + std::to_string(options.position) + " is out of range (0 .. 1)");

  // In-plane directions (world) and the fixed axis of a preset.
  glm::dvec3 s_dir(1, 0, 0), t_dir(0, 1, 0);
  int fixed = 2;
  const std::string preset = options.preset.value_or("axial");
  if (options.axes) {
    const auto& ax = *options.axes;
    s_dir = {ax[0], ax[1], ax[2]};
    t_dir = {ax[3], ax[4], ax[5]};
    fixed = -1;
    check_slice_axes(ax);
  } else if (preset == "axial") {
    s_dir = {1, 0, 0}, t_dir = {0, 1, 0}, fixed = 2;
  } else if (preset == "coronal") {
    s_dir = {1, 0, 0}, t_dir = {0, 0, 1}, fixed = 1;
  } else if (preset == "sagittal") {
    s_dir = {0, 1, 0}, t_dir = {0, 0, 1}, fixed = 0;
  } else {
    throw Error("slice: unknown preset '" + preset + "' (axial, coronal, sagittal)");
  }

  // Gram-Schmidt in world space.
  const glm::dvec3 su = s_dir / glm::length(s_dir);
  glm::dvec3 tu = t_dir - glm::dot(t_dir, su) * su;
  tu /= glm::length(tu);
  const glm::dvec3 nrm = glm::cross(su, tu);

  // Slice centre in index space.
  const glm::dvec3 dims(vol.dims[0], vol.dims[1], vol.dims[2]), sp = arr(vol.spacing);
  glm::dvec3 centre = (dims - 1.0) * 0.5;
  if (options.origin) {
    centre = arr(*options.origin);
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(centre[c])) throw Error("slice: --origin is not a finite point");
  } else if (fixed >= 0) {
    centre[fixed] = options.position * (dims[fixed] - 1.0);
  }
  const glm::dvec3 cw = centre * sp;

  // The cut: the plane meets the volume's box [-0.5, n-0.5] (world) in a polygon whose
  // vertices lie on the box edges; its extent along S and T around the centre sets the scale.
  const glm::dvec3 lo = -0.5 * sp, hi = (dims - 0.5) * sp;
  auto corner = [&](int i) { return glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
  double half_s = -1.0, half_t = -1.0;
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;
      const glm::dvec3 p = corner(i), q = corner(i | bit);
      const double fp = glm::dot(p - cw, nrm), fq = glm::dot(q - cw, nrm);
      if ((fp > 0 && fq > 0) || (fp < 0 && fq < 0)) continue;
      const glm::dvec3 x = (fp == fq) ? p : p + (q - p) * (fp / (fp - fq));
      const glm::dvec3 ends[2] = {x, (fp == fq) ? q : x};
      for (const glm::dvec3& e : ends) {
        half_s = std::max(half_s, std::abs(glm::dot(e - cw, su)));
        half_t = std::max(half_t, std::abs(glm::dot(e - cw, tu)));
      }
    }
  if (half_s < 0.0) throw Error("slice: the plane does not cut the volume");
  const double scale = std::max(2.0 * half_s / options.viewport_w, 2.0 * half_t / options.viewport_h);
  if (!(scale > 1e-9)) throw Error("slice: the plane only touches the volume");

  // Per-pixel steps in index space, and the centre of pixel (0, 0).
  const glm::dvec3 s_idx = scale * su / sp, t_idx = scale * tu / sp;
  const glm::dvec3 o_idx = centre - 0.5 * (options.viewport_w - 1) * s_idx - 0.5 * (options.viewport_h - 1) * t_idx;

  FrameConfig cfg;
  cfg.op = Op::Slice;
  for (int c = 0; c < 3; ++c) cfg.dims[c] = uint32_t(vol.dims[c]);
  cfg.lanes = lanes;
  cfg.stride_y = (cfg.dims[0] + lanes - 1) / lanes;
  cfg.stride_z = cfg.stride_y * cfg.dims[1];
  cfg.out_w = uint32_t(options.viewport_w);
  cfg.out_h = uint32_t(options.viewport_h);
  cfg.trilinear = options.trilinear;
  static const char* kAxis = "xyz";
  for (int c = 0; c < 3; ++c) {
    cfg.slice_o[c] = to_q16(o_idx[c], std::string("origin ") + kAxis[c]);
    cfg.slice_s[c] = to_q16(s_idx[c], std::string("step S ") + kAxis[c]);
    cfg.slice_t[c] = to_q16(t_idx[c], std::string("step T ") + kAxis[c]);
    for (int64_t y : {int64_t(0), int64_t(cfg.out_h - 1)})
      for (int64_t x : {int64_t(0), int64_t(cfg.out_w - 1)}) {
        const int64_t p = cfg.slice_o[c] + x * cfg.slice_s[c] + y * cfg.slice_t[c];
        if (p < INT32_MIN || p > INT32_MAX) throw Error("slice: the viewport corners do not fit Q15.16");
      }
  }
  if (std::string e = cfg.validate(); !e.empty()) throw Error("slice: " + e);
  return cfg;
}

Image slice_image(const FrameConfig& cfg, const Volume& vol) {
  for (int c = 0; c < 3; ++c)
    if (cfg.dims[c] != uint32_t(vol.dims[c])) throw Error("slice: volume " + vol.name + " dims differ from the frame configuration");
  if (vol.data.size() != vol.size()) throw Error("slice: volume " + vol.name + " has no data");
  if (cfg.out_w < 1 || cfg.out_w > 1024 || cfg.out_h < 1 || cfg.out_h > 1024)
    throw Error("slice: viewport " + std::to_string(cfg.out_w) + "x" + std::to_string(cfg.out_h) + " is out of range (1..1024 each)");
  Image img;
  img.w = int(cfg.out_w);
  img.h = int(cfg.out_h);
  img.rgba.resize(size_t(img.w) * img.h);
  img.depth.assign(size_t(img.w) * img.h, kNoDepth);
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) {
      int64_t p[3];
      for (int c = 0; c < 3; ++c) p[c] = int64_t(cfg.slice_o[c]) + int64_t(cfg.slice_s[c]) * x + int64_t(cfg.slice_t[c]) * y;
      uint32_t value;
      if (!cfg.trilinear) {
        int q[3];
        for (int c = 0; c < 3; ++c) q[c] = int((p[c] + (1 << 15)) >> 16);
        value = vol.at_or_zero(q[0], q[1], q[2]);
      } else {
        int q0[3];
        int64_t f[3];
        for (int c = 0; c < 3; ++c) {
          q0[c] = int(p[c] >> 16);
          f[c] = (p[c] >> 8) & 255;
        }
        uint64_t sum = 0;
        for (int t = 0; t < 8; ++t) {
          int64_t wgt = 1;
          int q[3];
          for (int c = 0; c < 3; ++c) {
            const bool up = (t >> c) & 1;
            q[c] = q0[c] + (up ? 1 : 0);
            wgt *= up ? f[c] : 256 - f[c];
          }
          sum += uint64_t(wgt) * vol.at_or_zero(q[0], q[1], q[2]);
        }
        value = uint32_t((sum + (1u << 23)) >> 24);
      }
      img.rgba[size_t(y) * img.w + x] = gray_rgba(value);
    }
  return img;
}

}  // namespace tvr
