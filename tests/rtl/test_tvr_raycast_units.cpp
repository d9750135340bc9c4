// Unit benches of the ray-casting datapath: tvr_fifo, tvr_fifo_ram and tvr_skid (against a
// queue model), tvr_template_gen (its RAM writes against tvr::TemplateGen) and tvr_ray_dispatch (its bundles
// against tvr::RayDispatch), transaction by transaction.
#include <catch2/catch.hpp>

#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "Vtvr_fifo.h"
#include "Vtvr_fifo_ram.h"
#include "Vtvr_fifo_ram_d2.h"
#include "Vtvr_ray_dispatch.h"
#include "Vtvr_skid.h"
#include "Vtvr_template_gen.h"
#include "raycast_bench.h"
#include "tvr/ray_dispatch.h"
#include "tvr/template_gen.h"
#include "tvr/view.h"

namespace {

template <typename Dut>
auto ticker(Dut& dut) {
  return [&dut] {
    dut.clk_i = 1;
    dut.eval();
    dut.clk_i = 0;
    dut.eval();
  };
}

// Random traffic through a valid/ready cell; checks order, no loss, no duplicate. Phases:
// mixed traffic, a consumer that rarely takes (the cell fills), both sides every cycle (a FIFO
// must then pass one entry per cycle: no bubble while it holds entries), a draining consumer.
template <bool kFifo, typename Dut>
void queue_traffic(Dut& dut, unsigned capacity_hint) {
  std::mt19937 rng(7);
  auto tick = ticker(dut);
  dut.in_valid_i = 0;
  dut.out_ready_i = 0;
  tvr_bench::reset(dut, tick);
  std::deque<uint32_t> model;
  uint32_t next = 1, received = 0;
  for (int cyc = 0; cyc < 8000; ++cyc) {
    const int phase = cyc / 2000;
    const bool push = phase == 2 || (phase == 3 ? rng() % 2 == 0 : rng() % 3 != 0);
    const bool pop = phase == 1 ? rng() % 8 == 0 : phase == 2 || rng() % 4 != 0;
    dut.in_valid_i = push;
    dut.in_data_i = next & 0xFFFF;
    dut.out_ready_i = pop;
    dut.eval();
    if constexpr (kFifo) {
      REQUIRE(dut.count_o == model.size());
      REQUIRE(bool(dut.full_o) == (model.size() == capacity_hint));
      REQUIRE(bool(dut.empty_o) == model.empty());
      if (phase == 2 && cyc % 2000 > 4) REQUIRE((dut.out_valid_o || model.empty()));
    }
    if (dut.out_valid_o && pop) {
      REQUIRE_FALSE(model.empty());
      REQUIRE(dut.out_data_o == model.front());
      model.pop_front();
      ++received;
    }
    if (push && dut.in_ready_o) {
      model.push_back(next & 0xFFFF);
      ++next;
    }
    tick();
  }
  CHECK(received > 1000);
}

// tvr_fifo_ram against a std::deque under random push and pop: in windows of 64 cycles the push
// and pop probabilities are drawn from {0, 1/16, 1/2, 15/16, 1}, so the FIFO runs full and
// empty again and again and passes through every fill level in between. Every cycle checks
// count, full, empty, valid and the head entry (not only when it is taken), so the cycle after
// a push into an empty FIFO shows that entry and a FIFO holding entries never shows a bubble.
template <typename Dut>
void fifo_ram_random(Dut& dut, unsigned depth, uint32_t seed) {
  std::mt19937 rng(seed);
  auto tick = ticker(dut);
  dut.in_valid_i = 0;
  dut.out_ready_i = 0;
  tvr_bench::reset(dut, tick);
  std::deque<uint32_t> model;
  const unsigned odds[5] = {0, 1, 8, 15, 16};   // in 16ths
  unsigned push_odds = 8, pop_odds = 8, full_cycles = 0, empty_cycles = 0;
  unsigned full_push_pop = 0, pops = 0, clears = 0;
  dut.clear_i = 0;
  for (int cyc = 0; cyc < 40000; ++cyc) {
    if (cyc % 64 == 0) {
      push_odds = odds[rng() % 5];
      pop_odds = odds[rng() % 5];
    }
    const bool push = rng() % 16 < push_odds, pop = rng() % 16 < pop_odds, clear = rng() % 512 == 0;
    const uint32_t data = rng() & 0xFFFF;
    dut.clear_i = clear;
    dut.in_valid_i = push;
    dut.in_data_i = data;
    dut.out_ready_i = pop;
    dut.eval();
    REQUIRE(dut.count_o == model.size());
    REQUIRE(bool(dut.full_o) == (model.size() == depth));
    REQUIRE(bool(dut.in_ready_o) == (model.size() < depth));
    REQUIRE(bool(dut.empty_o) == model.empty());
    REQUIRE(bool(dut.out_valid_o) == !model.empty());
    if (!model.empty()) REQUIRE(dut.out_data_o == model.front());
    full_cycles += model.size() == depth;
    empty_cycles += model.empty();
    full_push_pop += model.size() == depth && push && pop;
    if (clear) {   // emptied; this cycle's push and pop are not taken
      clears += !model.empty();
      model.clear();
      tick();
      continue;
    }
    if (pop && !model.empty()) {
      model.pop_front();
      ++pops;
    }
    if (push && dut.in_ready_o) model.push_back(data);
    tick();
  }
  CHECK(clears > 20);
  CHECK(full_cycles > 1000);
  CHECK(empty_cycles > 1000);
  CHECK(full_push_pop > 50);   // a push while full is refused even when a pop frees a slot
  CHECK(pops > 10000);
}

// The RAM writes of tvr_template_gen for one configuration.
struct TemplateWrites {
  std::vector<int> tpl_a, tpl_b;
  tvr::CrossTable cross_a{}, cross_b{};
  std::vector<int> cross_a_writes, cross_b_writes;  // writes per entry
  uint64_t cycles = 0;
};

int sext10(uint32_t v) { return (v & 0x200) ? int(v) - 1024 : int(v); }

TemplateWrites run_template_gen(const tvr::FrameConfig& cfg) {
  auto dut = std::make_unique<Vtvr_template_gen>();
  auto tick = ticker(*dut);
  tvr_bench::pack_cfg(dut->cfg_i, cfg);
  dut->start_i = 0;
  tvr_bench::reset(*dut, tick);
  TemplateWrites w;
  const int nk = int(cfg.dims[cfg.k_axis]);
  w.tpl_a.assign(size_t(nk), 9999);
  w.tpl_b.assign(size_t(nk), 9999);
  w.cross_a_writes.assign(tvr::kCrossSize, 0);
  w.cross_b_writes.assign(tvr::kCrossSize, 0);
  dut->start_i = 1;
  tick();
  dut->start_i = 0;
  for (int cyc = 0; cyc < 2000 && !dut->done_o; ++cyc) {
    dut->eval();
    if (dut->tpl_we_o) {
      REQUIRE(dut->tpl_addr_o < uint32_t(nk));
      w.tpl_a[dut->tpl_addr_o] = sext10(dut->tpl_a_o);
      w.tpl_b[dut->tpl_addr_o] = sext10(dut->tpl_b_o);
    }
    if (dut->cross_a_we_o) {
      w.cross_a[dut->cross_a_addr_o] = uint16_t(dut->cross_data_o);
      ++w.cross_a_writes[dut->cross_a_addr_o];
    }
    if (dut->cross_b_we_o) {
      w.cross_b[dut->cross_b_addr_o] = uint16_t(dut->cross_data_o);
      ++w.cross_b_writes[dut->cross_b_addr_o];
    }
    tick();
    ++w.cycles;
  }
  REQUIRE(dut->done_o);
  dut->final();
  return w;
}

tvr::FrameConfig view_config(const tvr::Volume& vol, double az, double el, uint32_t lanes,
                             tvr::TemplateMethod method) {
  tvr::View view;
  tvr::view_from_angles(az, el, view);
  view.viewport_w = view.viewport_h = 32;
  tvr::RenderOptions opt;
  opt.lanes = lanes;
  opt.template_method = method;
  return tvr::make_frame_config(vol, view, opt);
}

}  // namespace

TEST_CASE("fifo: order, count, full and empty under random traffic", "[rtl]") {
  auto dut = std::make_unique<Vtvr_fifo>();
  queue_traffic<true>(*dut, 5);
  dut->final();
}

TEST_CASE("fifo_ram: order, count, full and empty under random traffic, no bubble", "[rtl]") {
  auto dut = std::make_unique<Vtvr_fifo_ram>();
  dut->clear_i = 0;
  queue_traffic<true>(*dut, 37);
  dut->final();
}

TEST_CASE("fifo_ram: random push and pop through full and empty against a deque model", "[rtl]") {
  for (uint32_t seed : {1u, 2u, 3u}) {
    auto dut = std::make_unique<Vtvr_fifo_ram>();
    fifo_ram_random(*dut, 37, seed);
    dut->final();
    auto dut2 = std::make_unique<Vtvr_fifo_ram_d2>();
    fifo_ram_random(*dut2, 2, seed);
    dut2->final();
  }
}

TEST_CASE("skid: order and no loss under random traffic", "[rtl]") {
  auto dut = std::make_unique<Vtvr_skid>();
  queue_traffic<false>(*dut, 2);
  dut->final();
}

TEST_CASE("template_gen: templates and crossing tables equal the reference", "[rtl]") {
  const tvr::Volume vol = tvr::make_phantom("box:40");
  for (auto method : {tvr::TemplateMethod::Calculus, tvr::TemplateMethod::Projections})
    for (double az : {0.0, 17.0, -63.0, 100.0, 215.0})
      for (double el : {0.0, 33.0, -71.0}) {
        const tvr::FrameConfig cfg = view_config(vol, az, el, 4, method);
        const tvr::TemplateGen ref(cfg);
        const TemplateWrites w = run_template_gen(cfg);
        INFO("az " << az << " el " << el << " method " << int(method));
        CHECK(w.tpl_a == ref.tpl_a());
        CHECK(w.tpl_b == ref.tpl_b());
        CHECK(w.cross_a == ref.cross_a());
        CHECK(w.cross_b == ref.cross_b());
        for (int t = 0; t < tvr::kCrossSize; ++t) {
          CHECK(w.cross_a_writes[size_t(t)] == 1);
          CHECK(w.cross_b_writes[size_t(t)] == 1);
        }
        CHECK(w.cycles <= uint64_t(ref.nk()) + 258);
      }
}

TEST_CASE("ray_dispatch: bundles in raster order (bottom-up when M11 < 0) equal the reference", "[rtl]") {
  std::mt19937 rng(3);
  for (uint32_t w : {1u, 3u, 4u, 5u, 17u})
    for (uint32_t h : {1u, 2u, 7u})
      for (bool up : {false, true}) {
      tvr::FrameConfig cfg;
      cfg.lanes = 4;
      cfg.bp_w = w;
      cfg.bp_h = h;
      if (up) cfg.warp_m[3] = -65536;  // rows bottom-up
      cfg.i0 = -int32_t(rng() % 300);
      cfg.j0 = int32_t(rng() % 200) - 100;
      tvr::RayDispatch ref(cfg);
      auto dut = std::make_unique<Vtvr_ray_dispatch>();
      auto tick = ticker(*dut);
      tvr_bench::pack_cfg(dut->cfg_i, cfg);
      dut->start_i = 0;
      dut->out_ready_i = 0;
      tvr_bench::reset(*dut, tick);
      dut->start_i = 1;
      tick();
      dut->start_i = 0;
      tvr::Bundle b;
      uint32_t n = 0, total = ref.bundles();
      for (int cyc = 0; cyc < 10000 && n < total + 1; ++cyc) {
        dut->out_ready_i = rng() % 3 != 0;
        dut->eval();
        if (dut->out_valid_o && dut->out_ready_i) {
          REQUIRE(ref.next(b));
          const int32_t i_lo = (dut->out_i_lo_o & 0x800) ? int32_t(dut->out_i_lo_o) - 4096 : int32_t(dut->out_i_lo_o);
          const int32_t j = (dut->out_j_o & 0x800) ? int32_t(dut->out_j_o) - 4096 : int32_t(dut->out_j_o);
          CHECK(i_lo == b.i_lo);
          CHECK(j == b.j);
          CHECK(dut->out_alive_o == (1u << b.live) - 1);
          CHECK(bool(dut->out_last_o) == (n + 1 == total));
          ++n;
        }
        tick();
      }
      CHECK(n == total);
      CHECK_FALSE(ref.next(b));
      dut->final();
    }
}
