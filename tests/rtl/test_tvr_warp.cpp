// Bench of rtl/tvr_warp.sv against tvr::warp_image (ref/src/warp.cpp): random base-plane
// images and affine maps (rotation, scale, shear, out-of-range), nearest and bilinear, random
// back-pressure on the pixel stream; every viewport pixel, sof/eol flags and done compared.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>

#include "Vtvr_warp.h"
#include "backend_bench.h"
#include "tvr/warp.h"

namespace {

constexpr int kMaxBpW = 64, kMaxBpH = 64;  // the verilated build's parameters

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

// A rotation by `deg`, scale `s` and offset, base plane centre on the viewport centre.
void random_map(std::mt19937& rng, tvr::FrameConfig& cfg) {
  std::uniform_real_distribution<double> U(0, 1);
  const double deg = U(rng) * 360, s = 0.3 + U(rng) * 1.5, shear = U(rng) - 0.5;
  const double c = std::cos(deg * M_PI / 180) * s, n = std::sin(deg * M_PI / 180) * s;
  const double m00 = c, m01 = -n + shear, m10 = n, m11 = c;
  const double cx = cfg.out_w / 2.0, cy = cfg.out_h / 2.0;
  const double t0 = cfg.bp_w / 2.0 - (m00 * cx + m01 * cy) + (U(rng) - 0.5) * 4;
  const double t1 = cfg.bp_h / 2.0 - (m10 * cx + m11 * cy) + (U(rng) - 0.5) * 4;
  auto q = [](double v) { return int32_t(std::lround(v * 65536)); };
  cfg.warp_m = {q(m00), q(m01), q(m10), q(m11)};
  cfg.warp_t = {q(t0), q(t1)};
}

struct WarpRun {
  tvr::Image img;
  uint64_t cycles = 0;
};

WarpRun run_rtl(const tvr::FrameConfig& cfg, const tvr::BasePlaneImage& bp, double stall, uint32_t seed) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto dut = std::make_unique<Vtvr_warp>(ctx.get());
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
  size_t in_idx = 0, out_idx = 0;
  const size_t n_out = size_t(cfg.out_w) * cfg.out_h;
  bool done = false;
  for (uint64_t cyc = 0; cyc < 100 * (n_out + bp.px.size()) + 1000 && !done; ++cyc) {
    const bool offer = in_idx < bp.px.size() && U(rng) >= stall;
    dut->in_valid_i = offer;
    if (offer) tvr_bench::pack_pixel(dut->in_pixel_i, bp.px[in_idx]);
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

void compare(const tvr::Image& rtl, const tvr::Image& ref) {
  REQUIRE(rtl.rgba.size() == ref.rgba.size());
  for (size_t i = 0; i < ref.rgba.size(); ++i) {
    INFO("viewport pixel x=" << i % ref.w << " y=" << i / ref.w);
    REQUIRE(rtl.rgba[i] == ref.rgba[i]);
    REQUIRE(rtl.depth[i] == ref.depth[i]);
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
    const auto rtl = run_rtl(cfg, bp, iter < 4 ? 0.0 : 0.4, 100 + iter);
    compare(rtl.img, ref);
    if (iter < 4) {  // no back-pressure: 1 cycle per pixel (nearest), 4 (bilinear), plus loading
      const double per_px = cfg.bilinear ? 4 : 1;
      CHECK(rtl.cycles <= bp.px.size() + per_px * cfg.out_w * cfg.out_h + 8);
    }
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
    const auto rtl = run_rtl(cfg, bp, 0.2, 9);
    for (size_t i = 0; i < bp.px.size(); ++i) {
      REQUIRE(rtl.img.rgba[i] == bp.px[i].rgba);
      REQUIRE(rtl.img.depth[i] == bp.px[i].depth);
    }
  }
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
    compare(run_rtl(cfg, bp, 0.3, iter).img, tvr::warp_image(cfg, bp));
  }
}
