// FrameConfig -> register writes, and the error code tvr_csr derives from the registers.
// Twin: tvr_csr (rtl/tvr_csr.sv); the register map is rtl/README.md's.
#include "tvr/regmap.h"

#include "tvr/error.h"

namespace tvr {

namespace {

uint32_t field(const char* name, uint64_t value, int bits) {
  if (value >= (uint64_t(1) << bits))
    throw Error(std::string("register_writes: ") + name + " = " + std::to_string(value) + " does not fit " +
                std::to_string(bits) + " bits");
  return uint32_t(value);
}

uint32_t field(const char* name, int64_t value, int bits, bool is_signed) {
  if (!is_signed) {
    if (value < 0) throw Error(std::string("register_writes: ") + name + " = " + std::to_string(value) + " is negative");
    return field(name, uint64_t(value), bits);
  }
  const int64_t lo = -(int64_t(1) << (bits - 1)), hi = (int64_t(1) << (bits - 1)) - 1;
  if (value < lo || value > hi)
    throw Error(std::string("register_writes: ") + name + " = " + std::to_string(value) + " does not fit a signed " +
                std::to_string(bits) + "-bit field");
  return uint32_t(value) & uint32_t((uint64_t(1) << bits) - 1);
}

uint32_t dim_m1(const char* name, uint32_t d) {
  if (d < 1 || d > 256)
    throw Error(std::string("register_writes: ") + name + " = " + std::to_string(d) + " is outside 1 .. 256");
  return d - 1;
}

uint32_t triple9(const char* name, const std::array<uint32_t, 3>& v) {
  return field(name, v[0], 9) | (field(name, v[1], 9) << 10) | (field(name, v[2], 9) << 20);
}

}  // namespace

std::vector<RegWrite> register_writes(const FrameConfig& c) {
  std::vector<RegWrite> w;
  w.reserve(64 + 3 + kTfLutSize + kSpecLutSize + kRsqrtLutSize);
  auto put = [&](uint32_t addr, uint32_t data) { w.push_back({addr, data}); };
  // Options of the reference the core does not have yet: no register bit can ask for them.
  if (c.op == Op::Render && c.white_material) throw Error("register map: the core has no white material (--material white)");
  if (c.op == Op::Render && c.subvoxel) throw Error("register map: the core has no sub-voxel hit position (--hit subvoxel)");
  put(reg::kOp, field("op", uint64_t(c.op), 1));
  put(reg::kVolDims, dim_m1("dims.x", c.dims[0]) | (dim_m1("dims.y", c.dims[1]) << 8) | (dim_m1("dims.z", c.dims[2]) << 16));
  put(reg::kVolSy, field("stride_y", c.stride_y, 17));
  put(reg::kVolSz, field("stride_z", c.stride_z, 25));
  put(reg::kAxes, field("k_axis", c.k_axis, 2) | (uint32_t(c.k_dir) << 4));
  put(reg::kLineANum, field("line_a.num", c.line_a.num, 18));
  put(reg::kLineADen, field("line_a.den", c.line_a.den, 18));
  put(reg::kLineAInit, field("line_a.init", c.line_a.init, 18));
  put(reg::kLineFlags, uint32_t(c.line_a.neg) | (uint32_t(c.line_b.neg) << 1));
  put(reg::kLineBNum, field("line_b.num", c.line_b.num, 18));
  put(reg::kLineBDen, field("line_b.den", c.line_b.den, 18));
  put(reg::kLineBInit, field("line_b.init", c.line_b.init, 18));
  put(reg::kBpI0, field("i0", c.i0, 16, true));
  put(reg::kBpJ0, field("j0", c.j0, 16, true));
  put(reg::kBpSize, field("bp_w", c.bp_w, 16) | (field("bp_h", c.bp_h, 16) << 16));
  put(reg::kMode, field("mode", uint64_t(c.mode), 3) | (uint32_t(c.leap) << 4) | (uint32_t(c.shade) << 5) |
                      (uint32_t(c.normals == NormalMethod::Gradient || c.normals == NormalMethod::Sobel) << 6) |
                      (uint32_t(c.bilinear) << 7) | (uint32_t(c.trilinear) << 8) |
                      (uint32_t(c.normals == NormalMethod::PolygonMean || c.normals == NormalMethod::Sobel) << 9) | (field("smooth_k", c.smooth_k, 4) << 12) |
                      (field("max_jump", c.max_jump, 4) << 16));
  put(reg::kThreshold, field("threshold", c.threshold, 8));
  put(reg::kOpacity, field("opacity_limit", c.opacity_limit, 17));
  put(reg::kSmoothThr, field("smooth_thr", c.smooth_thr, 16, true));
  put(reg::kNScale, triple9("normal_scale", c.normal_scale));
  put(reg::kGScale, triple9("gradient_scale", c.gradient_scale));
  put(reg::kLightA, field("light.a", c.light[0], 16, true));
  put(reg::kLightB, field("light.b", c.light[1], 16, true));
  put(reg::kLightK, field("light.k", c.light[2], 16, true));
  put(reg::kViewA, field("view.a", c.view[0], 16, true));
  put(reg::kViewB, field("view.b", c.view[1], 16, true));
  put(reg::kViewK, field("view.k", c.view[2], 16, true));
  put(reg::kKaKdKs, triple9("ka/kd/ks", {c.ka, c.kd, c.ks}));
  put(reg::kWarpM00, uint32_t(c.warp_m[0]));
  put(reg::kWarpM01, uint32_t(c.warp_m[1]));
  put(reg::kWarpM10, uint32_t(c.warp_m[2]));
  put(reg::kWarpM11, uint32_t(c.warp_m[3]));
  put(reg::kWarpT0, uint32_t(c.warp_t[0]));
  put(reg::kWarpT1, uint32_t(c.warp_t[1]));
  put(reg::kOutSize, field("out_w", c.out_w, 16) | (field("out_h", c.out_h, 16) << 16));
  put(reg::kSliceOx, uint32_t(c.slice_o[0]));
  put(reg::kSliceOy, uint32_t(c.slice_o[1]));
  put(reg::kSliceOz, uint32_t(c.slice_o[2]));
  put(reg::kSliceSx, uint32_t(c.slice_s[0]));
  put(reg::kSliceSy, uint32_t(c.slice_s[1]));
  put(reg::kSliceSz, uint32_t(c.slice_s[2]));
  put(reg::kSliceTx, uint32_t(c.slice_t[0]));
  put(reg::kSliceTy, uint32_t(c.slice_t[1]));
  put(reg::kSliceTz, uint32_t(c.slice_t[2]));
  put(reg::kLutAddr, reg::kLutTf << 16);
  for (uint32_t v : c.tf) put(reg::kLutData, v);
  put(reg::kLutAddr, reg::kLutSpec << 16);
  for (uint32_t v : c.spec) put(reg::kLutData, field("spec", v, 8));
  put(reg::kLutAddr, reg::kLutRsqrt << 16);
  for (uint32_t v : c.rsqrt) put(reg::kLutData, field("rsqrt", v, 20));
  return w;
}

uint32_t config_error_code(const FrameConfig& c, uint32_t max_bp_w, uint32_t max_bp_h, uint32_t max_dim,
                           uint32_t features) {
  const bool has_shade = (features & reg::kFeatureShade) != 0;
  const bool render = c.op != Op::Slice;
  if ((!render && !(features & reg::kFeatureSlice)) || (c.shade && !has_shade) ||
      (render && c.leap && !(features & reg::kFeatureLeap)) ||
      (render && c.bilinear && !(features & reg::kFeatureBilinear)) ||
      (render && c.mode == Mode::Composite && !(features & reg::kFeatureComposite)))
    return reg::kErrFeature;
  const uint32_t sy = (c.dims[0] + c.lanes - 1) / c.lanes;
  if (c.stride_y != sy || c.stride_z != sy * c.dims[1]) return reg::kErrVolume;
  if (c.dims[0] > max_dim || c.dims[1] > max_dim || c.dims[2] > max_dim) return reg::kErrVolume;
  if (c.mode > Mode::Composite) return reg::kErrMode;
  if (c.out_w < 1 || c.out_w > 1024 || c.out_h < 1 || c.out_h > 1024) return reg::kErrViewport;
  if (c.op == Op::Slice) return reg::kErrNone;
  if (c.k_axis > 2) return reg::kErrAxes;
  auto bad_line = [](const LineParams& l) { return l.den == 0 || l.num > l.den || l.init >= l.den; };
  if (bad_line(c.line_a) || bad_line(c.line_b)) return reg::kErrLine;
  if (c.bp_w < 1 || c.bp_h < 1 || c.bp_w > max_bp_w || c.bp_h > max_bp_h) return reg::kErrBasePlane;
  if (c.i0 < -255 || c.i0 > 0 || c.j0 < -255 || c.j0 > 0) return reg::kErrBasePlane;
  if ((features & reg::kFeatureComposite) && c.opacity_limit > 65536) return reg::kErrParam;  // else not built
  if ((c.smooth_k != 0 && c.smooth_k != 3 && c.smooth_k != 5) || c.max_jump == 0) return reg::kErrMode;
  if (c.shade && c.mode != Mode::FirstHit && c.mode != Mode::Composite) return reg::kErrMode;
  if (!has_shade) return reg::kErrNone;  // the shading registers are not built
  auto out_q14 = [](int32_t v) { return v < -16384 || v > 16384; };
  if (out_q14(c.smooth_thr)) return reg::kErrParam;
  for (int i = 0; i < 3; ++i) {
    if (c.normal_scale[i] < 1 || c.normal_scale[i] > 256 || c.gradient_scale[i] < 1 || c.gradient_scale[i] > 256)
      return reg::kErrParam;
    if (out_q14(c.light[i]) || out_q14(c.view[i])) return reg::kErrParam;
  }
  if (c.ka > 256 || c.kd > 256 || c.ks > 256) return reg::kErrParam;
  return reg::kErrNone;
}

std::string register_name(uint32_t addr) {
  static const struct { uint32_t addr; const char* name; } kNames[] = {
      {reg::kCtrl, "CTRL"}, {reg::kStatus, "STATUS"}, {reg::kId, "ID"}, {reg::kParams, "PARAMS"},
      {reg::kOp, "OP"}, {reg::kVolDims, "VOL_DIMS"}, {reg::kVolSy, "VOL_SY"}, {reg::kVolSz, "VOL_SZ"},
      {reg::kAxes, "AXES"}, {reg::kLineANum, "LINE_A_NUM"}, {reg::kLineADen, "LINE_A_DEN"},
      {reg::kLineAInit, "LINE_A_INIT"}, {reg::kLineFlags, "LINE_FLAGS"}, {reg::kLineBNum, "LINE_B_NUM"},
      {reg::kLineBDen, "LINE_B_DEN"}, {reg::kLineBInit, "LINE_B_INIT"}, {reg::kBpI0, "BP_I0"},
      {reg::kBpJ0, "BP_J0"}, {reg::kBpSize, "BP_SIZE"}, {reg::kMode, "MODE"}, {reg::kThreshold, "THRESHOLD"},
      {reg::kOpacity, "OPACITY"}, {reg::kSmoothThr, "SMOOTH_THR"}, {reg::kNScale, "NSCALE"},
      {reg::kGScale, "GSCALE"}, {reg::kLightA, "LIGHT_A"}, {reg::kLightB, "LIGHT_B"}, {reg::kLightK, "LIGHT_K"},
      {reg::kViewA, "VIEW_A"}, {reg::kViewB, "VIEW_B"}, {reg::kViewK, "VIEW_K"}, {reg::kKaKdKs, "KAKDKS"},
      {reg::kWarpM00, "WARP_M00"}, {reg::kWarpM01, "WARP_M01"}, {reg::kWarpM10, "WARP_M10"},
      {reg::kWarpM11, "WARP_M11"}, {reg::kWarpT0, "WARP_T0"}, {reg::kWarpT1, "WARP_T1"},
      {reg::kOutSize, "OUT_SIZE"}, {reg::kSliceOx, "SLICE_OX"}, {reg::kSliceOy, "SLICE_OY"},
      {reg::kSliceOz, "SLICE_OZ"}, {reg::kSliceSx, "SLICE_SX"}, {reg::kSliceSy, "SLICE_SY"},
      {reg::kSliceSz, "SLICE_SZ"}, {reg::kSliceTx, "SLICE_TX"}, {reg::kSliceTy, "SLICE_TY"},
      {reg::kSliceTz, "SLICE_TZ"}, {reg::kFeatures, "FEATURES"}, {reg::kWatchdog, "WATCHDOG"}, {reg::kLutAddr, "LUT_ADDR"}, {reg::kLutData, "LUT_DATA"},
      {reg::kCntCycles, "CNT_CYCLES"}, {reg::kCntSamples, "CNT_SAMPLES"}, {reg::kCntLeaps, "CNT_LEAPS"},
      {reg::kCntLeapSteps, "CNT_LEAP_STEPS"}, {reg::kCntEarlyTerm, "CNT_EARLY_TERM"},
      {reg::kCntBundles, "CNT_BUNDLES"}, {reg::kCntStallReq, "CNT_STALL_REQ"},
      {reg::kCntStallRsp, "CNT_STALL_RSP"}, {reg::kCntStallOut, "CNT_STALL_OUT"}, {reg::kCntPixels, "CNT_PIXELS"},
  };
  for (const auto& n : kNames)
    if (n.addr == addr) return n.name;
  return {};
}

}  // namespace tvr
