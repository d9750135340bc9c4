// FrameConfig::validate() and the constant look-up tables (ref/README.md sections 0 and 8).
// Twin: the error checks of tvr_csr / tvr_top (STATUS error codes) and the LUT contents.
#include "tvr/frame_config.h"

#include <cmath>
#include <sstream>

namespace tvr {

namespace {

std::string bad(const std::string& field, long long value, const std::string& rule) {
  std::ostringstream s;
  s << "frame config: " << field << " = " << value << " is out of range (" << rule << ")";
  return s.str();
}

std::string check_line(const char* name, const LineParams& l) {
  std::string f = std::string(name);
  if (l.den < 1 || l.den > (1u << 18) - 1) return bad(f + ".den", l.den, "1 .. 2^18-1");
  if (l.num > l.den) return bad(f + ".num", l.num, "0 .. den");
  if (l.init >= l.den) return bad(f + ".init", l.init, "0 .. den-1");
  return {};
}

}  // namespace

std::string FrameConfig::validate() const {
  static const char* kDimNames[3] = {"dims.x", "dims.y", "dims.z"};
  for (int i = 0; i < 3; ++i)
    if (dims[i] < 1 || dims[i] > 256) return bad(kDimNames[i], dims[i], "1 .. 256");
  if (lanes != 1 && lanes != 2 && lanes != 4 && lanes != 8) return bad("lanes", lanes, "1, 2, 4 or 8");
  const uint32_t sy = (dims[0] + lanes - 1) / lanes;
  if (stride_y != sy) return bad("stride_y", stride_y, "must be ceil(nx / lanes) = " + std::to_string(sy));
  if (stride_z != sy * dims[1]) return bad("stride_z", stride_z, "must be stride_y * ny = " + std::to_string(sy * dims[1]));
  if (mode > Mode::Composite) return bad("mode", int(mode), "0 .. 4");
  if (op > Op::Slice) return bad("op", int(op), "0 render, 1 slice");
  if (out_w < 1 || out_w > 1024) return bad("out_w", out_w, "1 .. 1024");
  if (out_h < 1 || out_h > 1024) return bad("out_h", out_h, "1 .. 1024");
  if (op == Op::Slice) return {};

  if (k_axis > 2) return bad("k_axis", k_axis, "0 .. 2");
  if (auto e = check_line("line_a", line_a); !e.empty()) return e;
  if (auto e = check_line("line_b", line_b); !e.empty()) return e;
  if (bp_w < 1 || bp_w > 512) return bad("bp_w", bp_w, "1 .. 512");
  if (bp_h < 1 || bp_h > 512) return bad("bp_h", bp_h, "1 .. 512");
  if (i0 < -255 || i0 > 0) return bad("i0", i0, "-255 .. 0");
  if (j0 < -255 || j0 > 0) return bad("j0", j0, "-255 .. 0");
  if (threshold > 255) return bad("threshold", threshold, "0 .. 255");
  if (opacity_limit > 65536) return bad("opacity_limit", opacity_limit, "0 .. 65536");
  if (subvoxel && mode != Mode::FirstHit) return "frame config: the sub-voxel hit position needs mode firsthit";
  if (white_material && (mode != Mode::FirstHit || !shade)) return "frame config: the white material needs firsthit with shading";
  for (int32_t m : slope)
    if (m < -65536 || m > 65536) return bad("slope", m, "-65536 .. 65536 (Q1.16)");
  if (normals > NormalMethod::Sobel) return bad("normals", int(normals), "0 .. 3");
  if (smooth_k != 0 && smooth_k != 3 && smooth_k != 5) return bad("smooth_k", smooth_k, "0, 3 or 5");
  if (max_jump < 1 || max_jump > 15) return bad("max_jump", max_jump, "1 .. 15");
  if (shade && mode != Mode::FirstHit && mode != Mode::Composite)
    return "frame config: shading needs a surface: mode must be firsthit or composite";
  if (smooth_thr < -16384 || smooth_thr > 16384) return bad("smooth_thr", smooth_thr, "-16384 .. 16384 (Q1.14)");
  for (int i = 0; i < 3; ++i) {
    if (normal_scale[i] < 1 || normal_scale[i] > 256) return bad("normal_scale", normal_scale[i], "1 .. 256");
    if (gradient_scale[i] < 1 || gradient_scale[i] > 256) return bad("gradient_scale", gradient_scale[i], "1 .. 256");
    if (light[i] < -16384 || light[i] > 16384) return bad("light", light[i], "-16384 .. 16384 (Q1.14)");
    if (view[i] < -16384 || view[i] > 16384) return bad("view", view[i], "-16384 .. 16384 (Q1.14)");
  }
  if (ka > 256) return bad("ka", ka, "0 .. 256");
  if (kd > 256) return bad("kd", kd, "0 .. 256");
  if (ks > 256) return bad("ks", ks, "0 .. 256");
  for (uint32_t v : spec)
    if (v > 255) return bad("spec", v, "0 .. 255");
  for (uint32_t v : rsqrt)
    if (v >= (1u << 20)) return bad("rsqrt", v, "20 bits");
  return {};
}

std::array<uint32_t, kRsqrtLutSize> make_rsqrt_lut() {
  std::array<uint32_t, kRsqrtLutSize> lut{};
  for (int i = 0; i < kRsqrtLutSize; ++i)
    lut[i] = uint32_t(std::llround(std::ldexp(1.0, 30) / std::sqrt((i + 128.5) * 32768.0)));
  return lut;
}

std::array<uint32_t, kSpecLutSize> make_spec_lut(double shininess) {
  std::array<uint32_t, kSpecLutSize> lut{};
  for (int x = 0; x < kSpecLutSize; ++x)
    lut[x] = uint32_t(std::llround(255.0 * std::pow(x / 255.0, shininess)));
  return lut;
}

}  // namespace tvr
