// test_top_lite: tvr_top built without shading, slices, space leaping, the bilinear warp,
// compositing and the event counters (HasShade = HasSlice = HasLeap = HasBilinear =
// HasComposite = HasEventCounters = 0, P = 1, base plane up to 32 x 32, dims up to 32: the
// core of the iCE40 board), through the frame runner (tb/sim_run.h): every built projection
// equals the reference; a frame that needs a left-out part, and CTRL.SCAN, fail at once with
// error 8, as config_error_code() says; FEATURES reads 0, the left-out registers take writes
// and read 0, and only CNT_CYCLES and CNT_PIXELS count. Real data: the engine CT and the
// brain MRI downsampled by 12 (22x22x10, 22x22x10) to fit dims <= 32.
#include <catch2/catch.hpp>

#include "compare.h"
#include "sim.h"
#include "tvr/cli_options.h"
#include "tvr/regmap.h"
#include "tvr/renderer.h"

namespace {

constexpr uint32_t kMaxBp = TVR_LITE_MAX_BP;
constexpr uint32_t kMaxDim = 1u << TVR_LITE_MAX_DIM_LOG2;
constexpr uint32_t kFeatures = 0;  // no shading, slices, leaping, bilinear warp, compositing, event counters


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
  const tvr_tb::SimResult r = tvr_tb::sim_frame_lite(f.cfg, f.vol, tvr_tb::SimOptions());
  const tvr::FrameResult ref = tvr::render_frame(f.cfg, f.vol, 1);
  REQUIRE(r.failure == "");
  REQUIRE(r.error_code == 0);
  CHECK(r.counters.pixels == uint64_t(f.cfg.out_w) * f.cfg.out_h);
  CHECK(r.counters.cycles > 0);
  CHECK(r.counters.samples == 0);  // absent counters read 0
  CHECK(r.counters.bundles == 0);
  CHECK(r.counters.leaps == 0);
  CHECK(r.counters.leap_steps == 0);
  if (const auto d = tvr_tb::first_difference(r.image, ref.image)) {
    INFO("first difference at (" << d->x << ", " << d->y << "): rtl " << std::hex << d->rtl_rgba << ", ref " << d->ref_rgba);
    CHECK(tvr_tb::count_differences(r.image, ref.image) == 0);
  }
}

// What the reduced core renders: no leaping, nearest warp.
const std::vector<std::string> kLite = {"--no-leap", "--warp", "nearest"};
const std::vector<std::string> kHead = with({"render", "--phantom", "shepp-logan:20", "--viewport", "24x24"}, kLite);

}  // namespace

TEST_CASE("top lite: every built projection at two views equals the reference", "[rtl]") {
  const std::vector<std::vector<std::string>> modes = {
      {"--mode", "firsthit", "--threshold", "40"}, {"--mode", "average"}, {"--mode", "mip"},
      {"--mode", "minip"}};
  for (const auto& m : modes) {
    check_frame(m[1] + ", az 30 el 20", make(with(with(kHead, m), {"--azimuth", "30", "--elevation", "20"})));
    check_frame(m[1] + ", az -25", make(with(with(kHead, m), {"--azimuth", "-25"})));
  }
}

TEST_CASE("top lite: the real CT and MRI, downsampled to fit, render like the reference", "[rtl]") {
  const std::string engine = std::string(TVR_DATA_DIR) + "/engine.256x256x110";
  const std::string brain = std::string(TVR_DATA_DIR) + "/brain.256x256x109";
  const std::vector<std::vector<std::string>> modes = {
      {"--mode", "firsthit", "--threshold", "80"}, {"--mode", "average"}, {"--mode", "mip"},
      {"--mode", "minip"}};
  const std::vector<std::string> head = with({"render", engine, "--downsample", "12", "--viewport", "32x32",
                                              "--azimuth", "40", "--elevation", "25"}, kLite);
  for (const auto& m : modes) check_frame("engine / 12, " + m[1], make(with(head, m)));
  check_frame("brain / 12, mip", make(with({"render", brain, "--downsample", "12", "--viewport", "32x32", "--mode", "mip",
                                            "--vpn", "1,0,0.3", "--vup", "0,0,1"}, kLite)));
}

TEST_CASE("top lite: shading, compositing, a slice, leaping or the bilinear warp end the frame at once with error 8", "[rtl]") {
  const std::vector<std::string> head = {"render", "--phantom", "shepp-logan:20", "--viewport", "24x24"};
  const std::vector<std::pair<std::string, Frame>> frames = {
      {"phong", make(with(kHead, {"--mode", "firsthit", "--shading", "phong"}))},
      {"composite", make(with(kHead, {"--mode", "composite", "--tf", "ct-bone"}))},
      {"composite + phong", make(with(kHead, {"--mode", "composite", "--shading", "phong"}))},
      {"slice", make({"slice", "--phantom", "shepp-logan:20", "--viewport", "24x24", "--preset", "axial"})},
      {"leaping", make(with(head, {"--mode", "mip", "--warp", "nearest"}))},
      {"bilinear warp", make(with(head, {"--mode", "mip", "--no-leap", "--warp", "bilinear"}))},
      {"leaping and bilinear (the defaults)", make(with(head, {"--mode", "average"}))}};
  for (const auto& [what, f] : frames) {
    INFO(what);
    REQUIRE(tvr::config_error_code(f.cfg) == 0);  // the full core renders it
    CHECK(tvr::config_error_code(f.cfg, kMaxBp, kMaxBp, kMaxDim, kFeatures) == tvr::reg::kErrFeature);
    tvr_tb::SimOptions opt;
    opt.volume_writes = opt.scan_first = false;
    const tvr_tb::SimResult r = tvr_tb::sim_frame_lite(f.cfg, f.vol, opt);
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
  Frame g = clean;
  g.cfg.opacity_limit = 70000;  // the opacity limit is composite's: not built either
  CHECK(tvr::config_error_code(g.cfg) == tvr::reg::kErrParam);
  CHECK(tvr::config_error_code(g.cfg, kMaxBp, kMaxBp, kMaxDim, kFeatures) == 0);
  namespace r = tvr::reg;
  tvr_tb::SimOptions opt;
  opt.extra_writes = {{r::kLightA, 20000}, {r::kNScale, 0}, {r::kSliceOx, 0x12345678}, {r::kOpacity, 70000}};
  opt.read_back = {r::kFeatures, r::kLightA, r::kNScale, r::kKaKdKs, r::kSliceOx, r::kSliceTz, r::kOpacity,
                   r::kWarpM00};
  const tvr_tb::SimResult res = tvr_tb::sim_frame_lite(f.cfg, f.vol, opt);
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

TEST_CASE("top lite: CTRL.SCAN ends at once with error 8 (no brick map to build)", "[rtl]") {
  const Frame f = make(with({"render", "--phantom", "shepp-logan:20", "--viewport", "24x24"}, {"--warp", "nearest"}));
  REQUIRE(f.cfg.leap);
  tvr_tb::SimOptions opt;  // scan_first: the runner sends CTRL.SCAN before START
  const tvr_tb::SimResult r = tvr_tb::sim_frame_lite(f.cfg, f.vol, opt);
  CHECK(r.failure.find("brick scan ended with error code 8") != std::string::npos);
  CHECK(r.mem_requests == 0);
}
