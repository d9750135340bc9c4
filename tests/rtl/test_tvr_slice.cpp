// Bench of rtl/tvr_slice.sv against tvr::slice_image (ref/src/model/slice.cpp): random volumes, random
// oblique planes (partly outside the volume), nearest and trilinear, a P-bank memory model with
// random latency and ready, random back-pressure on the pixel stream; pixel-exact.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>

#include "Vtvr_slice.h"
#include "backend_bench.h"
#include "tvr/slice.h"

namespace {

constexpr int kLanes = 4, kAddrW = 24, kMaxOutstanding = 8;  // the verilated build's parameters

tvr::FrameConfig slice_cfg(std::mt19937& rng, const tvr::Volume& vol, int w, int h, bool trilinear) {
  std::uniform_real_distribution<double> U(-1, 1);
  tvr::FrameConfig cfg;
  cfg.op = tvr::Op::Slice;
  cfg.dims = {uint32_t(vol.nx()), uint32_t(vol.ny()), uint32_t(vol.nz())};
  cfg.lanes = kLanes;
  cfg.stride_y = (vol.nx() + kLanes - 1) / kLanes;
  cfg.stride_z = cfg.stride_y * vol.ny();
  cfg.out_w = w;
  cfg.out_h = h;
  cfg.trilinear = trilinear;
  auto q = [](double v) { return int32_t(std::lround(v * 65536)); };
  // Two random in-plane steps of length 0.3 .. 1.5 voxels, centred on the volume (+- a margin).
  for (int a = 0; a < 3; ++a) {
    cfg.slice_s[a] = q(U(rng) * 1.2);
    cfg.slice_t[a] = q(U(rng) * 1.2);
  }
  for (int a = 0; a < 3; ++a) {
    const double centre = (vol.dims[a] - 1) / 2.0 + U(rng) * 2;
    cfg.slice_o[a] = q(centre) - cfg.slice_s[a] * (w / 2) - cfg.slice_t[a] * (h / 2);
  }
  return cfg;
}

struct SliceRun {
  tvr::Image img;
  uint64_t cycles = 0;
};

SliceRun run_rtl(const tvr::FrameConfig& cfg, const tvr::Volume& vol, int latency, double stall, uint32_t seed) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto dut = std::make_unique<Vtvr_slice>(ctx.get());
  tvr_bench::BankedMemory mem(vol, kLanes, latency, stall, seed);
  std::mt19937 rng(seed * 7 + 1);
  std::uniform_real_distribution<double> U(0, 1);
  tvr_bench::pack_cfg(dut->cfg_i, cfg);
  dut->start_i = 0;
  dut->px_ready_i = 0;
  dut->mc_req_ready_i = 0;
  dut->mc_rsp_valid_i = 0;
  auto tick = [&] { dut->clk_i = 1; dut->eval(); dut->clk_i = 0; dut->eval(); };
  tvr_bench::reset(*dut, tick);
  dut->start_i = 1;
  tick();
  dut->start_i = 0;

  SliceRun run;
  run.img.w = int(cfg.out_w);
  run.img.h = int(cfg.out_h);
  const size_t n_out = size_t(cfg.out_w) * cfg.out_h;
  bool done = false;
  for (uint64_t cyc = 1; cyc < 40 * n_out * (latency + 2) + 1000 && !done; ++cyc) {
    uint64_t data;
    dut->mc_rsp_valid_i = mem.respond(cyc, data);
    dut->mc_rsp_data_i = uint32_t(data);
    dut->mc_req_ready_i = mem.ready_mask();
    dut->px_ready_i = U(rng) >= stall;
    dut->eval();
    mem.request(dut->mc_req_valid_o, dut->mc_req_addr_o.data(), kAddrW, cyc);
    if (dut->px_valid_o && dut->px_ready_i) {
      const size_t idx = run.img.rgba.size();
      REQUIRE(idx < n_out);
      run.img.rgba.push_back(uint32_t(dut->px_data_o));
      run.img.depth.push_back(uint16_t(dut->px_data_o >> 32));
      REQUIRE(bool(dut->px_sof_o) == (idx == 0));
      REQUIRE(bool(dut->px_eol_o) == (idx % cfg.out_w == cfg.out_w - 1));
    }
    if (dut->done_o) {
      REQUIRE(run.img.rgba.size() == n_out);
      done = true;
    }
    tick();
    ++run.cycles;
  }
  REQUIRE(done);
  return run;
}

void compare(const tvr::Image& rtl, const tvr::Image& ref) {
  REQUIRE(rtl.rgba.size() == ref.rgba.size());
  for (size_t i = 0; i < ref.rgba.size(); ++i) {
    INFO("slice pixel x=" << i % ref.w << " y=" << i / ref.w);
    REQUIRE(rtl.rgba[i] == ref.rgba[i]);
    REQUIRE(rtl.depth[i] == ref.depth[i]);
  }
}

}  // namespace

TEST_CASE("tvr_slice: nearest and trilinear equal the reference", "[rtl]") {
  std::mt19937 rng(3);
  for (int iter = 0; iter < 12; ++iter) {
    const auto vol = tvr_bench::random_volume(rng, 1 + rng() % 24, 1 + rng() % 24, 1 + rng() % 24);
    const bool trilinear = iter % 2;
    const auto cfg = slice_cfg(rng, vol, 1 + rng() % 32, 1 + rng() % 32, trilinear);
    INFO("iteration " << iter << " volume " << vol.nx() << "x" << vol.ny() << "x" << vol.nz()
                      << " trilinear " << trilinear);
    const int latency = iter < 4 ? 0 : 1 + iter * 3;
    const double stall = iter < 4 ? 0.0 : 0.3;
    const auto rtl = run_rtl(cfg, vol, latency, stall, 50 + iter);
    compare(rtl.img, tvr::slice_image(cfg, vol));
    if (iter < 2) {  // latency 1, no stalls: one tap per cycle, plus the pipeline
      const double taps = trilinear ? 8 : 1;
      CHECK(double(rtl.cycles) <= taps * cfg.out_w * cfg.out_h * 1.3 + 16);
    }
  }
}

TEST_CASE("tvr_slice: axis-aligned nearest slice is the raw volume slice", "[rtl]") {
  std::mt19937 rng(8);
  const auto vol = tvr_bench::random_volume(rng, 13, 10, 7);
  tvr::FrameConfig cfg = slice_cfg(rng, vol, 13, 10, false);
  cfg.slice_s = {65536, 0, 0};
  cfg.slice_t = {0, 65536, 0};
  cfg.slice_o = {0, 0, 3 * 65536};
  const auto rtl = run_rtl(cfg, vol, 5, 0.2, 4);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 13; ++x) REQUIRE(rtl.img.rgba[size_t(y) * 13 + x] == tvr::gray_rgba(vol.at(x, y, 3)));
}

TEST_CASE("tvr_slice: large oblique slices with long memory latency", "[rtl][slow]") {
  std::mt19937 rng(21);
  for (int iter = 0; iter < 4; ++iter) {
    const auto vol = tvr_bench::random_volume(rng, 64, 48, 40);
    const auto cfg = slice_cfg(rng, vol, 128, 96, iter % 2);
    compare(run_rtl(cfg, vol, 30, 0.3, iter).img, tvr::slice_image(cfg, vol));
  }
}
