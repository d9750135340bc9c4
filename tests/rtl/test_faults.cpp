// tvr_top under faults (tb/sim.h SimFault): CTRL.ABORT at random cycles, a memory that stops
// answering (the watchdog), a reset mid-frame; after each the core renders the next frame
// exactly as the reference does.
#include <catch2/catch.hpp>

#include <random>

#include "compare.h"
#include "sim.h"
#include "tvr/regmap.h"
#include "tvr/renderer.h"
#include "tvr/slice.h"
#include "tvr/view.h"

namespace {

namespace r = tvr::reg;
using Kind = tvr_tb::SimFault::Kind;

struct Scene {
  const char* name;
  tvr::Volume vol;
  tvr::FrameConfig cfg;
};

// A shaded composite render (ray caster, shading reads, warp), a leaping MIP and a slice.
std::vector<Scene> scenes(uint32_t lanes) {
  std::vector<Scene> out;
  tvr::View view;
  view.viewport_w = view.viewport_h = 24;
  tvr::view_from_angles(30, 20, view);
  tvr::RenderOptions opt;
  opt.lanes = lanes;
  {
    tvr::Volume vol = tvr::make_phantom("shepp-logan:20");
    opt.mode = tvr::Mode::Composite;
    opt.shade = true;
    out.push_back({"composite, shaded", vol, tvr::make_frame_config(vol, view, opt)});
  }
  {
    tvr::Volume vol = tvr::make_phantom("sphere:16");
    opt.mode = tvr::Mode::Mip;
    opt.shade = false;
    out.push_back({"mip, leaping", vol, tvr::make_frame_config(vol, view, opt)});
  }
  {
    tvr::Volume vol = tvr::make_phantom("shepp-logan:20");
    tvr::SliceOptions so;
    so.axes = std::array<double, 6>{1, 0.3, 0.2, -0.2, 1, 0.4};
    so.viewport_w = so.viewport_h = 24;
    so.trilinear = true;
    out.push_back({"slice", vol, tvr::make_slice_config(vol, so, lanes)});
  }
  return out;
}

tvr_tb::SimOptions loaded(uint64_t seed) {
  tvr_tb::SimOptions o;
  o.mem.latency = 20;
  o.mem.jitter = 8;
  o.mem.stall = 0.1;
  o.mem.seed = seed;
  o.out_stall = 0.2;
  o.seed = seed;
  return o;
}

// The frame's cycles without faults, for drawing fault times inside it.
uint64_t clean_cycles(const Scene& s, const tvr_tb::SimOptions& o) {
  const tvr_tb::SimResult res = tvr_tb::sim_frame(s.cfg, s.vol, o);
  REQUIRE(res.failure == "");
  REQUIRE(tvr_tb::count_differences(res.image, tvr::render_frame(s.cfg, s.vol, 1).image) == 0);
  return res.counters.cycles;
}

void check_exact(const Scene& s, const tvr_tb::SimResult& res) {
  CHECK(res.failure == "");
  CHECK(res.error_code == 0);
  CHECK((res.status & (r::kStatusFaultRsp | r::kStatusFaultId | r::kStatusFaultBundle)) == 0);
  CHECK(tvr_tb::count_differences(res.image, tvr::render_frame(s.cfg, s.vol, 1).image) == 0);
}

}  // namespace

TEST_CASE("faults: CTRL.ABORT at random cycles ends each frame at once; the next frame is exact", "[rtl]") {
  for (uint32_t lanes : {4u, 1u, 8u}) {
    for (const Scene& s : scenes(lanes)) {
      INFO("P = " << lanes << ", " << s.name);
      tvr_tb::SimOptions o = loaded(lanes);
      const uint64_t n = clean_cycles(s, o);
      std::mt19937_64 rng(n * 31 + lanes);
      for (int i = 0; i < 6; ++i) o.faults.push_back({Kind::Abort, std::uniform_int_distribution<uint64_t>(1, n - 1)(rng)});
      o.faults.push_back({Kind::Abort, 1});  // at the first cycles: set-up, scan
      const tvr_tb::SimResult res = tvr_tb::sim_frame(s.cfg, s.vol, o);
      REQUIRE(res.fault_outcomes.size() == o.faults.size());
      for (size_t i = 0; i < o.faults.size(); ++i) {
        const tvr_tb::SimFaultOutcome& f = res.fault_outcomes[i];
        INFO("abort at cycle " << o.faults[i].at);
        if (!f.before_end) continue;  // the frame was quicker than the clean one
        CHECK((f.status & (r::kStatusBusy | r::kStatusDone | r::kStatusError)) == (r::kStatusDone | r::kStatusError));
        CHECK(r::status_error_code(f.status) == r::kErrAbort);
        CHECK((f.status & 0xF0) == 0);
        // The stream stops a few cycles after the ABORT write; DONE once the reads in flight
        // are back (latency 20 + jitter 8, stalls).
        CHECK(f.to_quiet <= 16);
        CHECK(f.to_done <= 120);
        CHECK(f.pixels < size_t(s.cfg.out_w) * s.cfg.out_h);
      }
      check_exact(s, res);
    }
  }
}

TEST_CASE("faults: a memory that stops answering: the watchdog ends the frame, the next one is exact", "[rtl]") {
  for (uint32_t lanes : {4u, 1u}) {
    for (const Scene& s : scenes(lanes)) {
      INFO("P = " << lanes << ", " << s.name);
      tvr_tb::SimOptions o = loaded(lanes + 7);
      o.watchdog = 200;
      const uint64_t n = clean_cycles(s, o);  // latency 20..28 is well inside the watchdog
      std::mt19937_64 rng(n * 17 + lanes);
      for (Kind k : {Kind::MemHang, Kind::MemPause, Kind::MemHang, Kind::MemPause})
        o.faults.push_back({k, std::uniform_int_distribution<uint64_t>(1, n - 1)(rng)});
      const tvr_tb::SimResult res = tvr_tb::sim_frame(s.cfg, s.vol, o);
      REQUIRE(res.fault_outcomes.size() == o.faults.size());
      int trips = 0;
      for (size_t i = 0; i < o.faults.size(); ++i) {
        const tvr_tb::SimFaultOutcome& f = res.fault_outcomes[i];
        INFO((o.faults[i].kind == Kind::MemHang ? "hang" : "pause") << " at cycle " << o.faults[i].at);
        if (!f.before_end) continue;
        CHECK((f.status & (r::kStatusBusy | r::kStatusDone)) == r::kStatusDone);
        CHECK((f.status & (r::kStatusFaultRsp | r::kStatusFaultId | r::kStatusFaultBundle)) == 0);
        if (r::status_error_code(f.status) == 0) {
          // The frame needed no read after the memory stopped (or a pause ended before the
          // watchdog counted to 200): it ends by itself.
          CHECK((f.status & r::kStatusError) == 0);
          continue;
        }
        ++trips;
        CHECK((f.status & r::kStatusError) != 0);
        CHECK(r::status_error_code(f.status) == r::kErrWatchdog);
        CHECK((f.status & r::kStatusFaultWatchdog) != 0);
        // At least 200 silent cycles; a hung memory is then given up on after another 200, a
        // paused one answers after 300 and the abort takes its answers.
        CHECK(f.to_done >= 200);
        CHECK(f.to_done <= 700);
      }
      CHECK(trips >= 2);
      check_exact(s, res);
      CHECK((res.status & r::kStatusFaultWatchdog) != 0);  // sticky
    }
  }
}

TEST_CASE("faults: the watchdog trips on a memory slower than WATCHDOG, not on one inside it", "[rtl]") {
  const Scene s = scenes(4)[0];
  tvr_tb::SimOptions o;
  o.mem.latency = 150;
  o.watchdog = 200;
  tvr_tb::SimResult res = tvr_tb::sim_frame(s.cfg, s.vol, o);
  check_exact(s, res);
  CHECK((res.status & r::kStatusFaultWatchdog) == 0);
  o.mem.latency = 250;
  res = tvr_tb::sim_frame(s.cfg, s.vol, o);
  CHECK(res.failure == "");
  CHECK(res.error_code == r::kErrWatchdog);
  CHECK((res.status & r::kStatusFaultWatchdog) != 0);
  o.watchdog = 0;  // off
  res = tvr_tb::sim_frame(s.cfg, s.vol, o);
  check_exact(s, res);
  CHECK((res.status & r::kStatusFaultWatchdog) == 0);
  // CTRL.CLEAR after a watchdog frame clears the sticky bit.
  o.watchdog = 200;
  o.mem.latency = 20;
  o.faults = {{Kind::MemHang, 400}};
  o.clear_faults = true;
  res = tvr_tb::sim_frame(s.cfg, s.vol, o);
  REQUIRE(res.fault_outcomes.size() == 1);
  REQUIRE(res.fault_outcomes[0].before_end);
  CHECK((res.fault_outcomes[0].status & r::kStatusFaultWatchdog) != 0);
  check_exact(s, res);
  CHECK((res.status & r::kStatusFaultWatchdog) == 0);
}

TEST_CASE("faults: reset at a random cycle mid-frame under load, then an exact frame", "[rtl]") {
  for (uint32_t lanes : {4u, 1u, 8u}) {
    for (const Scene& s : scenes(lanes)) {
      INFO("P = " << lanes << ", " << s.name);
      tvr_tb::SimOptions o = loaded(lanes + 3);
      const uint64_t n = clean_cycles(s, o);
      std::mt19937_64 rng(n * 7 + lanes);
      for (int i = 0; i < 4; ++i) o.faults.push_back({Kind::Reset, std::uniform_int_distribution<uint64_t>(1, n - 1)(rng)});
      const tvr_tb::SimResult res = tvr_tb::sim_frame(s.cfg, s.vol, o);
      REQUIRE(res.fault_outcomes.size() == o.faults.size());
      for (size_t i = 0; i < o.faults.size(); ++i) {
        INFO("reset at cycle " << o.faults[i].at);
        if (res.fault_outcomes[i].before_end) CHECK(res.fault_outcomes[i].status == 0);  // all clear after reset
      }
      check_exact(s, res);
    }
  }
}
