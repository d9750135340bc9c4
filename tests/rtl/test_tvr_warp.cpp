// Bench of rtl/tvr_warp.sv against tvr::warp_image (ref/src/model/warp.cpp): random base-plane
// images and affine maps (rotation, scale, shear, out-of-range, extreme int32 coefficients),
// nearest and bilinear, random back-pressure on the pixel stream; every viewport pixel,
// sof/eol flags and done compared. Two builds: the default one (Vtvr_warp) and the
// nearest-only one (Vtvr_warp_nearest, HasBilinear = 0), which must ignore cfg.bilinear.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>

#include "Vtvr_warp.h"
#include "Vtvr_warp_nearest.h"
#include "backend_bench.h"
#include "tvr/warp.h"

namespace {

constexpr int kMaxBpW = 64, kMaxBpH = 64;    // Vtvr_warp's parameters (units_shade.cmake)
constexpr int kNearBpW = 32, kNearBpH = 32;  // Vtvr_warp_nearest's

tvr::BasePlaneImage random_bp(std::mt19937& rng, int w, int h) {
  tvr::BasePlaneImage bp;
  bp.w = w;
  bp.h = h;
  bp.px.resize(size_t(w) * h);
  for (auto& p : bp.px) {
    p.rgba = rng();
    p.depth = (rng() % 4 == 0) ? tvr::kNoDepth : uint16_t(rng() % 300);
    p.hit_a = rng() % 256;
    p.hit_b = rng() % 256;
    p.hit_k = rng() % 256;
  }
  return bp;
}

int32_t q16(double v) { return int32_t(std::lround(v * 65536)); }

// A rotation by `deg`, scale `s` and offset, base plane centre on the viewport centre.
void random_map(std::mt19937& rng, tvr::FrameConfig& cfg, double min_scale = 0.3, double max_scale = 1.8) {
  std::uniform_real_distribution<double> U(0, 1);
  const double deg = U(rng) * 360, s = min_scale + U(rng) * (max_scale - min_scale), shear = U(rng) - 0.5;
  const double c = std::cos(deg * M_PI / 180) * s, n = std::sin(deg * M_PI / 180) * s;
  const double m00 = c, m01 = -n + shear * s, m10 = n, m11 = c;
  const double cx = cfg.out_w / 2.0, cy = cfg.out_h / 2.0;
  const double t0 = cfg.bp_w / 2.0 - (m00 * cx + m01 * cy) + (U(rng) - 0.5) * 4;
  const double t1 = cfg.bp_h / 2.0 - (m10 * cx + m11 * cy) + (U(rng) - 0.5) * 4;
  cfg.warp_m = {q16(m00), q16(m01), q16(m10), q16(m11)};
  cfg.warp_t = {q16(t0), q16(t1)};
}

struct WarpRun {
  tvr::Image img;
  uint64_t cycles = 0;
};

template <typename Dut>
WarpRun run_rtl(const tvr::FrameConfig& cfg, const tvr::BasePlaneImage& bp, double stall, uint32_t seed) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto dut = std::make_unique<Dut>(ctx.get());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  tvr_bench::pack_cfg(dut->cfg_i, cfg);
  dut->start_i = 0;
  dut->in_valid_i = 0;
  dut->px_ready_i = 0;
  auto tick = [&] { dut->clk_i = 1; dut->eval(); dut->clk_i = 0; dut->eval(); };
  tvr_bench::reset(*dut, tick);
  dut->start_i = 1;
  tick();
  dut->start_i = 0;

  WarpRun run;
  run.img.w = int(cfg.out_w);
  run.img.h = int(cfg.out_h);
  const std::vector<tvr::BpPixel> in = tvr_bench::stream_order(cfg, bp.px);  // bottom-up when M11 < 0
  size_t in_idx = 0, out_idx = 0;
  const size_t n_out = size_t(cfg.out_w) * cfg.out_h;
  bool done = false;
  for (uint64_t cyc = 0; cyc < 100 * (n_out + bp.px.size()) + 1000 && !done; ++cyc) {
    const bool offer = in_idx < bp.px.size() && U(rng) >= stall;
    dut->in_valid_i = offer;
    if (offer) tvr_bench::pack_pixel(dut->in_pixel_i, in[in_idx]);
    dut->px_ready_i = U(rng) >= stall;
    dut->eval();
    if (offer && dut->in_ready_o) ++in_idx;
    if (dut->px_valid_o && dut->px_ready_i) {
      REQUIRE(out_idx < n_out);
      const uint64_t d = dut->px_data_o;
      run.img.rgba.push_back(uint32_t(d));
      run.img.depth.push_back(uint16_t(d >> 32));
      const size_t x = out_idx % cfg.out_w;
      REQUIRE(bool(dut->px_sof_o) == (out_idx == 0));
      REQUIRE(bool(dut->px_eol_o) == (x == cfg.out_w - 1));
      ++out_idx;
    }
    if (dut->done_o) {
      REQUIRE(out_idx == n_out);
      done = true;
    }
    tick();
    ++run.cycles;
  }
  REQUIRE(done);
  REQUIRE(in_idx == bp.px.size());
  return run;
}

// Every pixel; returns how many viewport pixels sampled the base plane (not background).
size_t compare(const tvr::Image& rtl, const tvr::Image& ref) {
  REQUIRE(rtl.rgba.size() == ref.rgba.size());
  size_t inside = 0;
  for (size_t i = 0; i < ref.rgba.size(); ++i) {
    INFO("viewport pixel x=" << i % ref.w << " y=" << i / ref.w);
    REQUIRE(rtl.rgba[i] == ref.rgba[i]);
    REQUIRE(rtl.depth[i] == ref.depth[i]);
    inside += ref.rgba[i] != 0 || ref.depth[i] != tvr::kNoDepth;
  }
  return inside;
}

// The reference image a build should produce: the nearest-only build ignores cfg.bilinear.
tvr::Image expected(tvr::FrameConfig cfg, const tvr::BasePlaneImage& bp, bool has_bilinear) {
  if (!has_bilinear) cfg.bilinear = false;
  return tvr::warp_image(cfg, bp);
}

// Maps whose u, v reach the int32 coefficients' extremes. Each probe makes one viewport pixel
// land exactly 2^41 (or -2^41) plus a base-plane position away from the plane: a u, v
// accumulator narrower than 42 bits would wrap there and sample the plane.
std::vector<tvr::FrameConfig> extreme_maps(std::mt19937& rng, int bp_w, int bp_h) {
  std::vector<tvr::FrameConfig> maps;
  auto base = [&](uint32_t w, uint32_t h) {
    tvr::FrameConfig cfg;
    cfg.bp_w = uint32_t(bp_w);
    cfg.bp_h = uint32_t(bp_h);
    cfg.out_w = w;
    cfg.out_h = h;
    return cfg;
  };
  const int32_t kMax = INT32_MAX, kMin = INT32_MIN;
  const int32_t col = int32_t(rng() % uint32_t(bp_w)), row = int32_t(rng() % uint32_t(bp_h));
  {  // u(1023, 1) = T0 + (2^31 - 1) * 1024 = 2^41 + col * 2^16; v = row everywhere
    auto cfg = base(1024, 2);
    cfg.warp_m = {kMax, kMax, 0, 0};
    cfg.warp_t = {1024 + col * 65536, row * 65536};
    maps.push_back(cfg);
  }
  {  // u(1023, 1) = T0 - 2^31 * 1024 = col * 2^16 - 2^41; (0, 0) samples (col, row)
    auto cfg = base(1024, 2);
    cfg.warp_m = {kMin, kMin, 0, 0};
    cfg.warp_t = {col * 65536, row * 65536};
    maps.push_back(cfg);
  }
  {  // the same along v, with rows: v(1, 1023) = 2^41 + row * 2^16
    auto cfg = base(2, 1024);
    cfg.warp_m = {0, 0, kMax, kMax};
    cfg.warp_t = {col * 65536, 1024 + row * 65536};
    maps.push_back(cfg);
  }
  {  // every coefficient at an extreme, both signs mixed
    auto cfg = base(64, 40);
    cfg.warp_m = {kMin, kMax, kMax, kMin};
    cfg.warp_t = {kMax, kMin};
    maps.push_back(cfg);
  }
  for (int i = 0; i < 4; ++i) {  // random int32 everywhere (mostly background)
    auto cfg = base(1 + rng() % 64, 1 + rng() % 64);
    cfg.warp_m = {int32_t(rng()), int32_t(rng()), int32_t(rng()), int32_t(rng())};
    cfg.warp_t = {int32_t(rng()), int32_t(rng())};
    maps.push_back(cfg);
  }
  {  // mirrored (negative scales) from a large positive offset, steps above one pixel
    auto cfg = base(90, 70);
    cfg.warp_m = {q16(-1.37), q16(0.21), q16(-0.18), q16(-2.6)};
    cfg.warp_t = {q16(bp_w + 60.3), q16(bp_h + 80.7)};
    maps.push_back(cfg);
  }
  {  // half-pixel steps from -1/2: the rounding at every edge, (u + 2^15) >> 16 exactly
    auto cfg = base(2 * uint32_t(bp_w) + 3, 2 * uint32_t(bp_h) + 3);
    cfg.warp_m = {32768, 0, 0, 32768};
    cfg.warp_t = {-32768 - 65536, -32768};
    maps.push_back(cfg);
  }
  {  // steps of whole columns, negative rows, offsets just below half a pixel
    auto cfg = base(40, 40);
    cfg.warp_m = {3 * 65536, -65536, 65536, -2 * 65536};
    cfg.warp_t = {-32769, bp_h * 65536 + 32767};
    maps.push_back(cfg);
  }
  return maps;
}

template <typename Dut>
void check_extreme_maps(int bp_w, int bp_h, bool has_bilinear, uint32_t seed) {
  std::mt19937 rng(seed);
  const auto bp = random_bp(rng, bp_w, bp_h);
  const auto maps = extreme_maps(rng, bp_w, bp_h);
  for (size_t m = 0; m < maps.size(); ++m)
    for (bool bilinear : {false, true}) {
      auto cfg = maps[m];
      cfg.bilinear = bilinear;
      INFO("map " << m << " out " << cfg.out_w << "x" << cfg.out_h << " bilinear " << bilinear);
      const auto ref = expected(cfg, bp, has_bilinear);
      const size_t inside = compare(run_rtl<Dut>(cfg, bp, m % 2 ? 0.3 : 0.0, uint32_t(m)).img, ref);
      if (m < 3) CHECK(inside >= 1);  // the probe maps do sample the plane somewhere
    }
}

}  // namespace

TEST_CASE("tvr_warp: nearest and bilinear equal the reference", "[rtl]") {
  std::mt19937 rng(11);
  for (int iter = 0; iter < 12; ++iter) {
    tvr::FrameConfig cfg;
    cfg.bp_w = 1 + rng() % kMaxBpW;
    cfg.bp_h = 1 + rng() % kMaxBpH;
    if (iter == 0) cfg.bp_w = kMaxBpW, cfg.bp_h = kMaxBpH;
    cfg.out_w = 1 + rng() % 48;
    cfg.out_h = 1 + rng() % 48;
    cfg.bilinear = iter % 2;
    random_map(rng, cfg);
    const auto bp = random_bp(rng, int(cfg.bp_w), int(cfg.bp_h));
    INFO("iteration " << iter << " bp " << cfg.bp_w << "x" << cfg.bp_h << " out " << cfg.out_w << "x"
                      << cfg.out_h << " bilinear " << cfg.bilinear);
    const auto ref = tvr::warp_image(cfg, bp);
    const auto rtl = run_rtl<Vtvr_warp>(cfg, bp, iter < 4 ? 0.0 : 0.4, 100 + iter);
    compare(rtl.img, ref);
    if (iter < 4)  // no back-pressure: 1 cycle per pixel, nearest or bilinear, plus at most the load
      CHECK(rtl.cycles <= bp.px.size() + cfg.out_w * cfg.out_h + 8);
  }
}

TEST_CASE("tvr_warp: identity map reproduces the base plane", "[rtl]") {
  std::mt19937 rng(5);
  tvr::FrameConfig cfg;
  cfg.bp_w = cfg.out_w = 37;
  cfg.bp_h = cfg.out_h = 21;
  const auto bp = random_bp(rng, 37, 21);
  for (bool bilinear : {false, true}) {
    cfg.bilinear = bilinear;
    const auto rtl = run_rtl<Vtvr_warp>(cfg, bp, 0.2, 9);
    for (size_t i = 0; i < bp.px.size(); ++i) {
      REQUIRE(rtl.img.rgba[i] == bp.px[i].rgba);
      REQUIRE(rtl.img.depth[i] == bp.px[i].depth);
    }
  }
}

TEST_CASE("tvr_warp: the walk overlaps the loading where the map allows", "[rtl]") {
  // Identity map, no back-pressure: viewport row y needs base-plane rows up to y (+1 when
  // bilinear), so the warp follows the input a row behind and a frame costs about the load
  // plus one row, not the load plus the whole viewport as in a warp that waits for the plane.
  std::mt19937 rng(6);
  tvr::FrameConfig cfg;
  cfg.bp_w = cfg.out_w = 40;
  cfg.bp_h = cfg.out_h = 30;
  const auto bp = random_bp(rng, 40, 30);
  for (bool bilinear : {false, true}) {
    cfg.bilinear = bilinear;
    const auto rtl = run_rtl<Vtvr_warp>(cfg, bp, 0.0, 3);
    compare(rtl.img, tvr::warp_image(cfg, bp));
    CHECK(rtl.cycles <= bp.px.size() + 3 * cfg.out_w + 10);
  }
  // Flipped vertically (M11 < 0): viewport row y needs base-plane rows from bp_h - 1 - y up,
  // and the base plane arrives bottom-up, so the walk follows it just the same.
  cfg.warp_m = {65536, 0, 0, -65536};
  cfg.warp_t = {0, int32_t(cfg.bp_h - 1) * 65536};
  for (bool bilinear : {false, true}) {
    cfg.bilinear = bilinear;
    const auto rtl = run_rtl<Vtvr_warp>(cfg, bp, 0.0, 4);
    compare(rtl.img, tvr::warp_image(cfg, bp));
    CHECK(rtl.cycles <= bp.px.size() + 3 * cfg.out_w + 10);
  }
}

TEST_CASE("tvr_warp: extreme int32 coefficients equal the reference", "[rtl]") {
  check_extreme_maps<Vtvr_warp>(kMaxBpW, kMaxBpH, true, 21);
  check_extreme_maps<Vtvr_warp>(23, 9, true, 22);
}

TEST_CASE("tvr_warp: large frame at the build maximum", "[rtl][slow]") {
  std::mt19937 rng(77);
  for (int iter = 0; iter < 4; ++iter) {
    tvr::FrameConfig cfg;
    cfg.bp_w = kMaxBpW;
    cfg.bp_h = kMaxBpH;
    cfg.out_w = 200 + rng() % 56;
    cfg.out_h = 200 + rng() % 56;
    cfg.bilinear = iter % 2;
    random_map(rng, cfg);
    const auto bp = random_bp(rng, kMaxBpW, kMaxBpH);
    compare(run_rtl<Vtvr_warp>(cfg, bp, 0.3, iter).img, tvr::warp_image(cfg, bp));
  }
}

TEST_CASE("tvr_warp nearest-only: random maps equal the nearest reference", "[rtl]") {
  std::mt19937 rng(31);
  for (int iter = 0; iter < 12; ++iter) {
    tvr::FrameConfig cfg;
    cfg.bp_w = 1 + rng() % kNearBpW;
    cfg.bp_h = 1 + rng() % kNearBpH;
    if (iter == 0) cfg.bp_w = kNearBpW, cfg.bp_h = kNearBpH;
    cfg.out_w = 1 + rng() % 48;
    cfg.out_h = 1 + rng() % 48;
    cfg.bilinear = iter % 2;  // ignored by this build
    random_map(rng, cfg);
    const auto bp = random_bp(rng, int(cfg.bp_w), int(cfg.bp_h));
    INFO("iteration " << iter << " bp " << cfg.bp_w << "x" << cfg.bp_h << " out " << cfg.out_w << "x"
                      << cfg.out_h << " bilinear bit " << cfg.bilinear);
    const auto rtl = run_rtl<Vtvr_warp_nearest>(cfg, bp, iter < 4 ? 0.0 : 0.4, 200 + iter);
    compare(rtl.img, expected(cfg, bp, false));
    if (iter < 4)  // no back-pressure: loading, then 1 cycle per viewport pixel
      CHECK(rtl.cycles <= bp.px.size() + size_t(cfg.out_w) * cfg.out_h + 8);
  }
}

TEST_CASE("tvr_warp nearest-only: identity map reproduces the base plane", "[rtl]") {
  std::mt19937 rng(6);
  tvr::FrameConfig cfg;
  cfg.bp_w = cfg.out_w = kNearBpW;
  cfg.bp_h = cfg.out_h = 19;
  const auto bp = random_bp(rng, kNearBpW, 19);
  const auto rtl = run_rtl<Vtvr_warp_nearest>(cfg, bp, 0.2, 10);
  for (size_t i = 0; i < bp.px.size(); ++i) {
    REQUIRE(rtl.img.rgba[i] == bp.px[i].rgba);
    REQUIRE(rtl.img.depth[i] == bp.px[i].depth);
  }
}

TEST_CASE("tvr_warp nearest-only: extreme int32 coefficients equal the reference", "[rtl]") {
  check_extreme_maps<Vtvr_warp_nearest>(kNearBpW, kNearBpH, false, 41);
  check_extreme_maps<Vtvr_warp_nearest>(5, 17, false, 42);
}

TEST_CASE("tvr_warp nearest-only: viewport larger than the base plane", "[rtl]") {
  std::mt19937 rng(51);
  for (int iter = 0; iter < 4; ++iter) {
    tvr::FrameConfig cfg;
    cfg.bp_w = iter == 0 ? kNearBpW : 1 + rng() % kNearBpW;
    cfg.bp_h = iter == 0 ? kNearBpH : 1 + rng() % kNearBpH;
    cfg.out_w = 150 + rng() % 100;
    cfg.out_h = 100 + rng() % 100;
    cfg.bilinear = iter % 2;
    random_map(rng, cfg, 0.05, 0.3);  // magnified 3x to 20x
    const auto bp = random_bp(rng, int(cfg.bp_w), int(cfg.bp_h));
    INFO("iteration " << iter << " bp " << cfg.bp_w << "x" << cfg.bp_h << " out " << cfg.out_w << "x" << cfg.out_h);
    const size_t inside = compare(run_rtl<Vtvr_warp_nearest>(cfg, bp, iter % 2 ? 0.3 : 0.0, 300 + iter).img,
                                  expected(cfg, bp, false));
    CHECK(inside > 0);  // the viewport centre shows the base plane's centre
  }
}

TEST_CASE("tvr_warp nearest-only: 1024 x 1024 viewport", "[rtl][slow]") {
  std::mt19937 rng(61);
  tvr::FrameConfig cfg;
  cfg.bp_w = kNearBpW;
  cfg.bp_h = kNearBpH;
  cfg.out_w = cfg.out_h = 1024;
  random_map(rng, cfg, 0.02, 0.05);
  const auto bp = random_bp(rng, kNearBpW, kNearBpH);
  compare(run_rtl<Vtvr_warp_nearest>(cfg, bp, 0.1, 7).img, expected(cfg, bp, false));
}
