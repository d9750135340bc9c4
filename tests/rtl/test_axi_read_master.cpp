// Bench of rtl/board/tvr_axi_read_master.sv against an AXI4 memory model with random AR
// back-pressure, random burst latency and gaps between R beats, and a core-side model that
// issues random banked requests (valid held until ready, at most 8 in flight per bank).
// Every response must be the byte of the layout base + word * P + bank, in order per bank.
#include <catch2/catch.hpp>

#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "board_sig.h"
#include "Vaxi_p1_d32_b1.h"
#include "Vaxi_p4_d64_b4.h"
#include "Vaxi_p8_d128_b2.h"

using board_sig::get_bits;
using board_sig::set_bits;

namespace {

constexpr int kMemAddrW = 16;  // the benches' per-bank address width (units_board.cmake)
constexpr uint32_t kMemBytes = 1u << 20;

struct Burst {
  uint32_t addr;
  int beats;
  uint64_t ready_at;  // cycle its first beat may go out
};

struct Stats {
  uint64_t responses = 0, bursts = 0, cycles = 0;
};

// Runs `requests_per_bank` random requests per bank through model M.
template <class M>
Stats run_axi_bench(int lanes, int data_bytes, int burst_len, uint32_t base, uint32_t seed,
                    int requests_per_bank, int max_latency, double ar_stall, double r_gap,
                    int words_per_bank) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<M>(ctx.get());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);

  std::vector<uint8_t> mem(kMemBytes);
  for (auto& b : mem) b = uint8_t(rng());

  auto expect_byte = [&](int bank, uint32_t word) { return mem[base + word * lanes + bank]; };

  struct Bank {
    bool valid = false;
    uint32_t addr = 0;
    int issued = 0;
    std::deque<uint8_t> expected;  // in request order
    uint32_t walk = 0;             // walk position, for locality
  };
  std::vector<Bank> banks(lanes);
  std::deque<Burst> ar_queue;  // accepted bursts, in order (ID 0)
  int beat_in_burst = 0;
  const uint64_t line_bytes = uint64_t(data_bytes) * burst_len;

  m->rst_ni = 0;
  m->clk_i = 0;
  m->base_addr_i = base;
  m->invalidate_i = 0;
  m->eval();
  m->clk_i = 1;
  m->eval();
  m->rst_ni = 1;

  Stats st;
  const uint64_t limit = uint64_t(requests_per_bank) * lanes * (max_latency + 40) * 4 + 10000;
  uint64_t cycle = 0;
  auto all_done = [&] {
    for (auto& b : banks)
      if (b.issued < requests_per_bank || b.valid || !b.expected.empty()) return false;
    return true;
  };
  while (!all_done()) {
    REQUIRE(cycle < limit);
    // Core side: new requests, held until taken.
    for (int p = 0; p < lanes; ++p) {
      Bank& b = banks[p];
      if (!b.valid && b.issued < requests_per_bank && b.expected.size() < 8 && uni(rng) < 0.7) {
        // Mostly sequential walks with jumps, so lines are both hit and missed.
        if (uni(rng) < 0.2) b.walk = rng() % words_per_bank;
        else b.walk = (b.walk + (rng() % 3)) % words_per_bank;
        b.valid = true;
        b.addr = b.walk;
      }
      set_bits(m->mem_req_valid_i, p, 1, b.valid);
      set_bits(m->mem_req_addr_i, p * kMemAddrW, kMemAddrW, b.addr);
    }
    // AXI slave: AR back-pressure, R beats after a latency with random gaps.
    m->m_axi_arready = uni(rng) >= ar_stall;
    bool r_out = false;
    if (!ar_queue.empty() && ar_queue.front().ready_at <= cycle && uni(rng) >= r_gap) {
      const Burst& bu = ar_queue.front();
      r_out = true;
      for (int i = 0; i < data_bytes; ++i)
        set_bits(m->m_axi_rdata, i * 8, 8, mem[bu.addr + beat_in_burst * data_bytes + i]);
      m->m_axi_rlast = beat_in_burst == bu.beats - 1;
      m->m_axi_rresp = 0;
      m->m_axi_rid = 0;
    }
    m->m_axi_rvalid = r_out;

    m->clk_i = 0;
    m->eval();

    // Observe handshakes before the edge.
    REQUIRE(m->m_axi_rready == 1);
    for (int p = 0; p < lanes; ++p) {
      if (get_bits(m->mem_rsp_valid_o, p, 1)) {
        REQUIRE_FALSE(banks[p].expected.empty());
        const uint8_t got = uint8_t(get_bits(m->mem_rsp_data_o, p * 8, 8));
        INFO("bank " << p << " response " << st.responses);
        REQUIRE(int(got) == int(banks[p].expected.front()));
        banks[p].expected.pop_front();
        ++st.responses;
      }
      if (banks[p].valid && get_bits(m->mem_req_ready_o, p, 1)) {
        banks[p].expected.push_back(expect_byte(p, banks[p].addr));
        banks[p].valid = false;
        ++banks[p].issued;
      }
    }
    if (m->m_axi_arvalid && m->m_axi_arready) {
      REQUIRE(m->m_axi_arid == 0);
      REQUIRE(m->m_axi_arburst == 1);
      REQUIRE(int(m->m_axi_arlen) == burst_len - 1);
      REQUIRE((1 << m->m_axi_arsize) == data_bytes);
      REQUIRE(m->m_axi_araddr % line_bytes == 0);
      REQUIRE(m->m_axi_araddr + line_bytes <= kMemBytes);
      const uint64_t lat = 1 + rng() % max_latency;
      ar_queue.push_back({uint32_t(m->m_axi_araddr), burst_len, cycle + lat});
      ++st.bursts;
    }
    if (r_out) {
      if (++beat_in_burst == ar_queue.front().beats) {
        beat_in_burst = 0;
        ar_queue.pop_front();
      }
    }
    m->clk_i = 1;
    m->eval();
    ++cycle;
  }
  REQUIRE(m->error_o == 0);
  st.cycles = cycle;
  m->final();
  return st;
}

}  // namespace

TEST_CASE("axi_read_master: P=4, 64-bit, bursts of 4, random latency and back-pressure", "[rtl]") {
  for (uint32_t seed : {1u, 2u, 3u}) {
    Stats st = run_axi_bench<Vaxi_p4_d64_b4>(4, 8, 4, 0x4000, seed, 600, 30, 0.3, 0.3, 4096);
    CHECK(st.responses == 4u * 600u);
    CHECK(st.bursts < st.responses);  // lines are reused
  }
}

TEST_CASE("axi_read_master: P=1, 32-bit, single-beat bursts, long latency", "[rtl]") {
  Stats st = run_axi_bench<Vaxi_p1_d32_b1>(1, 4, 1, 0x100, 7, 1500, 120, 0.5, 0.5, 50000);
  CHECK(st.responses == 1500u);
}

TEST_CASE("axi_read_master: P=8, 128-bit, bursts of 2, no stalls", "[rtl]") {
  Stats st = run_axi_bench<Vaxi_p8_d128_b2>(8, 16, 2, 0x0, 11, 400, 1, 0.0, 0.0, 1024);
  CHECK(st.responses == 8u * 400u);
}

TEST_CASE("axi_read_master: P=4, 64-bit, memory that always stalls half the time", "[rtl]") {
  Stats st = run_axi_bench<Vaxi_p4_d64_b4>(4, 8, 4, 0x8000, 99, 800, 60, 0.5, 0.5, 8192);
  CHECK(st.responses == 4u * 800u);
}
