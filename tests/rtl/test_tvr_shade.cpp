// Bench of rtl/tvr_shade.sv against tvr::Shade::run (ref/src/model/shade.cpp): first-hit base planes of
// a sphere phantom and of random volumes (hits from a straight scan along z), random height
// fields with holes and depth jumps; polygon (sum and mean), gradient and sobel normals, smoothing off / 3 / 5,
// anisotropic scales, random light and view; P-bank memory with random latency and ready,
// random back-pressure on both streams; every output pixel compared (rgba, depth, hit); without
// stalls, polygon frames at one pixel per cycle and volume normals at 1 + the largest bank class per hit pixel.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>

#include "Vtvr_shade.h"
#include "backend_bench.h"
#include "tvr/shade.h"

namespace {

constexpr int kLanes = 4, kAddrW = 24;  // the verilated build's parameters (MaxBpW = 64)

// First hit along +z of every (x, y) column: a = x, b = y, k = z (k_axis = 2, k_dir = 0).
tvr::BasePlaneImage scan_z(const tvr::Volume& vol, int threshold) {
  tvr::BasePlaneImage bp;
  bp.w = vol.nx();
  bp.h = vol.ny();
  bp.px.resize(size_t(bp.w) * bp.h);
  for (int y = 0; y < vol.ny(); ++y)
    for (int x = 0; x < vol.nx(); ++x) {
      auto& p = bp.at(x, y);
      for (int z = 0; z < vol.nz(); ++z)
        if (vol.at(x, y, z) >= threshold) {
          p.depth = uint16_t(z);
          p.hit_a = uint16_t(x);
          p.hit_b = uint16_t(y);
          p.hit_k = uint16_t(z);
          p.rgba = tvr::pack_rgba(vol.at(x, y, z), 255 - vol.at(x, y, z), 128, 200);
          break;
        }
    }
  return bp;
}

tvr::Volume sphere(int n) {
  tvr::Volume v;
  v.dims = {n, n, n};
  v.data.resize(v.size());
  const double c = (n - 1) / 2.0, r = n * 0.4;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double d = std::sqrt((x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c));
        v.data[size_t(x) + size_t(n) * (y + size_t(n) * z)] = uint8_t(std::clamp(200.0 - 60.0 * (d - r), 0.0, 255.0));
      }
  v.name = "sphere";
  return v;
}

// A bumpy height field with holes and cliffs (hit positions consistent with the depth).
tvr::BasePlaneImage height_field(std::mt19937& rng, int w, int h) {
  tvr::BasePlaneImage bp;
  bp.w = w;
  bp.h = h;
  bp.px.resize(size_t(w) * h);
  const double fx = 0.1 + (rng() % 100) / 300.0, fy = 0.1 + (rng() % 100) / 300.0;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      if (rng() % 10 == 0) continue;  // hole
      auto& p = bp.at(c, r);
      int k = int(20 + 8 * std::sin(c * fx) * std::cos(r * fy)) + int(rng() % 3) + ((c / 7 + r / 5) % 3 == 0 ? 9 : 0);
      p.depth = uint16_t(k);
      p.hit_a = uint16_t(c + int(rng() % 3) - 1 + 2);
      p.hit_b = uint16_t(r + int(rng() % 3) - 1 + 2);
      p.hit_k = uint16_t(k);
      p.rgba = rng();
    }
  return bp;
}

std::array<int32_t, 3> random_unit(std::mt19937& rng) {
  std::normal_distribution<double> N;
  double v[3] = {N(rng), N(rng), std::abs(N(rng)) + 0.3};
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {int32_t(std::lround(v[0] / l * 16384)), int32_t(std::lround(v[1] / l * 16384)), int32_t(std::lround(v[2] / l * 16384))};
}

tvr::FrameConfig shade_cfg(std::mt19937& rng, const tvr::Volume& vol, int bp_w, int bp_h) {
  tvr::FrameConfig cfg;
  cfg.dims = {uint32_t(vol.nx()), uint32_t(vol.ny()), uint32_t(vol.nz())};
  cfg.lanes = kLanes;
  cfg.stride_y = (vol.nx() + kLanes - 1) / kLanes;
  cfg.stride_z = cfg.stride_y * vol.ny();
  cfg.k_axis = 2;
  cfg.bp_w = bp_w;
  cfg.bp_h = bp_h;
  cfg.mode = tvr::Mode::FirstHit;
  cfg.shade = true;
  cfg.max_jump = 1 + rng() % 6;
  if (rng() % 2) cfg.warp_m[3] = -65536;  // the base plane arrives bottom-up
  cfg.normal_scale = {256, uint32_t(128 + rng() % 129), uint32_t(64 + rng() % 193)};
  cfg.gradient_scale = {uint32_t(128 + rng() % 129), 256, uint32_t(64 + rng() % 193)};
  cfg.light = random_unit(rng);
  cfg.view = random_unit(rng);
  if (rng() % 3 == 0) cfg.view[2] = -cfg.view[2];  // normals flip towards a viewer behind
  cfg.ka = 51;
  cfg.kd = 205;
  cfg.ks = 77 + rng() % 100;
  cfg.smooth_thr = int32_t(std::lround(16384 * (0.5 + (rng() % 50) / 100.0)));
  cfg.spec = tvr::make_spec_lut(4 + rng() % 30);
  cfg.rsqrt = tvr::make_rsqrt_lut();
  return cfg;
}

std::vector<tvr::BpPixel> run_rtl(const tvr::FrameConfig& cfg, const tvr::BasePlaneImage& bp, const tvr::Volume& vol,
                                  int latency, double stall, uint32_t seed, uint64_t* cycles = nullptr) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto dut = std::make_unique<Vtvr_shade>(ctx.get());
  tvr_bench::BankedMemory mem(vol, kLanes, latency, stall, seed);
  std::mt19937 rng(seed * 13 + 5);
  std::uniform_real_distribution<double> U(0, 1);
  tvr_bench::pack_cfg(dut->cfg_i, cfg);
  dut->start_i = 0;
  dut->in_valid_i = 0;
  dut->out_ready_i = 0;
  dut->mc_req_ready_i = 0;
  dut->mc_rsp_valid_i = 0;
  dut->lut_wr_i = 0;
  auto tick = [&] { dut->clk_i = 1; dut->eval(); dut->clk_i = 0; dut->eval(); };
  tvr_bench::reset(*dut, tick);
  // LUT writes {we, sel, idx, data}: rsqrt, then spec.
  auto lut = [&](uint64_t sel, uint64_t idx, uint64_t data) {
    dut->lut_wr_i = (uint64_t(1) << 44) | (sel << 42) | (idx << 32) | data;
    tick();
  };
  for (int i = 0; i < tvr::kRsqrtLutSize; ++i) lut(2, i, cfg.rsqrt[i]);
  for (int i = 0; i < tvr::kSpecLutSize; ++i) lut(1, i, cfg.spec[i]);
  dut->lut_wr_i = 0;
  dut->start_i = 1;
  tick();
  dut->start_i = 0;

  const std::vector<tvr::BpPixel> in = tvr_bench::stream_order(cfg, bp.px);
  std::vector<tvr::BpPixel> out;
  size_t in_idx = 0;
  uint64_t cyc = 1;
  const uint64_t limit = 400 * bp.px.size() * (latency + 2) + 1000;
  for (; cyc < limit && out.size() < bp.px.size(); ++cyc) {
    uint64_t data;
    dut->mc_rsp_valid_i = mem.respond(cyc, data);
    dut->mc_rsp_data_i = uint32_t(data);
    dut->mc_req_ready_i = mem.ready_mask();
    const bool offer = in_idx < bp.px.size() && U(rng) >= stall;
    dut->in_valid_i = offer;
    if (offer) tvr_bench::pack_pixel(dut->in_pixel_i, in[in_idx]);
    dut->out_ready_i = U(rng) >= stall;
    dut->eval();
    mem.request(dut->mc_req_valid_o, dut->mc_req_addr_o.data(), kAddrW, cyc);
    if (offer && dut->in_ready_o) ++in_idx;
    if (dut->out_valid_o && dut->out_ready_i) out.push_back(tvr_bench::unpack_pixel(dut->out_pixel_o));
    tick();
  }
  REQUIRE(out.size() == bp.px.size());
  // Nothing more comes out.
  dut->out_ready_i = 1;
  dut->in_valid_i = 0;
  for (int i = 0; i < 50; ++i) {
    dut->eval();
    REQUIRE(!dut->out_valid_o);
    tick();
  }
  if (cycles) *cycles = cyc;
  return tvr_bench::image_order(cfg, out);
}

void compare(const std::vector<tvr::BpPixel>& rtl, const tvr::BasePlaneImage& ref) {
  REQUIRE(rtl.size() == ref.px.size());
  for (size_t i = 0; i < rtl.size(); ++i) {
    INFO("base-plane pixel c=" << i % ref.w << " r=" << i / ref.w);
    REQUIRE(rtl[i].rgba == ref.px[i].rgba);
    REQUIRE(rtl[i].depth == ref.px[i].depth);
    REQUIRE(rtl[i].hit_a == ref.px[i].hit_a);
    REQUIRE(rtl[i].hit_b == ref.px[i].hit_b);
    REQUIRE(rtl[i].hit_k == ref.px[i].hit_k);
  }
}

void check(const tvr::FrameConfig& cfg, const tvr::BasePlaneImage& bp, const tvr::Volume& vol, int latency,
           double stall, uint32_t seed) {
  tvr::BasePlaneImage ref = bp;
  tvr::Shade(cfg).run(ref, vol);
  uint64_t cycles = 0;
  compare(run_rtl(cfg, bp, vol, latency, stall, seed, &cycles), ref);
  // Polygon normals without stalls: one pixel per cycle; each window stage walks (w + H)(h + H)
  // positions (H = 1, 2) and the stages overlap, so a frame is the smoothing ring's walk plus
  // the pipeline's fill (about 60 cycles; the mean's five normalisers 10 more).
  if (stall == 0.0 && (cfg.normals == tvr::NormalMethod::PolygonSum || cfg.normals == tvr::NormalMethod::PolygonMean))
    CHECK(cycles <= uint64_t(bp.w + 2) * (bp.h + 2) + 2 * (bp.w + 2) + 90);
  // Volume normals at memory latency 0 without stalls: each hit pixel 1 + the largest bank
  // class of its taps (P = 4: gradient 3, sobel 7), each other pixel 1, plus the fill.
  if (stall == 0.0 && latency == 0 &&
      (cfg.normals == tvr::NormalMethod::Gradient || cfg.normals == tvr::NormalMethod::Sobel)) {
    uint64_t hits = 0;
    for (const auto& p : bp.px) hits += p.hit();
    const uint64_t per_hit = cfg.normals == tvr::NormalMethod::Sobel ? 8 : 4;
    INFO("cycles " << cycles << ", hit pixels " << hits << " of " << bp.px.size());
    CHECK(cycles <= hits * per_hit + (bp.px.size() - hits) + 2 * (bp.w + 2) + 90);
  }
}

}  // namespace

TEST_CASE("tvr_shade: polygon normals, smoothing off/3/5, equal the reference", "[rtl]") {
  std::mt19937 rng(1);
  const auto vol = sphere(20);
  const auto bp_sphere = scan_z(vol, 100);
  for (int iter = 0; iter < 6; ++iter) {
    const bool field = iter % 2;
    const auto bp = field ? height_field(rng, 9 + rng() % 30, 5 + rng() % 20) : bp_sphere;
    auto cfg = shade_cfg(rng, vol, bp.w, bp.h);
    cfg.smooth_k = std::array<uint32_t, 3>{0, 3, 5}[iter % 3];
    INFO("iteration " << iter << " smooth " << cfg.smooth_k << " bp " << bp.w << "x" << bp.h);
    check(cfg, bp, vol, 0, iter < 2 ? 0.0 : 0.3, 10 + iter);
  }
}

TEST_CASE("tvr_shade: gradient normals through the memory port equal the reference", "[rtl]") {
  std::mt19937 rng(2);
  for (int iter = 0; iter < 6; ++iter) {
    const auto vol = iter % 2 ? sphere(18) : tvr_bench::random_volume(rng, 12 + rng() % 8, 10 + rng() % 8, 10 + rng() % 8);
    const auto bp = scan_z(vol, iter % 2 ? 100 : 200);
    auto cfg = shade_cfg(rng, vol, bp.w, bp.h);
    cfg.normals = tvr::NormalMethod::Gradient;
    cfg.smooth_k = std::array<uint32_t, 3>{0, 3, 5}[iter % 3];
    INFO("iteration " << iter << " smooth " << cfg.smooth_k);
    check(cfg, bp, vol, iter < 2 ? 0 : 3 + 5 * iter, iter < 2 ? 0.0 : 0.3, 20 + iter);
  }
}

TEST_CASE("tvr_shade: polygon normals as the mean of unit polygon normals equal the reference", "[rtl]") {
  std::mt19937 rng(6);
  const auto vol = sphere(20);
  const auto bp_sphere = scan_z(vol, 100);
  for (int iter = 0; iter < 6; ++iter) {
    const bool field = iter % 2;
    const auto bp = field ? height_field(rng, 9 + rng() % 30, 5 + rng() % 20) : bp_sphere;
    auto cfg = shade_cfg(rng, vol, bp.w, bp.h);
    cfg.normals = tvr::NormalMethod::PolygonMean;
    cfg.smooth_k = std::array<uint32_t, 3>{0, 3, 5}[iter % 3];
    INFO("iteration " << iter << " smooth " << cfg.smooth_k << " bp " << bp.w << "x" << bp.h);
    check(cfg, bp, vol, 0, iter < 2 ? 0.0 : 0.3, 60 + iter);
  }
}

TEST_CASE("tvr_shade: sobel normals through the memory port equal the reference", "[rtl]") {
  std::mt19937 rng(7);
  for (int iter = 0; iter < 6; ++iter) {
    const auto vol = iter % 2 ? sphere(18) : tvr_bench::random_volume(rng, 12 + rng() % 8, 10 + rng() % 8, 10 + rng() % 8);
    const auto bp = scan_z(vol, iter % 2 ? 100 : 200);
    auto cfg = shade_cfg(rng, vol, bp.w, bp.h);
    cfg.normals = tvr::NormalMethod::Sobel;
    cfg.smooth_k = std::array<uint32_t, 3>{0, 3, 5}[iter % 3];
    INFO("iteration " << iter << " smooth " << cfg.smooth_k);
    check(cfg, bp, vol, iter < 2 ? 0 : 3 + 5 * iter, iter < 2 ? 0.0 : 0.3, 70 + iter);
  }
}

TEST_CASE("tvr_shade: passes pixels through when shading is off or the mode has no surface", "[rtl]") {
  std::mt19937 rng(3);
  const auto vol = sphere(16);
  const auto bp = scan_z(vol, 100);
  for (int iter = 0; iter < 3; ++iter) {
    auto cfg = shade_cfg(rng, vol, bp.w, bp.h);
    if (iter == 0) cfg.shade = false;
    if (iter == 1) cfg.mode = tvr::Mode::Mip;
    if (iter == 2) cfg.mode = tvr::Mode::Average;
    compare(run_rtl(cfg, bp, vol, 4, 0.3, 30 + iter), bp);
  }
}

TEST_CASE("tvr_shade: composite mode shades like first hit", "[rtl]") {
  std::mt19937 rng(4);
  const auto vol = sphere(16);
  const auto bp = scan_z(vol, 80);
  auto cfg = shade_cfg(rng, vol, bp.w, bp.h);
  cfg.mode = tvr::Mode::Composite;
  cfg.smooth_k = 3;
  check(cfg, bp, vol, 2, 0.2, 40);
}

TEST_CASE("tvr_shade: full-width base planes, every option, long latency", "[rtl][slow]") {
  std::mt19937 rng(5);
  const auto vol = sphere(48);
  for (int iter = 0; iter < 6; ++iter) {
    const auto bp = iter % 2 ? scan_z(vol, 100) : height_field(rng, 64, 40);
    auto cfg = shade_cfg(rng, vol, bp.w, bp.h);
    cfg.normals = std::array<tvr::NormalMethod, 4>{tvr::NormalMethod::PolygonSum, tvr::NormalMethod::PolygonMean,
                                                   tvr::NormalMethod::Gradient, tvr::NormalMethod::Sobel}[iter % 4];
    cfg.smooth_k = std::array<uint32_t, 3>{0, 3, 5}[iter % 3];
    check(cfg, bp, vol, 25, 0.3, 50 + iter);
  }
}
