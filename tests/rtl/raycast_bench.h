// Helpers of the ray-casting datapath benches (tvr_raycaster and its units): drive a verilated
// tvr_raycaster frame with a P-bank memory model and collect its base-plane image.
// Twin of rtl/tvr_raycaster.sv ports; uses backend_bench.h for cfg_t / bp_pixel_t packing.
#pragma once
#include <cstdint>
#include <functional>
#include <random>
#include <type_traits>

#include <verilated.h>

#include "backend_bench.h"
#include "tvr/base_plane.h"
#include "tvr/frame_config.h"
#include "tvr/volume.h"

namespace tvr_bench {

// lut_wr_t {we, sel[1:0], idx[9:0], data[31:0]}.
inline uint64_t lut_write(uint32_t sel, uint32_t idx, uint32_t data) {
  return (uint64_t(1) << 44) | (uint64_t(sel) << 42) | (uint64_t(idx) << 32) | data;
}

template <typename T>
const uint32_t* words_of(const T& v) {
  if constexpr (std::is_integral<T>::value) return reinterpret_cast<const uint32_t*>(&v);
  else return v.data();
}

struct RaycastRun {
  tvr::BasePlaneImage bp;
  uint64_t frame_cycles = 0, scan_cycles = 0, scan_requests = 0;   // scan: memory reads
  uint64_t samples = 0, leaps = 0, leap_steps = 0, bundles = 0, early_term = 0;
  bool timed_out = false;
};

// Runs scan + one frame on `dut` (a Vtvr_raycaster with Lanes = lanes, MemAddrW = 24; a
// HasLeap = 0 build answers the scan at once, without a memory read).
// max_latency 0: every response comes one cycle after its request; stall: probability a
// bank or the pixel sink is not ready in a cycle.
template <typename Dut>
RaycastRun run_raycaster(Dut& dut, const tvr::FrameConfig& cfg, const tvr::Volume& vol, int lanes,
                         int max_latency, double stall, uint32_t seed) {
  constexpr int kAddrW = 24;
  BankedMemory mem(vol, lanes, max_latency, stall, seed);
  std::mt19937 rng(seed ^ 0x5eed);
  RaycastRun run;
  uint64_t now = 0;
  auto tick = [&] {
    dut.clk_i = 1;
    dut.eval();
    dut.clk_i = 0;
    dut.eval();
    ++now;
  };
  // One cycle: inputs, settle, sample the handshakes, clock.
  auto cycle = [&](bool sink_ready) {
    dut.mc_req_ready_i = mem.ready_mask();
    uint64_t data = 0;
    dut.mc_rsp_valid_i = mem.respond(now, data);
    dut.mc_rsp_data_i = decltype(dut.mc_rsp_data_i)(data);
    dut.bp_ready_i = sink_ready;
    dut.eval();
    mem.request(dut.mc_req_valid_o, words_of(dut.mc_req_addr_o), kAddrW, now);
    if (dut.bp_valid_o && dut.bp_ready_i) run.bp.px.push_back(unpack_pixel(dut.bp_pixel_o));
    run.samples += dut.evt_samples_o;
    run.leaps += dut.evt_leap_o;
    if (dut.evt_leap_o) run.leap_steps += dut.evt_leap_steps_o;
    run.bundles += dut.evt_bundle_o;
    run.early_term += dut.evt_early_term_o;
    const bool done = dut.done_o, scan_done = dut.scan_done_o;
    tick();
    dut.scan_i = 0;
    dut.start_i = 0;
    dut.lut_wr_i = 0;
    return std::make_pair(done, scan_done);
  };

  dut.scan_i = 0;
  dut.start_i = 0;
  dut.lut_wr_i = 0;
  dut.mc_req_ready_i = 0;
  dut.mc_rsp_valid_i = 0;
  dut.vol_wr_valid_i = 0;  // the brick map comes from the scan here
  pack_cfg(dut.cfg_i, cfg);
  reset(dut, tick);
  for (uint32_t i = 0; i < tvr::kTfLutSize; ++i) {
    dut.lut_wr_i = lut_write(0, i, cfg.tf[i]);
    cycle(true);
  }
  const uint64_t limit = 200000 + 64ull * vol.size() * (1 + max_latency);
  dut.scan_i = 1;
  uint64_t t0 = now;
  while (!cycle(true).second) {
    if (now - t0 > limit) { run.timed_out = true; return run; }
  }
  run.scan_cycles = now - t0;
  run.scan_requests = mem.requests;
  dut.start_i = 1;
  t0 = now;
  std::bernoulli_distribution sink(1.0 - stall);
  while (!cycle(stall > 0 ? sink(rng) : true).first) {
    if (now - t0 > limit) { run.timed_out = true; return run; }
  }
  run.frame_cycles = now - t0;
  run.bp.w = int(cfg.bp_w);
  run.bp.h = int(cfg.bp_h);
  run.bp.px = image_order(cfg, run.bp.px);
  return run;
}

}  // namespace tvr_bench
