// tvr_top through the testbench (tb/sim.h): a bad register value ends the frame at once with
// the error code of tvr_csr's checks (the twin of FrameConfig::validate()), for P = 4 and 1.
#include <catch2/catch.hpp>

#include <functional>

#include "compare.h"
#include "sim.h"
#include "tvr/regmap.h"
#include "tvr/renderer.h"
#include "tvr/view.h"

namespace {

tvr::FrameConfig small_config(const tvr::Volume& vol, uint32_t lanes) {
  tvr::View view;
  view.viewport_w = view.viewport_h = 16;
  tvr::RenderOptions opt;
  opt.lanes = lanes;
  return tvr::make_frame_config(vol, view, opt);
}

struct BadCase {
  const char* what;
  std::function<void(tvr::FrameConfig&)> edit;
  uint32_t code;
};

}  // namespace

TEST_CASE("top: a bad register value ends the frame at once with its error code", "[rtl]") {
  namespace r = tvr::reg;
  const std::vector<BadCase> cases = {
      {"stride_y", [](tvr::FrameConfig& c) { c.stride_y += 1; }, r::kErrVolume},
      {"stride_z", [](tvr::FrameConfig& c) { c.stride_z = 0; }, r::kErrVolume},
      {"line num > den", [](tvr::FrameConfig& c) { c.line_a.num = c.line_a.den + 1; }, r::kErrLine},
      {"line den = 0", [](tvr::FrameConfig& c) { c.line_b.den = 0; c.line_b.init = 0; c.line_b.num = 0; }, r::kErrLine},
      {"line init >= den", [](tvr::FrameConfig& c) { c.line_b.init = c.line_b.den; }, r::kErrLine},
      {"bp_w = 0", [](tvr::FrameConfig& c) { c.bp_w = 0; }, r::kErrBasePlane},
      {"bp_h = 513", [](tvr::FrameConfig& c) { c.bp_h = 513; }, r::kErrBasePlane},
      {"i0 > 0", [](tvr::FrameConfig& c) { c.i0 = 3; }, r::kErrBasePlane},
      {"out_w = 0", [](tvr::FrameConfig& c) { c.out_w = 0; }, r::kErrViewport},
      {"out_h = 1025", [](tvr::FrameConfig& c) { c.out_h = 1025; }, r::kErrViewport},
      {"mode 6", [](tvr::FrameConfig& c) { c.mode = tvr::Mode(6); }, r::kErrMode},
      {"smooth_k 4", [](tvr::FrameConfig& c) { c.smooth_k = 4; }, r::kErrMode},
      {"max_jump 0", [](tvr::FrameConfig& c) { c.max_jump = 0; }, r::kErrMode},
      {"shading mip", [](tvr::FrameConfig& c) { c.mode = tvr::Mode::Mip; c.shade = true; }, r::kErrMode},
      {"k_axis 3", [](tvr::FrameConfig& c) { c.k_axis = 3; }, r::kErrAxes},
      {"opacity > 1", [](tvr::FrameConfig& c) { c.opacity_limit = 70000; }, r::kErrParam},
      {"smooth_thr", [](tvr::FrameConfig& c) { c.smooth_thr = 20000; }, r::kErrParam},
      {"light", [](tvr::FrameConfig& c) { c.light[2] = -17000; }, r::kErrParam},
      {"normal scale 0", [](tvr::FrameConfig& c) { c.normal_scale[1] = 0; }, r::kErrParam},
      {"ka", [](tvr::FrameConfig& c) { c.ka = 300; }, r::kErrParam},
      {"first failing check wins: mode before viewport", [](tvr::FrameConfig& c) { c.mode = tvr::Mode(5); c.out_w = 0; }, r::kErrMode},
  };
  const tvr::Volume vol = tvr::make_phantom("sphere:16");
  for (uint32_t lanes : {4u, 1u}) {
    for (const BadCase& bc : cases) {
      tvr::FrameConfig cfg = small_config(vol, lanes);
      bc.edit(cfg);
      INFO("P = " << lanes << ", " << bc.what);
      REQUIRE_FALSE(cfg.validate().empty());
      CHECK(tvr::config_error_code(cfg) == bc.code);
      tvr_tb::SimOptions opt;
      opt.volume_writes = opt.scan_first = false;  // the START itself must fail
      const tvr_tb::SimResult res = tvr_tb::sim_frame(cfg, vol, opt);
      CHECK(res.failure == "");
      CHECK(res.error_code == bc.code);
      CHECK((res.status & r::kStatusDone) != 0);
      CHECK((res.status & r::kStatusError) != 0);
      CHECK((res.status & r::kStatusBusy) == 0);
      CHECK(res.counters.cycles <= 4);
      CHECK(res.counters.pixels == 0);
      CHECK(res.mem_requests == 0);
    }
  }
}

TEST_CASE("top: a raw AXES value of 3 is error 6, and the next good frame renders", "[rtl]") {
  const tvr::Volume vol = tvr::make_phantom("sphere:16");
  const tvr::FrameConfig cfg = small_config(vol, 4);
  tvr_tb::SimOptions opt;
  opt.extra_writes = {{tvr::reg::kAxes, 3}};
  tvr_tb::SimResult res = tvr_tb::sim_frame(cfg, vol, opt);
  CHECK(res.failure == "");
  CHECK(res.error_code == tvr::reg::kErrAxes);
  CHECK(res.counters.pixels == 0);
  opt.extra_writes.clear();
  res = tvr_tb::sim_frame(cfg, vol, opt);
  CHECK(res.failure == "");
  CHECK(res.error_code == 0);
  CHECK(tvr_tb::count_differences(res.image, tvr::render_frame(cfg, vol, 1).image) == 0);
}

TEST_CASE("top: a leaping render without bricks scans first by itself", "[rtl]") {
  const tvr::Volume vol = tvr::make_phantom("shepp-logan:16");
  tvr::FrameConfig cfg = small_config(vol, 4);
  cfg.mode = tvr::Mode::Mip;
  REQUIRE(cfg.leap);
  tvr_tb::SimOptions host_scan, core_scan;
  host_scan.volume_writes = core_scan.volume_writes = false;
  core_scan.scan_first = false;
  const tvr_tb::SimResult a = tvr_tb::sim_frame(cfg, vol, host_scan);
  const tvr_tb::SimResult b = tvr_tb::sim_frame(cfg, vol, core_scan);
  REQUIRE(a.failure == "");
  REQUIRE(b.failure == "");
  CHECK(a.scan_cycles > 0);
  CHECK(b.scan_cycles == 0);
  // The core's own scan is inside the frame: more cycles, the same image.
  CHECK(b.counters.cycles > a.counters.cycles);
  const tvr::Image ref = tvr::render_frame(cfg, vol, 1).image;
  CHECK(tvr_tb::count_differences(a.image, ref) == 0);
  CHECK(tvr_tb::count_differences(b.image, ref) == 0);
}

TEST_CASE("top: registers read back their written bits; LUT_ADDR advances; unmapped is SLVERR", "[rtl]") {
  const tvr::Volume vol = tvr::make_phantom("sphere:16");
  tvr::FrameConfig cfg = small_config(vol, 4);
  cfg.i0 = -7;  // a negative field, stored in 16 bits
  const auto writes = tvr::register_writes(cfg);
  tvr_tb::SimOptions opt;
  std::vector<uint32_t> cfg_regs;
  for (const auto& w : writes)
    if (w.addr != tvr::reg::kLutAddr && w.addr != tvr::reg::kLutData) cfg_regs.push_back(w.addr);
  opt.read_back = cfg_regs;
  opt.read_back.push_back(tvr::reg::kLutAddr);
  opt.read_back.push_back(tvr::reg::kParams);
  opt.read_back.push_back(tvr::reg::kStatus);
  opt.read_back.push_back(0x09C);  // a hole in the map
  opt.read_back.push_back(0x200);  // beyond the counters
  const tvr_tb::SimResult r = tvr_tb::sim_frame(cfg, vol, opt);
  REQUIRE(r.failure == "");
  REQUIRE(r.read_back.size() == opt.read_back.size());
  size_t i = 0;
  for (const auto& w : writes) {
    if (w.addr == tvr::reg::kLutAddr || w.addr == tvr::reg::kLutData) continue;
    INFO(tvr::register_name(w.addr));
    CHECK(r.read_back[i] == w.data);
    CHECK_FALSE(r.read_back_slverr[i]);
    ++i;
  }
  CHECK(r.read_back[i++] == ((tvr::reg::kLutRsqrt << 16) | tvr::kRsqrtLutSize));  // index after 384 writes
  const uint32_t params = r.read_back[i++];
  CHECK((params & 0xF) == 4);
  CHECK(((params >> 4) & 0xF) == 3);
  CHECK(((params >> 8) & 0x3FF) == 511);
  CHECK(((params >> 18) & 0x3FF) == 511);
  CHECK((params >> 28) == 8);
  CHECK(r.read_back[i++] == 0);  // STATUS after reset: idle, no bricks yet
  CHECK(r.read_back_slverr[i++]);
  CHECK(r.read_back_slverr[i++]);
  CHECK(r.error_code == 0);
  CHECK(tvr_tb::count_differences(r.image, tvr::render_frame(cfg, vol, 1).image) == 0);
}

TEST_CASE("compare: the first differing pixel, the count and the diff image", "[rtl]") {
  tvr::Image a;
  a.w = 3;
  a.h = 2;
  a.rgba.assign(6, tvr::gray_rgba(10));
  a.depth.assign(6, 5);
  tvr::Image b = a;
  CHECK_FALSE(tvr_tb::first_difference(a, b));
  b.rgba[4] = tvr::gray_rgba(30);  // (1, 1): colour
  b.depth[5] = 6;                  // (2, 1): depth only
  const auto d = tvr_tb::first_difference(a, b);
  REQUIRE(d);
  CHECK(d->x == 1);
  CHECK(d->y == 1);
  CHECK(d->rtl_rgba == tvr::gray_rgba(10));
  CHECK(d->ref_rgba == tvr::gray_rgba(30));
  CHECK(tvr_tb::count_differences(a, b) == 2);
  const tvr::Image diff = tvr_tb::diff_image(a, b);
  CHECK(diff.rgba[0] == tvr::pack_rgba(0, 0, 0, 255));
  CHECK(diff.rgba[4] == tvr::pack_rgba(80, 80, 80, 255));
  CHECK(diff.rgba[5] == tvr::pack_rgba(255, 0, 255, 255));
}

namespace {
// Two volumes of one size (21 x 18 x 13: nx not a multiple of P, partial bricks): `a` holds a
// small block of 200 in one corner, `b` a ball of 240 in the opposite one, where `a` is empty.
// A brick map left from `a` calls b's ball empty for first hit and MIP.
tvr::Volume reload_volume(bool second) {
  tvr::Volume v;
  v.dims = {21, 18, 13};
  v.name = second ? "ball" : "block";
  v.data.assign(v.size(), 0);
  for (int z = 0; z < v.nz(); ++z)
    for (int y = 0; y < v.ny(); ++y)
      for (int x = 0; x < v.nx(); ++x) {
        uint8_t& d = v.data[size_t(x) + size_t(v.nx()) * (size_t(y) + size_t(v.ny()) * z)];
        if (!second) d = (x < 5 && y < 5 && z < 4) ? 200 : 0;
        else d = ((x - 15) * (x - 15) + (y - 12) * (y - 12) + (z - 8) * (z - 8) <= 16) ? uint8_t(240 - x) : 0;
      }
  return v;
}
}  // namespace

TEST_CASE("top: a volume reloaded with the same size gets a new brick map (no stale leaps)", "[rtl]") {
  const tvr::Volume a = reload_volume(false), b = reload_volume(true);
  for (uint32_t lanes : {4u, 8u, 1u}) {
    for (tvr::Mode mode : {tvr::Mode::FirstHit, tvr::Mode::Mip, tvr::Mode::Composite}) {
      tvr::View view;
      view.viewport_w = view.viewport_h = 24;
      view.vpn = {0.3, 0.2, 1.0};
      tvr::RenderOptions ro;
      ro.lanes = lanes;
      ro.mode = mode;
      ro.threshold = 100;
      const tvr::FrameConfig cfg = tvr::make_frame_config(a, view, ro);
      REQUIRE(cfg.leap);
      REQUIRE(tvr::make_frame_config(b, view, ro).stride_z == cfg.stride_z);
      INFO("P = " << lanes << ", mode " << int(mode));
      const tvr::FrameResult ref_b = tvr::render_frame(cfg, b, 1);
      // Written through the core's volume-write port: the map follows the writes.
      tvr_tb::SimOptions opt;
      opt.reloads = {b};
      const tvr_tb::SimResult res = tvr_tb::sim_frame(cfg, a, opt);
      REQUIRE(res.failure == "");
      REQUIRE(res.error_code == 0);
      CHECK(res.load_cycles > 0);
      CHECK(res.counters.leaps > 0);
      CHECK(tvr_tb::count_differences(res.image, ref_b.image) == 0);
      // The same reload behind the core's back leaves the old map: the case is one that a stale
      // map gets wrong (for first hit and MIP; composite with this TF leaps nothing wrong).
      if (mode != tvr::Mode::Composite) {
        tvr_tb::SimOptions hidden = opt;
        hidden.volume_writes = false;
        hidden.scan_first = true;
        const tvr_tb::SimResult stale = tvr_tb::sim_frame(cfg, a, hidden);
        REQUIRE(stale.failure == "");
        CHECK(tvr_tb::count_differences(stale.image, ref_b.image) > 0);
      }
    }
  }
}

TEST_CASE("top: the brick map from the volume writes equals the scan's (same image, leaps and cycles)", "[rtl]") {
  const tvr::Volume vol = tvr::make_phantom("shepp-logan:24");
  for (uint32_t lanes : {4u, 8u}) {
    tvr::FrameConfig cfg = small_config(vol, lanes);
    cfg.mode = tvr::Mode::Mip;
    tvr_tb::SimOptions writes, scan;
    scan.volume_writes = false;
    const tvr_tb::SimResult w = tvr_tb::sim_frame(cfg, vol, writes);
    const tvr_tb::SimResult s = tvr_tb::sim_frame(cfg, vol, scan);
    REQUIRE(w.failure == "");
    REQUIRE(s.failure == "");
    CHECK(w.scan_cycles == 0);
    CHECK(w.load_cycles > 0);
    CHECK(s.scan_cycles > 0);
    CHECK(w.counters.leaps == s.counters.leaps);
    CHECK(w.counters.samples == s.counters.samples);
    CHECK(w.counters.cycles == s.counters.cycles);
    CHECK(tvr_tb::count_differences(w.image, tvr::render_frame(cfg, vol, 1).image) == 0);
  }
}
