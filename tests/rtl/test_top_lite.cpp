// test_top_lite: tvr_top built without shading and slices (HasShade = HasSlice = 0, P = 1,
// base plane up to 32 x 32, dims up to 32: the core of the iCE40 board), through the frame
// runner (tb/sim_run.h): every projection with and without leaping equals the reference; a
// frame that needs a left-out part fails at once with error 8, as config_error_code() says;
// FEATURES reads 0 and the left-out registers take writes and read 0. Real data: the engine CT
// and the brain MRI downsampled by 12 (22x22x10, 22x22x10) to fit dims <= 32.
#include <catch2/catch.hpp>

#include "Vtvr_top_lite.h"
#include "compare.h"
#include "sim_run.h"
#include "tvr/cli_options.h"
#include "tvr/regmap.h"
#include "tvr/renderer.h"

namespace {

constexpr uint32_t kMaxBp = TVR_LITE_MAX_BP;
constexpr uint32_t kMaxDim = 1u << TVR_LITE_MAX_DIM_LOG2;
constexpr uint32_t kFeatures = 0;  // neither shading nor slices

using LiteRun = tvr_tb::SimRun<Vtvr_top_lite, 1, TVR_MEM_ADDR_W>;

struct Frame {
  tvr::Volume vol;
  tvr::FrameConfig cfg;
};

Frame make(std::vector<std::string> args) {
  for (const char* a : {"--lanes", "1", "--out", "unused.png"}) args.push_back(a);
  const tvr::CliOptions o = tvr::CliParser("tvr-sim").parse(args);
  Frame f{tvr::load_source(o), {}};
  f.cfg = tvr::make_config(o, f.vol);
  return f;
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// The frame renders on the reduced core exactly like the reference.
void check_frame(const std::string& what, const Frame& f) {
  INFO(what);
  REQUIRE(tvr::config_error_code(f.cfg, kMaxBp, kMaxBp, kMaxDim, kFeatures) == 0);
  const tvr_tb::SimResult r = LiteRun(f.cfg, f.vol, tvr_tb::SimOptions()).run();
  const tvr::FrameResult ref = tvr::render_frame(f.cfg, f.vol, 1);
  REQUIRE(r.failure == "");
  REQUIRE(r.error_code == 0);
  CHECK(r.counters.pixels == uint64_t(f.cfg.out_w) * f.cfg.out_h);
  if (const auto d = tvr_tb::first_difference(r.image, ref.image)) {
    INFO("first difference at (" << d->x << ", " << d->y << "): rtl " << std::hex << d->rtl_rgba << ", ref " << d->ref_rgba);
    CHECK(tvr_tb::count_differences(r.image, ref.image) == 0);
  }
}

const std::vector<std::string> kHead = {"render", "--phantom", "shepp-logan:20", "--viewport", "24x24"};

}  // namespace

TEST_CASE("top lite: every projection, with and without leaping, equals the reference", "[rtl]") {
  const std::vector<std::vector<std::string>> modes = {
      {"--mode", "firsthit", "--threshold", "40"}, {"--mode", "average"}, {"--mode", "mip"},
      {"--mode", "minip"}, {"--mode", "composite", "--tf", "ct-bone"}};
  for (const auto& m : modes) {
    check_frame(m[1] + ", leaping", make(with(with(kHead, m), {"--azimuth", "30", "--elevation", "20"})));
    check_frame(m[1] + ", no leaping", make(with(with(kHead, m), {"--azimuth", "-25", "--no-leap"})));
  }
}

TEST_CASE("top lite: the real CT and MRI, downsampled to fit, render like the reference", "[rtl]") {
  const std::string engine = std::string(TVR_DATA_DIR) + "/engine.256x256x110";
  const std::string brain = std::string(TVR_DATA_DIR) + "/brain.256x256x109";
  const std::vector<std::vector<std::string>> modes = {
      {"--mode", "firsthit", "--threshold", "80"}, {"--mode", "average"}, {"--mode", "mip"},
      {"--mode", "minip"}, {"--mode", "composite", "--tf", "ct-bone"}};
  const std::vector<std::string> head = {"render", engine, "--downsample", "12", "--viewport", "32x32",
                                         "--azimuth", "40", "--elevation", "25"};
  for (const auto& m : modes) check_frame("engine / 12, " + m[1], make(with(head, m)));
  check_frame("brain / 12, mip", make({"render", brain, "--downsample", "12", "--viewport", "32x32", "--mode", "mip",
                                       "--vpn", "1,0,0.3", "--vup", "0,0,1"}));
}

TEST_CASE("top lite: shading or a slice ends the frame at once with error 8", "[rtl]") {
  const std::vector<std::pair<std::string, Frame>> frames = {
      {"phong", make(with(kHead, {"--mode", "firsthit", "--shading", "phong"}))},
      {"composite + phong", make(with(kHead, {"--mode", "composite", "--shading", "phong"}))},
      {"slice", make({"slice", "--phantom", "shepp-logan:20", "--viewport", "24x24", "--preset", "axial"})}};
  for (const auto& [what, f] : frames) {
    INFO(what);
    REQUIRE(tvr::config_error_code(f.cfg) == 0);  // the full core renders it
    CHECK(tvr::config_error_code(f.cfg, kMaxBp, kMaxBp, kMaxDim, kFeatures) == tvr::reg::kErrFeature);
    tvr_tb::SimOptions opt;
    opt.scan_first = false;
    const tvr_tb::SimResult r = LiteRun(f.cfg, f.vol, opt).run();
    CHECK(r.failure == "");
    CHECK(r.error_code == tvr::reg::kErrFeature);
    CHECK((r.status & tvr::reg::kStatusDone) != 0);
    CHECK((r.status & tvr::reg::kStatusError) != 0);
    CHECK(r.counters.pixels == 0);
    CHECK(r.mem_requests == 0);
  }
}

TEST_CASE("top lite: FEATURES is 0, the left-out registers read 0 and are not checked", "[rtl]") {
  // Shading values no full core accepts (light outside +-1, a normal scale of 0): the reduced
  // core has no such registers, so the unshaded frame renders.
  const Frame clean = make(with(kHead, {"--mode", "mip"}));
  Frame f = clean;
  f.cfg.light[0] = 20000;
  f.cfg.normal_scale[1] = 0;
  CHECK(tvr::config_error_code(f.cfg) == tvr::reg::kErrParam);
  CHECK(tvr::config_error_code(f.cfg, kMaxBp, kMaxBp, kMaxDim, kFeatures) == 0);
  namespace r = tvr::reg;
  tvr_tb::SimOptions opt;
  opt.extra_writes = {{r::kLightA, 20000}, {r::kNScale, 0}, {r::kSliceOx, 0x12345678}};
  opt.read_back = {r::kFeatures, r::kLightA, r::kNScale, r::kKaKdKs, r::kSliceOx, r::kSliceTz, r::kWarpM00};
  const tvr_tb::SimResult res = LiteRun(f.cfg, f.vol, opt).run();
  REQUIRE(res.failure == "");
  CHECK(res.error_code == 0);
  REQUIRE(res.read_back.size() == opt.read_back.size());
  for (size_t i = 0; i < res.read_back.size(); ++i) {
    INFO(tvr::register_name(opt.read_back[i]));
    CHECK_FALSE(res.read_back_slverr[i]);
    if (opt.read_back[i] != r::kWarpM00) CHECK(res.read_back[i] == 0);
  }
  CHECK(res.read_back.back() == uint32_t(f.cfg.warp_m[0]));  // a built register keeps its value
  CHECK_FALSE(tvr_tb::first_difference(res.image, tvr::render_frame(clean.cfg, clean.vol, 1).image));
}
