// regmap.h against the RTL's tvr_pkg.sv (addresses, codes parsed from the .sv), the order and
// encoding of register_writes(), and config_error_code() against FrameConfig::validate().
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "tvr/error.h"
#include "tvr/regmap.h"
#include "tvr/view.h"
#include "tvr/volume.h"

namespace {

std::map<std::string, uint32_t> pkg_localparams() {
  std::ifstream f(TVR_SOURCE_DIR "/rtl/tvr_pkg.sv");
  REQUIRE(f);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  std::map<std::string, uint32_t> out;
  const std::regex re(R"(localparam\s+logic\s*\[\s*\d+\s*:\s*0\s*\]\s+(\w+)\s*=\s*\d+'([hd])([0-9A-Fa-f_]+)\s*;)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    std::string digits = (*it)[3];
    digits.erase(std::remove(digits.begin(), digits.end(), '_'), digits.end());
    out[(*it)[1]] = uint32_t(std::stoul(digits, nullptr, (*it)[2] == "h" ? 16 : 10));
  }
  return out;
}

tvr::FrameConfig sphere_config() {
  const tvr::Volume vol = tvr::make_phantom("sphere:16");
  tvr::View view;
  view.viewport_w = view.viewport_h = 24;
  tvr::RenderOptions opt;
  opt.lanes = 4;
  return tvr::make_frame_config(vol, view, opt);
}

}  // namespace

TEST_CASE("regmap: addresses and codes equal tvr_pkg.sv", "[rtl]") {
  namespace r = tvr::reg;
  const std::map<std::string, uint32_t> want = {
      {"RegCtrl", r::kCtrl}, {"RegStatus", r::kStatus}, {"RegId", r::kId}, {"RegParams", r::kParams},
      {"RegOp", r::kOp}, {"RegVolDims", r::kVolDims}, {"RegVolSy", r::kVolSy}, {"RegVolSz", r::kVolSz},
      {"RegAxes", r::kAxes}, {"RegLineANum", r::kLineANum}, {"RegLineADen", r::kLineADen},
      {"RegLineAInit", r::kLineAInit}, {"RegLineFlags", r::kLineFlags}, {"RegLineBNum", r::kLineBNum},
      {"RegLineBDen", r::kLineBDen}, {"RegLineBInit", r::kLineBInit}, {"RegBpI0", r::kBpI0}, {"RegBpJ0", r::kBpJ0},
      {"RegBpSize", r::kBpSize}, {"RegMode", r::kMode}, {"RegThreshold", r::kThreshold}, {"RegOpacity", r::kOpacity},
      {"RegSmoothThr", r::kSmoothThr}, {"RegNScale", r::kNScale}, {"RegGScale", r::kGScale},
      {"RegLightA", r::kLightA}, {"RegLightB", r::kLightB}, {"RegLightK", r::kLightK}, {"RegViewA", r::kViewA},
      {"RegViewB", r::kViewB}, {"RegViewK", r::kViewK}, {"RegKaKdKs", r::kKaKdKs}, {"RegWarpM00", r::kWarpM00},
      {"RegWarpM01", r::kWarpM01}, {"RegWarpM10", r::kWarpM10}, {"RegWarpM11", r::kWarpM11},
      {"RegWarpT0", r::kWarpT0}, {"RegWarpT1", r::kWarpT1}, {"RegOutSize", r::kOutSize},
      {"RegSliceOx", r::kSliceOx}, {"RegSliceOy", r::kSliceOy}, {"RegSliceOz", r::kSliceOz},
      {"RegSliceSx", r::kSliceSx}, {"RegSliceSy", r::kSliceSy}, {"RegSliceSz", r::kSliceSz},
      {"RegSliceTx", r::kSliceTx}, {"RegSliceTy", r::kSliceTy}, {"RegSliceTz", r::kSliceTz},
      {"RegFeatures", r::kFeatures}, {"RegWatchdog", r::kWatchdog},
      {"RegLutAddr", r::kLutAddr}, {"RegLutData", r::kLutData}, {"RegCntCycles", r::kCntCycles},
      {"RegCntSamples", r::kCntSamples}, {"RegCntLeaps", r::kCntLeaps}, {"RegCntLeapSteps", r::kCntLeapSteps},
      {"RegCntEarlyTerm", r::kCntEarlyTerm}, {"RegCntBundles", r::kCntBundles},
      {"RegCntStallReq", r::kCntStallReq}, {"RegCntStallRsp", r::kCntStallRsp},
      {"RegCntStallOut", r::kCntStallOut}, {"RegCntPixels", r::kCntPixels}, {"IdValue", r::kIdValue},
      {"ErrNone", r::kErrNone}, {"ErrVolume", r::kErrVolume}, {"ErrLine", r::kErrLine},
      {"ErrBasePlane", r::kErrBasePlane}, {"ErrViewport", r::kErrViewport}, {"ErrMode", r::kErrMode},
      {"ErrAxes", r::kErrAxes}, {"ErrParam", r::kErrParam}, {"ErrFeature", r::kErrFeature},
      {"ErrAbort", r::kErrAbort}, {"ErrWatchdog", r::kErrWatchdog}, {"LutTf", r::kLutTf}, {"LutSpec", r::kLutSpec},
      {"LutRsqrt", r::kLutRsqrt},
      // CTRL and STATUS bit positions
      {"CtrlStart", __builtin_ctz(r::kCtrlStart)}, {"CtrlScan", __builtin_ctz(r::kCtrlScan)},
      {"CtrlAbort", __builtin_ctz(r::kCtrlAbort)}, {"CtrlClear", __builtin_ctz(r::kCtrlClear)},
      {"StatusBusy", __builtin_ctz(r::kStatusBusy)}, {"StatusDone", __builtin_ctz(r::kStatusDone)},
      {"StatusError", __builtin_ctz(r::kStatusError)}, {"StatusBricksValid", __builtin_ctz(r::kStatusBricksValid)},
      {"StatusFaultRsp", __builtin_ctz(r::kStatusFaultRsp)}, {"StatusFaultId", __builtin_ctz(r::kStatusFaultId)},
      {"StatusFaultBundle", __builtin_ctz(r::kStatusFaultBundle)},
      {"StatusFaultWatchdog", __builtin_ctz(r::kStatusFaultWatchdog)}};
  const auto pkg = pkg_localparams();
  for (const auto& [name, value] : want) {
    INFO(name);
    REQUIRE(pkg.count(name) == 1);
    CHECK(pkg.at(name) == value);
  }
  // Every register of the package is known here, with a name.
  for (const auto& [name, value] : pkg) {
    if (name.rfind("Reg", 0) != 0) continue;
    INFO(name);
    CHECK(want.count(name) == 1);
    CHECK_FALSE(tvr::register_name(value).empty());
  }
}

TEST_CASE("regmap: register_writes follows the map, then the three LUTs", "[rtl]") {
  const tvr::FrameConfig cfg = sphere_config();
  REQUIRE(cfg.validate().empty());
  const auto w = tvr::register_writes(cfg);
  REQUIRE(w.size() == 44 + 3 + 256 + 256 + 384);
  CHECK(w.front().addr == tvr::reg::kOp);
  for (size_t i = 1; i < 44; ++i) CHECK(w[i].addr > w[i - 1].addr);
  CHECK(w[43].addr == tvr::reg::kSliceTz);
  CHECK(w[44].addr == tvr::reg::kLutAddr);
  CHECK(w[44].data == (tvr::reg::kLutTf << 16));
  CHECK(w[44 + 257].data == (tvr::reg::kLutSpec << 16));
  CHECK(w[44 + 514].data == (tvr::reg::kLutRsqrt << 16));
  for (size_t i = 0; i < 384; ++i) CHECK(w[44 + 515 + i].data == cfg.rsqrt[i]);
  // Field packing of a few registers.
  auto value = [&](uint32_t addr) {
    for (const auto& x : w)
      if (x.addr == addr) return x.data;
    FAIL("no write to " << tvr::register_name(addr));
    return 0u;
  };
  CHECK(value(tvr::reg::kVolDims) == (15u | 15u << 8 | 15u << 16));
  CHECK(value(tvr::reg::kVolSy) == 4);
  CHECK(value(tvr::reg::kVolSz) == 64);
  CHECK(value(tvr::reg::kBpSize) == (cfg.bp_w | cfg.bp_h << 16));
  CHECK((value(tvr::reg::kMode) & 7) == uint32_t(cfg.mode));
  CHECK(((value(tvr::reg::kMode) >> 16) & 15) == cfg.max_jump);
  CHECK(value(tvr::reg::kBpI0) == (uint32_t(cfg.i0) & 0xFFFF));
}

TEST_CASE("regmap: a value that does not fit its field is an error naming it", "[rtl]") {
  tvr::FrameConfig cfg = sphere_config();
  cfg.dims[0] = 300;
  CHECK_THROWS_WITH(tvr::register_writes(cfg), Catch::Contains("dims.x") && Catch::Contains("300"));
  cfg = sphere_config();
  cfg.line_a.den = 1u << 18;
  CHECK_THROWS_WITH(tvr::register_writes(cfg), Catch::Contains("line_a.den"));
  cfg = sphere_config();
  cfg.light[1] = 40000;
  CHECK_THROWS_AS(tvr::register_writes(cfg), tvr::Error);
}

TEST_CASE("regmap: config_error_code fails exactly where validate() does", "[rtl]") {
  const tvr::FrameConfig base = sphere_config();
  REQUIRE(tvr::config_error_code(base) == 0);
  std::mt19937 rng(7);
  int bad = 0;
  for (int n = 0; n < 4000; ++n) {
    tvr::FrameConfig c = base;
    // One or two register-expressible fields set to random values in their field widths.
    for (int m = 0; m < 1 + int(rng() % 2); ++m) {
      switch (rng() % 16) {
        case 0: c.stride_y = rng() % 8; break;
        case 1: c.stride_z = rng() % 128; break;
        case 2: c.k_axis = rng() % 4; break;
        case 3: c.line_a.num = rng() % 70000; c.line_a.den = rng() % 70000; break;
        case 4: c.line_b.init = rng() % 70000; break;
        case 5: c.bp_w = rng() % 600; break;
        case 6: c.i0 = int32_t(rng() % 600) - 300; break;
        case 7: c.mode = tvr::Mode(rng() % 8); break;
        case 8: c.smooth_k = rng() % 16; break;
        case 9: c.max_jump = rng() % 16; break;
        case 10: c.shade = rng() % 2; break;
        case 11: c.opacity_limit = rng() % 131072; break;
        case 12: c.smooth_thr = int32_t(rng() % 65536) - 32768; break;
        case 13: c.normal_scale[rng() % 3] = rng() % 512; break;
        case 14: c.out_w = rng() % 1100; break;
        case 15: c.ka = rng() % 512; break;
      }
    }
    const bool invalid = !c.validate().empty();
    const uint32_t code = tvr::config_error_code(c);
    INFO("validate: " << c.validate() << ", code " << code);
    CHECK(invalid == (code != 0));
    bad += invalid;
  }
  CHECK(bad > 1000);
}
