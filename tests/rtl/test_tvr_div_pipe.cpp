// Bench of tvr_div_pipe (rtl/tvr_div_pipe.sv), the average mode's pipelined divider: every
// quotient against C++ integer division (den 0 -> 0), order and tags under random
// valid/ready stalls, and one division per cycle. Built at 4 bits per stage (as in
// tvr_compositor) and at 3 (an uneven last stage).
#include <catch2/catch.hpp>

#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "Vtvr_div_pipe.h"
#include "Vtvr_div_pipe_s3.h"

namespace {

struct Division {
  uint32_t num, den;
};

uint32_t expected_quotient(const Division& d) { return d.den == 0 ? 0 : d.num / d.den; }

// Feeds `divs` in order (valid with probability p_valid, ready with probability p_ready);
// checks every result, its tag and the order. Returns the cycles taken.
template <typename Dut>
uint64_t run_divisions(const std::vector<Division>& divs, double p_valid, double p_ready,
                       uint32_t seed) {
  auto dut = std::make_unique<Dut>();
  std::mt19937 rng(seed);
  std::bernoulli_distribution want_valid(p_valid), want_ready(p_ready);
  auto tick = [&] {
    dut->clk_i = 1;
    dut->eval();
    dut->clk_i = 0;
    dut->eval();
  };
  dut->in_valid_i = 0;
  dut->out_ready_i = 0;
  dut->clk_i = 0;
  dut->rst_ni = 0;
  dut->eval();
  tick();
  dut->rst_ni = 1;
  tick();

  std::deque<size_t> in_flight;
  size_t sent = 0, received = 0;
  uint64_t cycles = 0, mismatches = 0;
  const uint64_t limit = 64 + 4 * divs.size() / (p_valid * p_ready);
  while (received < divs.size() && cycles < limit) {
    const bool valid = sent < divs.size() && want_valid(rng);
    const bool ready = want_ready(rng);
    dut->in_valid_i = valid;
    if (valid) {
      dut->num_i = divs[sent].num;
      dut->den_i = divs[sent].den;
      dut->tag_i = uint32_t(sent);
    }
    dut->out_ready_i = ready;
    dut->eval();
    if (dut->out_valid_o && ready) {
      REQUIRE_FALSE(in_flight.empty());
      const size_t i = in_flight.front();
      in_flight.pop_front();
      REQUIRE(dut->tag_o == uint32_t(i));
      if (dut->quot_o != expected_quotient(divs[i])) {
        if (++mismatches <= 5) {
          INFO("num " << divs[i].num << " den " << divs[i].den << " quotient " << dut->quot_o);
          CHECK(dut->quot_o == expected_quotient(divs[i]));
        }
      }
      ++received;
    }
    if (valid && dut->in_ready_o) in_flight.push_back(sent++);
    tick();
    ++cycles;
  }
  REQUIRE(received == divs.size());
  REQUIRE(mismatches == 0);
  dut->final();
  return cycles;
}

// The compositor's divisions: num = sum*256 + count/2, den = count, sum <= 255*count.
Division mean_division(uint32_t sum, uint32_t count) { return {sum * 256 + count / 2, count}; }

// Every count 0..256; for each, the extreme sums, sums near multiples of the count and
// random ones; every sum for counts up to 4.
std::vector<Division> compositor_spread(uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Division> v;
  for (uint32_t count = 0; count <= 256; ++count) {
    const uint32_t max_sum = 255 * count;
    if (count <= 4) {
      for (uint32_t sum = 0; sum <= max_sum; ++sum) v.push_back(mean_division(sum, count));
      continue;
    }
    for (uint32_t sum : {0u, 1u, 2u, max_sum - 1, max_sum}) v.push_back(mean_division(sum, count));
    for (uint32_t k = 1; k < 255; k += 17) {
      v.push_back(mean_division(k * count - 1, count));
      v.push_back(mean_division(k * count, count));
    }
    std::uniform_int_distribution<uint32_t> any_sum(0, max_sum);
    for (int r = 0; r < 32; ++r) v.push_back(mean_division(any_sum(rng), count));
  }
  return v;
}

// Any 9-bit den and num < den * 2^16 (the divider's precondition), edges and random; den 0
// with any 24-bit num.
std::vector<Division> general_spread(uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Division> v;
  std::uniform_int_distribution<uint32_t> any24(0, (1u << 24) - 1);
  for (int r = 0; r < 16; ++r) v.push_back({any24(rng), 0});
  for (uint32_t den = 1; den < 512; ++den) {
    const uint32_t top = std::min<uint32_t>(den * 65536u, 1u << 24) - 1;
    for (uint32_t num : {0u, 1u, den - 1, den, den + 1, top - 1, top}) v.push_back({num, den});
    std::uniform_int_distribution<uint32_t> any_num(0, top);
    for (int r = 0; r < 24; ++r) v.push_back({any_num(rng), den});
  }
  return v;
}

}  // namespace

TEST_CASE("div_pipe: the compositor's means equal integer division under stalls", "[rtl]") {
  const auto divs = compositor_spread(3);
  run_divisions<Vtvr_div_pipe>(divs, 0.7, 0.6, 11);
  run_divisions<Vtvr_div_pipe_s3>(divs, 0.7, 0.6, 12);
}

TEST_CASE("div_pipe: any 9-bit divisor with a 16-bit quotient equals integer division", "[rtl]") {
  const auto divs = general_spread(5);
  run_divisions<Vtvr_div_pipe>(divs, 0.8, 0.5, 13);
  run_divisions<Vtvr_div_pipe_s3>(divs, 0.5, 0.9, 14);
}

TEST_CASE("div_pipe: one division per cycle, latency one cycle per stage", "[rtl]") {
  const auto divs = general_spread(7);
  // Stages: ceil(16 / 4) = 4 and ceil(16 / 3) = 6; plus the reset-free first cycle.
  CHECK(run_divisions<Vtvr_div_pipe>(divs, 1.0, 1.0, 1) == divs.size() + 4);
  CHECK(run_divisions<Vtvr_div_pipe_s3>(divs, 1.0, 1.0, 1) == divs.size() + 6);
}

TEST_CASE("div_pipe: every mean of the compositor (count 0..256, every sum)",
          "[rtl][slow]") {
  std::vector<Division> divs;
  divs.reserve(8500000);
  for (uint32_t count = 0; count <= 256; ++count)
    for (uint32_t sum = 0; sum <= 255 * count; ++sum) divs.push_back(mean_division(sum, count));
  run_divisions<Vtvr_div_pipe>(divs, 1.0, 0.9, 21);
}
