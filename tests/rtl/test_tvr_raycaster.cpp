// Bench of tvr_raycaster (rtl/tvr_raycaster.sv): whole base-plane images against the
// reference's render_base_plane(), every mode, leaping on and off, P = 1 and 4, under zero and
// long random memory latency with random back-pressure; also the builds without space leaping
// (HasLeap = 0), whatever MODE.leap says. Twin: tvr::render_frame (ref/).
#include <catch2/catch.hpp>

#include <iterator>
#include <memory>
#include <sstream>
#include <string>

#include "Vtvr_raycaster_p1.h"
#include "Vtvr_raycaster_p1_nl.h"
#include "Vtvr_raycaster_p4.h"
#include "Vtvr_raycaster_p4_d5.h"
#include "Vtvr_raycaster_p4_nl.h"
#include "raycast_bench.h"
#include "tvr/renderer.h"
#include "tvr/tf.h"
#include "tvr/view.h"

namespace {

struct Case {
  const char* phantom;
  double azimuth, elevation;
  tvr::Mode mode;
  bool leap;
};

const char* mode_name(tvr::Mode m) {
  switch (m) {
    case tvr::Mode::FirstHit: return "firsthit";
    case tvr::Mode::Average: return "average";
    case tvr::Mode::Mip: return "mip";
    case tvr::Mode::MinIp: return "minip";
    case tvr::Mode::Composite: return "composite";
  }
  return "?";
}

tvr::FrameConfig make_config(const tvr::Volume& vol, const Case& c, uint32_t lanes) {
  tvr::View view;
  tvr::view_from_angles(c.azimuth, c.elevation, view);
  view.viewport_w = view.viewport_h = 32;
  tvr::RenderOptions opt;
  opt.mode = c.mode;
  opt.lanes = lanes;
  opt.leap = c.leap;
  opt.threshold = 60;
  if (c.mode == tvr::Mode::Composite) {
    opt.tf = tvr::tf_preset("ct-bone");
    opt.tf_set = true;
  }
  return tvr::make_frame_config(vol, view, opt);
}

// First differing pixel, or "" when the images are equal.
std::string compare(const tvr::BasePlaneImage& rtl, const tvr::BasePlaneImage& ref) {
  if (rtl.px.size() != ref.px.size())
    return "pixel count " + std::to_string(rtl.px.size()) + " != " + std::to_string(ref.px.size());
  for (size_t i = 0; i < ref.px.size(); ++i) {
    const auto &a = rtl.px[i], &b = ref.px[i];
    if (a.rgba != b.rgba || a.depth != b.depth || a.hit_a != b.hit_a || a.hit_b != b.hit_b || a.hit_k != b.hit_k) {
      std::ostringstream s;
      s << "pixel (" << i % ref.w << "," << i / ref.w << ") rtl rgba " << std::hex << a.rgba << " depth "
        << a.depth << " hit " << std::dec << a.hit_a << "," << a.hit_b << "," << a.hit_k << " ref rgba "
        << std::hex << b.rgba << " depth " << b.depth << " hit " << std::dec << b.hit_a << "," << b.hit_b
        << "," << b.hit_k;
      return s.str();
    }
  }
  return "";
}

// has_leap = false: a HasLeap = 0 build, which walks every step whatever MODE.leap says, makes
// no LEAP beat and answers the brick scan at once without reading memory.
template <typename Dut>
void check_volume(const tvr::Volume& vol, const Case& c, int lanes, int max_latency, double stall, uint32_t seed,
                  bool has_leap = true) {
  const tvr::FrameConfig cfg = make_config(vol, c, uint32_t(lanes));
  tvr::FrameStats stats;
  const tvr::BasePlaneImage ref = tvr::render_base_plane(cfg, vol, 1, stats);
  auto dut = std::make_unique<Dut>();
  const auto run = tvr_bench::run_raycaster(*dut, cfg, vol, lanes, max_latency, stall, seed);
  INFO(vol.name << " az " << c.azimuth << " el " << c.elevation << " " << mode_name(c.mode) << " leap "
                 << c.leap << " P " << lanes << " latency " << max_latency << " stall " << stall << " k_axis "
                 << cfg.k_axis << " k_dir " << cfg.k_dir << " bp " << cfg.bp_w << "x" << cfg.bp_h
                 << " HasLeap " << has_leap);
  REQUIRE_FALSE(run.timed_out);
  CHECK(compare(run.bp, ref) == "");
  tvr::FrameStats stats0 = stats;   // the reference's counts without leaping
  if (c.leap) {  // leaping changes no pixel: also the reference image without leaping
    tvr::FrameConfig no_leap = cfg;
    no_leap.leap = false;
    stats0 = tvr::FrameStats();
    CHECK(compare(run.bp, tvr::render_base_plane(no_leap, vol, 1, stats0)) == "");
  }
  CHECK(run.bundles == stats.bundles);
  // Without leaping and without done lanes the samples are data-independent: the same count.
  // (firsthit / composite: the RTL skips done lanes and stops on feedback some cycles old.)
  const bool stops = c.mode == tvr::Mode::FirstHit || c.mode == tvr::Mode::Composite;
  if ((!c.leap || !has_leap) && !stops) CHECK(run.samples == stats0.samples);
  if (!has_leap) {
    CHECK(run.leaps == 0);
    CHECK(run.leap_steps == 0);
    CHECK(run.scan_requests == 0);
    CHECK(run.scan_cycles <= 2);
  }
  dut->final();
}

template <typename Dut>
void check(const Case& c, int lanes, int max_latency, double stall, uint32_t seed, bool has_leap = true) {
  check_volume<Dut>(tvr::make_phantom(c.phantom), c, lanes, max_latency, stall, seed, has_leap);
}

// A volume with one dim of 256 (32 bricks, register dim-1 = 255) and 8 along the others:
// blobs on a dark background, so that bricks of every kind (empty, partly, full) occur.
tvr::Volume long_volume(int axis) {
  tvr::Volume vol;
  vol.dims = {8, 8, 8};
  vol.dims[size_t(axis)] = 256;
  vol.name = "long" + std::to_string(axis);
  vol.data.resize(vol.size());
  for (int z = 0; z < vol.dims[2]; ++z)
    for (int y = 0; y < vol.dims[1]; ++y)
      for (int x = 0; x < vol.dims[0]; ++x) {
        const int p[3] = {x, y, z};
        const int u = p[axis], v = p[(axis + 1) % 3], w = p[(axis + 2) % 3];
        const int dv = v - 4, dw = w - 3;
        // blobs every 40 voxels along the long axis, their size and value varying with u
        const int c = (u % 40) - 20, r2 = c * c + 4 * (dv * dv + dw * dw);
        uint32_t val = r2 < 60 + (u % 7) * 10 ? 60 + uint32_t((u * 37) % 190) : uint32_t((u * 13 + v * 5 + w) % 9);
        if (u >= 248) val = 200 + uint32_t(v + w);   // the last brick along the long axis
        vol.data[size_t(x) + size_t(vol.dims[0]) * (size_t(y) + size_t(vol.dims[1]) * z)] = uint8_t(val);
      }
  return vol;
}

const tvr::Mode kModes[] = {tvr::Mode::FirstHit, tvr::Mode::Average, tvr::Mode::Mip, tvr::Mode::MinIp,
                            tvr::Mode::Composite};
// Views that make each axis principal, in both directions, with slopes of both signs.
const double kViews[][2] = {{0, 0}, {35, 20}, {-120, -30}, {80, 10}, {10, 75}, {200, -60}};

}  // namespace

TEST_CASE("raycaster: every mode and view matches the reference at P 4", "[rtl][image]") {
  // The views take the base plane in both row orders (bottom-up when M11 < 0).
  int bottom_up = 0;
  for (auto& v : kViews)
    bottom_up += tvr::bp_bottom_up(make_config(tvr::make_phantom("sphere:24"), {"sphere:24", v[0], v[1], kModes[0], true}, 4));
  CHECK(bottom_up > 0);
  CHECK(bottom_up < int(std::size(kViews)));
  for (auto m : kModes)
    for (bool leap : {true, false})
      for (auto& v : kViews) check<Vtvr_raycaster_p4>({"sphere:24", v[0], v[1], m, leap}, 4, 0, 0.0, 1);
}

TEST_CASE("raycaster: every mode matches the reference at P 1", "[rtl][image]") {
  for (auto m : kModes)
    for (bool leap : {true, false})
      for (auto& v : {kViews[1], kViews[2], kViews[4]})
        check<Vtvr_raycaster_p1>({"sphere:20", v[0], v[1], m, leap}, 1, 0, 0.0, 2);
}

TEST_CASE("raycaster: long random latency and back-pressure change no pixel", "[rtl][image]") {
  uint32_t seed = 10;
  for (auto m : kModes) {
    check<Vtvr_raycaster_p4>({"shepp-logan:24", 35, 20, m, true}, 4, 30, 0.3, seed++);
    check<Vtvr_raycaster_p1>({"torus:20", -120, -30, m, true}, 1, 30, 0.3, seed++);
  }
}

TEST_CASE("raycaster: larger phantoms and many views", "[rtl][image][slow]") {
  uint32_t seed = 100;
  for (const char* ph : {"shepp-logan:48", "box:40", "torus:40"})
    for (auto m : kModes)
      for (auto& v : kViews) check<Vtvr_raycaster_p4>({ph, v[0], v[1], m, true}, 4, 12, 0.2, seed++);
}

TEST_CASE("raycaster: a dim of 256 (32 bricks) matches the reference in every mode along and across it", "[rtl][image]") {
  // Views along the long axis (both directions) and across it, with slopes of both signs.
  const double views[3][4][2] = {
      {{90, 0}, {-90, 0}, {0, 0}, {30, 60}},       // x long: along +-x, along z, oblique
      {{0, 90}, {0, -90}, {0, 0}, {-40, 25}},      // y long
      {{0, 0}, {180, 0}, {90, 0}, {60, -30}}};     // z long
  uint32_t seed = 200;
  for (int axis = 0; axis < 3; ++axis) {
    const tvr::Volume vol = long_volume(axis);
    for (auto m : kModes)
      for (auto& v : views[axis]) {
        check_volume<Vtvr_raycaster_p4>(vol, {"long", v[0], v[1], m, true}, 4, 0, 0.0, seed++);
      }
    check_volume<Vtvr_raycaster_p1>(vol, {"long", 35, 20, tvr::Mode::Mip, true}, 1, 3, 0.1, seed++);
    check_volume<Vtvr_raycaster_p4>(vol, {"long", -20, 40, tvr::Mode::Composite, false}, 4, 5, 0.2, seed++);
  }
}

TEST_CASE("raycaster: a core built for 32^3 (MaxDimLog2 5) matches the reference, dims up to 32", "[rtl][image]") {
  // Its template and crossing tables hold 32 and 33 entries; a dim of 32 reaches both ends.
  uint32_t seed = 40;
  for (auto m : kModes)
    for (auto& v : kViews) check<Vtvr_raycaster_p4_d5>({"sphere:32", v[0], v[1], m, true}, 4, 4, 0.1, seed++);
  check<Vtvr_raycaster_p4_d5>({"shepp-logan:24", 35, 20, tvr::Mode::Composite, false}, 4, 0, 0.0, seed++);
}

TEST_CASE("raycaster without leaping (HasLeap 0): every mode and view matches the reference at P 4, MODE.leap set or not", "[rtl][image]") {
  for (auto m : kModes)
    for (bool leap : {true, false})
      for (auto& v : kViews) check<Vtvr_raycaster_p4_nl>({"sphere:24", v[0], v[1], m, leap}, 4, 0, 0.0, 300, false);
}

TEST_CASE("raycaster without leaping (HasLeap 0): a 32^3 build at P 1 matches the reference in every mode", "[rtl][image]") {
  uint32_t seed = 320;
  for (auto m : kModes)
    for (bool leap : {true, false}) {
      for (auto& v : {kViews[1], kViews[2], kViews[4]})
        check<Vtvr_raycaster_p1_nl>({"sphere:20", v[0], v[1], m, leap}, 1, 0, 0.0, seed++, false);
      // a dim of 32 reaches both ends of the 32-entry tables
      check<Vtvr_raycaster_p1_nl>({"sphere:32", 80, 10, m, leap}, 1, 2, 0.1, seed++, false);
    }
}

TEST_CASE("raycaster without leaping (HasLeap 0): long random latency and back-pressure change no pixel", "[rtl][image]") {
  uint32_t seed = 340;
  for (auto m : kModes) {
    check<Vtvr_raycaster_p4_nl>({"shepp-logan:24", 35, 20, m, true}, 4, 30, 0.3, seed++, false);
    check<Vtvr_raycaster_p1_nl>({"torus:20", -120, -30, m, false}, 1, 30, 0.3, seed++, false);
  }
}

TEST_CASE("raycaster without leaping (HasLeap 0): a dim of 256 matches the reference along and across it", "[rtl][image]") {
  const double views[3][2][2] = {{{90, 0}, {30, 60}}, {{0, -90}, {-40, 25}}, {{180, 0}, {60, -30}}};
  uint32_t seed = 360;
  for (int axis = 0; axis < 3; ++axis) {
    const tvr::Volume vol = long_volume(axis);
    for (auto m : kModes)
      for (auto& v : views[axis])
        check_volume<Vtvr_raycaster_p4_nl>(vol, {"long", v[0], v[1], m, seed % 2 == 0}, 4, 0, 0.0, seed++, false);
  }
}

TEST_CASE("raycaster without leaping (HasLeap 0): larger phantoms and many views", "[rtl][image][slow]") {
  uint32_t seed = 400;
  for (const char* ph : {"shepp-logan:48", "torus:40"})
    for (auto m : kModes)
      for (auto& v : kViews) check<Vtvr_raycaster_p4_nl>({ph, v[0], v[1], m, seed % 2 == 0}, 4, 12, 0.2, seed++, false);
}
