// rtl/board/tvr_brick_cache.sv under random requests against a plain memory: P banks ask for
// voxels of random bricks (mostly a current brick that moves, its neighbour, a brick of the
// same line, any brick), each held until taken; a model of tvr_sdram_ctrl's read side serves the fills (request back-pressure, a
// random latency, gaps between words) and checks each fill's address and length. Every
// response must be the voxel of the plain memory that the core's skewed layout puts at
// (bank, word), in request order per bank; now and then invalidate_i clears the lines.
// Then the cache (P = 4) filled through tvr_sdram_ctrl from the data-sheet SDRAM model
// (tb/sdram_model.h) holding the bricks: the same checks, no SDRAM fault, the fill time.
#include <catch2/catch.hpp>

#include <cstdio>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "Vbrick_cache_p2.h"
#include "Vbrick_cache_p4.h"
#include "Vbrick_cache_p8.h"
#include "Vbrick_sdram.h"
#include "board_sig.h"
#include "sdram_model.h"

using board_sig::get_bits;
using board_sig::set_bits;

namespace {

constexpr int kBrickW = 9;         // units_board_io.cmake: 512 bricks, 16 lines
constexpr int kBrickBytes = 512;   // 8^3
constexpr uint32_t kBase = 1000;   // fill_base_i, in bursts

struct CacheStats {
  uint64_t responses = 0, mismatches = 0, fills = 0, cycles = 0, bad_fill_requests = 0;
};

template <class M>
CacheStats run_cache(int lanes, uint32_t seed, int requests_per_bank) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<M>(ctx.get());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const int bricks = 1 << kBrickW;
  std::vector<uint8_t> plain(size_t(bricks) * kBrickBytes);
  for (auto& b : plain) b = uint8_t(rng());
  const int words = kBrickBytes / lanes;  // per bank and line
  const int wordw = 9 - __builtin_ctz(unsigned(lanes));

  // The voxel at (bank p, word w) of a brick: word = (x >> log2 P) + (8/P) y + (64/P) z,
  // bank = (x + y + z) mod P.
  auto voxel = [&](int brick, int p, int w) {
    const int per_row = 8 / lanes;
    const int z = w / (64 / lanes), y = (w / per_row) % 8, g = w % per_row;
    const int x = g * lanes + (((p - y - z) % lanes) + lanes) % lanes;
    return plain[size_t(brick) * kBrickBytes + size_t(x + 8 * y + 64 * z)];
  };
  // The lanes walk through bricks together (as rays of a bundle do): a current brick that
  // changes every 256 requests per bank; requests mostly from it, some from its neighbour, some from the
  // brick cur ^ 0x11 (the same line under the cache's XOR-folded 4-bit index: evictions under
  // the banks' feet), a few from anywhere.
  int cur = 0;
  uint64_t issued_all = 0;
  auto pick = [&]() {
    const double u = uni(rng);
    if (u < 0.9) return cur;
    if (u < 0.995) return cur ^ 1;
    if (u < 0.998) return cur ^ 0x11;
    return int(rng() % unsigned(bricks));
  };

  struct Bank {
    bool valid = false;
    int brick = 0, word = 0, issued = 0;
    std::deque<uint8_t> expected;
  };
  std::vector<Bank> bank(static_cast<size_t>(lanes));
  // The SDRAM side: one fill at a time.
  bool fill_busy = false;
  int fill_brick = 0, fill_word = 0;
  uint64_t fill_ready_at = 0;

  m->clk_i = 0;
  m->rst_ni = 0;
  m->invalidate_i = 0;
  m->fill_base_i = kBase;
  m->eval();
  m->clk_i = 1;
  m->eval();
  m->rst_ni = 1;

  CacheStats st;
  const uint64_t limit = uint64_t(requests_per_bank) * 400 + 100000;
  auto done = [&] {
    for (auto& b : bank)
      if (b.issued < requests_per_bank || b.valid || !b.expected.empty()) return false;
    return true;
  };
  uint64_t c = 0;
  for (; !done() && c < limit; ++c) {
    for (int p = 0; p < lanes; ++p) {
      Bank& b = bank[size_t(p)];
      if (!b.valid && b.issued < requests_per_bank && uni(rng) < 0.7) {
        b.valid = true;
        b.brick = pick();
        b.word = int(rng() % unsigned(words));
      }
      set_bits(m->req_valid_i, p, 1, b.valid);
      set_bits(m->req_brick_i, p * kBrickW, kBrickW, uint64_t(b.brick));
      set_bits(m->req_word_i, p * wordw, wordw, uint64_t(b.word));
    }
    m->invalidate_i = (rng() % 5000) == 0;
    m->sd_req_ready_i = !fill_busy && uni(rng) < 0.5;
    const bool word_out = fill_busy && c >= fill_ready_at && uni(rng) < 0.8;
    m->sd_rdata_valid_i = word_out;
    if (word_out) {
      const size_t at = size_t(fill_brick) * kBrickBytes + size_t(2 * fill_word);
      m->sd_rdata_i = uint16_t(plain[at] | (plain[at + 1] << 8));
    }
    m->clk_i = 0;
    m->eval();

    for (int p = 0; p < lanes; ++p) {
      Bank& b = bank[size_t(p)];
      if (get_bits(m->rsp_valid_o, p, 1)) {
        REQUIRE(!b.expected.empty());
        if (uint8_t(get_bits(m->rsp_data_o, p * 8, 8)) != b.expected.front()) ++st.mismatches;
        b.expected.pop_front();
        ++st.responses;
      }
      if (b.valid && get_bits(m->req_ready_o, p, 1)) {
        b.expected.push_back(voxel(b.brick, p, b.word));
        b.valid = false;
        ++b.issued;
        if (++issued_all % (256 * lanes) == 0) cur = int(rng() % unsigned(bricks));  // move on
      }
    }
    if (m->fill_o) ++st.fills;
    if (m->sd_req_valid_o && m->sd_req_ready_i) {
      const uint32_t addr = m->sd_req_addr_o;
      if (addr < kBase || (addr - kBase) % 32 != 0 || (addr - kBase) / 32 >= uint32_t(bricks) ||
          m->sd_req_len_o != 31)
        ++st.bad_fill_requests;
      fill_busy = true;
      fill_brick = int((addr - kBase) / 32) % bricks;
      fill_word = 0;
      fill_ready_at = c + 4 + rng() % 40;
    }
    if (word_out && ++fill_word == kBrickBytes / 2) fill_busy = false;
    m->clk_i = 1;
    m->eval();
  }
  st.cycles = c;
  CHECK(c < limit);
  return st;
}

}  // namespace

TEST_CASE("brick_cache: random requests of P = 2, 4, 8 banks equal the plain memory", "[rtl]") {
  struct Run { int lanes; CacheStats st; };
  std::vector<Run> runs = {{2, run_cache<Vbrick_cache_p2>(2, 11, 40000)},
                           {4, run_cache<Vbrick_cache_p4>(4, 12, 40000)},
                           {8, run_cache<Vbrick_cache_p8>(8, 13, 40000)}};
  for (const auto& r : runs) {
    INFO("P = " << r.lanes);
    CHECK(r.st.responses == uint64_t(r.lanes) * 40000);
    CHECK(r.st.mismatches == 0);
    CHECK(r.st.bad_fill_requests == 0);
    CHECK(r.st.fills > 100);
    std::printf("brick_cache P = %d: %llu responses, %llu fills (%.1f %% of requests), %.2f responses/cycle\n",
                r.lanes, (unsigned long long)r.st.responses, (unsigned long long)r.st.fills,
                100.0 * double(r.st.fills) / double(r.st.responses),
                double(r.st.responses) / double(r.st.cycles));
  }
}

TEST_CASE("brick_cache: filled through tvr_sdram_ctrl from the data-sheet SDRAM model", "[rtl]") {
  constexpr int kLanes = 4, kWordW = 7, kBricks = 1 << kBrickW;
  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<Vbrick_sdram>(ctx.get());
  tvr_tb::SdramTiming t;
  t.tck_ps = 10000;
  tvr_tb::SdramModel chip(t, 21);
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  // The bricks in the chip (through its back door) and in a plain memory: brick n at burst
  // kBase + 32 n, word i = bytes 2i, 2i + 1.
  std::vector<uint8_t> plain(size_t(kBricks) * kBrickBytes);
  for (auto& b : plain) b = uint8_t(rng());
  for (int n = 0; n < kBricks; ++n)
    for (int i = 0; i < kBrickBytes / 2; ++i) {
      const uint32_t w = (kBase + 32u * uint32_t(n)) * 8u + uint32_t(i);
      const size_t at = size_t(n) * kBrickBytes + size_t(2 * i);
      chip.at(int((w >> 9) & 3), int(w >> 11), int(w & 511)) = uint16_t(plain[at] | (plain[at + 1] << 8));
    }
  auto voxel = [&](int brick, int p, int w) {
    const int z = w / 16, y = (w / 2) % 8, x = (w % 2) * kLanes + (((p - y - z) % kLanes) + kLanes) % kLanes;
    return plain[size_t(brick) * kBrickBytes + size_t(x + 8 * y + 64 * z)];
  };

  m->clk_i = 0;
  m->rst_ni = 0;
  m->fill_base_i = kBase;
  m->eval();
  m->clk_i = 1;
  m->eval();
  m->rst_ni = 1;

  struct Bank { bool valid = false; int brick = 0, word = 0, issued = 0; std::deque<uint8_t> expected; };
  std::vector<Bank> bank(static_cast<size_t>(kLanes));
  const int per_bank = 20000;
  int cur = 0;
  uint64_t issued_all = 0, fills = 0, responses = 0, mismatches = 0, c = 0, first_req = 0;
  auto done = [&] {
    for (auto& b : bank) if (b.issued < per_bank || b.valid || !b.expected.empty()) return false;
    return true;
  };
  const uint64_t limit = 3000000;
  for (; !done() && c < limit; ++c) {
    const bool run = m->init_done_o;
    if (run && first_req == 0) first_req = c;
    for (int p = 0; p < kLanes; ++p) {
      Bank& b = bank[size_t(p)];
      if (run && !b.valid && b.issued < per_bank && uni(rng) < 0.7) {
        b.valid = true;
        const double u = uni(rng);
        b.brick = u < 0.9 ? cur : u < 0.995 ? (cur ^ 1) : u < 0.998 ? (cur ^ 0x11) : int(rng() % kBricks);
        b.word = int(rng() % 128u);
      }
      set_bits(m->req_valid_i, p, 1, b.valid);
      set_bits(m->req_brick_i, p * kBrickW, kBrickW, uint64_t(b.brick));
      set_bits(m->req_word_i, p * kWordW, kWordW, uint64_t(b.word));
    }
    m->sdram_dq_i = chip.dq_for_edge(chip.edge());
    m->clk_i = 0;
    m->eval();
    chip.tick(tvr_tb::sdram_pins_of(*m));
    for (int p = 0; p < kLanes; ++p) {
      Bank& b = bank[size_t(p)];
      if (get_bits(m->rsp_valid_o, p, 1)) {
        REQUIRE(!b.expected.empty());
        if (uint8_t(get_bits(m->rsp_data_o, p * 8, 8)) != b.expected.front()) ++mismatches;
        b.expected.pop_front();
        ++responses;
      }
      if (b.valid && get_bits(m->req_ready_o, p, 1)) {
        b.expected.push_back(voxel(b.brick, p, b.word));
        b.valid = false;
        ++b.issued;
        if (++issued_all % (256 * kLanes) == 0) cur = int(rng() % kBricks);
      }
    }
    if (m->fill_o) ++fills;
    m->clk_i = 1;
    m->eval();
  }
  INFO(chip.first_fault());
  CHECK(chip.faults().empty());
  CHECK(c < limit);
  CHECK(responses == uint64_t(kLanes) * per_bank);
  CHECK(mismatches == 0);
  CHECK(fills > 100);
  std::printf("brick_cache P = 4 through tvr_sdram_ctrl (100 MHz): %llu responses, %llu fills, "
              "%.0f cycles of the run per fill, %.2f responses/cycle\n",
              (unsigned long long)responses, (unsigned long long)fills,
              double(c - first_req) / double(fills), double(responses) / double(c - first_req));
}
