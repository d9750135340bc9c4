// The SDRAM data-sheet model (tb/sdram_model.h) and rtl/board/tvr_sdram_ctrl.sv.
// 1. The model's checker on hand-written command sequences: a legal one passes and reads back
//    what it wrote; each deliberately wrong one (tRCD, tRP, tRAS, tRC, tRRD, tWR, tMRD short, a
//    row open past tRAS max, a command in the power-up wait, ACTIVE before the initialisation,
//    READ / WRITE to a closed row, ACTIVE to an open bank, REFRESH with a row open, a missed
//    refresh, bus contention, a CAS latency too fast for the clock) is caught as its own kind.
// 2. The controller against the model under random read/write traffic (whole address space and
//    a few hot rows, bursts of 1..32), longer than the 64 ms refresh window: every read word
//    equals a plain C++ memory, no fault; bandwidth printed, also for sequential 512-byte lines.
// 3. A controller built with too short tRCD and tRP: the model catches it.
// 4. Three clients through tvr_sdram_arbiter onto the controller, random traffic into
//    overlapping addresses (client 0 light, client 2 saturating): every read equals the plain
//    memory in the order the arbiter granted, no fault, every client served; shares printed.
#include <catch2/catch.hpp>

#include <cstdio>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "Vsdram_ctrl_cl2.h"
#include "Vsdram_ctrl_cl3.h"
#include "Vsdram_ctrl_bad.h"
#include "Vsdram_arbiter.h"
#include "board_sig.h"
#include "sdram_model.h"

using tvr_tb::SdramFault;
using tvr_tb::SdramModel;
using tvr_tb::SdramPins;
using tvr_tb::sdram_pins_of;
using tvr_tb::SdramTiming;

namespace {


// ---- 1. hand-written sequences (100 MHz: 10 ns per edge) ----
struct Seq {
  SdramModel m;
  explicit Seq(SdramTiming t = SdramTiming{}) : m(t) {}
  void cmd(bool ras, bool cas, bool we, unsigned ba = 0, unsigned a = 0, uint16_t dq = 0,
           bool oe = false, unsigned dqm = 0) {
    SdramPins p;
    p.cs_n = false;
    p.ras_n = !ras;
    p.cas_n = !cas;
    p.we_n = !we;
    p.ba = ba;
    p.a = a;
    p.dq = dq;
    p.dq_oe = oe;
    p.dqm = dqm;
    m.tick(p);
  }
  void nop(int n = 1, bool oe = false, uint16_t dq = 0) {
    for (int i = 0; i < n; ++i) {
      SdramPins p;
      p.dq_oe = oe;
      p.dq = dq;
      m.tick(p);
    }
  }
  void active(unsigned ba, unsigned row) { cmd(true, false, false, ba, row); }
  void read(unsigned ba, unsigned col) { cmd(false, true, false, ba, col); }
  void write(unsigned ba, unsigned col, uint16_t dq) { cmd(false, true, true, ba, col, dq, true); }
  void precharge(unsigned ba, bool all = false) { cmd(true, false, true, ba, all ? 0x400 : 0); }
  void refresh() { cmd(true, true, false); }
  void mode(unsigned a) { cmd(true, true, true, 0, a); }
  // Power-up wait, precharge all, 8 refreshes, mode (burst 8, CAS latency cl).
  void init(unsigned cl = 2) {
    nop(20000);
    precharge(0, true);
    nop(2);
    for (int i = 0; i < 8; ++i) { refresh(); nop(6); }
    mode((cl << 4) | 3);
    nop(1);
  }
  bool only(SdramFault k) const {
    if (m.faults().empty()) return false;
    for (const auto& f : m.faults()) if (f.kind != k) return false;
    return true;
  }
};

}  // namespace

TEST_CASE("sdram model: a legal sequence passes and reads back its writes", "[rtl]") {
  Seq s;
  s.init();
  s.active(1, 77);
  s.nop(2);
  s.write(1, 16, 0x1111);  // 3 cycles after ACTIVE: 30 ns >= tRCD 21 ns
  for (int i = 1; i < 8; ++i) s.nop(1, true, uint16_t(0x1111 * (i + 1)));
  s.nop(9);
  s.read(1, 16);
  std::vector<uint16_t> got;
  for (int i = 0; i < 12; ++i) {
    bool valid;
    const uint16_t v = s.m.dq_for_edge(s.m.edge(), &valid);
    if (valid) got.push_back(v);
    s.nop();
  }
  s.precharge(1);
  s.nop(3);
  s.refresh();
  INFO(s.m.first_fault());
  CHECK(s.m.faults().empty());
  REQUIRE(got.size() == 8);
  for (int i = 0; i < 8; ++i) CHECK(got[size_t(i)] == uint16_t(0x1111 * (i + 1)));
  CHECK(s.m.at(1, 77, 23) == 0x8888);
}

TEST_CASE("sdram model: each wrong command sequence is caught", "[rtl]") {
  SECTION("tRCD too short") {
    Seq s; s.init(); s.active(0, 5); s.nop(1); s.read(0, 0); s.nop(12);
    CHECK(s.only(SdramFault::kTrcd));
  }
  SECTION("read to a closed row") {
    Seq s; s.init(); s.active(0, 5); s.nop(4); s.read(2, 0); s.nop(12);
    CHECK(s.only(SdramFault::kClosedRow));
  }
  SECTION("write after precharge (closed row)") {
    Seq s; s.init(); s.active(3, 5); s.nop(6); s.precharge(3); s.nop(3); s.write(3, 8, 1); s.nop(8, true);
    CHECK(s.only(SdramFault::kClosedRow));
  }
  SECTION("tRP too short") {
    Seq s; s.init(); s.active(0, 5); s.nop(6); s.precharge(0); s.nop(1); s.active(0, 6); s.nop(4);
    CHECK(s.only(SdramFault::kTrp));
  }
  SECTION("tRAS too short") {
    Seq s; s.init(); s.active(0, 5); s.nop(2); s.precharge(0); s.nop(4);
    CHECK(s.only(SdramFault::kTras));
  }
  SECTION("tRC too short (tRAS and tRP met)") {
    // PRECHARGE 50 ns after ACTIVE (tRAS 44), ACTIVE 30 ns later (tRP 21): 80 ns from the
    // first ACTIVE, legal at tRC 66 ns, caught on a chip with tRC 90 ns.
    Seq s; s.init(); s.active(0, 5); s.nop(4); s.precharge(0); s.nop(2); s.active(0, 6); s.nop(4);
    SdramTiming t; t.trc = 90000;
    Seq u(t); u.init(); u.active(0, 5); u.nop(4); u.precharge(0); u.nop(2); u.active(0, 6); u.nop(4);
    CHECK(s.m.faults().empty());
    CHECK(u.only(SdramFault::kTrc));
  }
  SECTION("tRRD too short") {
    Seq s; s.init(); s.active(0, 5); s.active(1, 5); s.nop(4);
    CHECK(s.only(SdramFault::kTrrd));
  }
  SECTION("tWR too short") {
    Seq s; s.init(); s.active(0, 5); s.nop(6); s.write(0, 0, 1); s.nop(7, true); s.precharge(0); s.nop(4);
    CHECK(s.only(SdramFault::kTwr));
  }
  SECTION("tMRD too short") {
    Seq s;
    s.nop(20000); s.precharge(0, true); s.nop(2);
    for (int i = 0; i < 8; ++i) { s.refresh(); s.nop(6); }
    s.mode(0x23); s.active(0, 1); s.nop(4);
    CHECK(s.only(SdramFault::kTmrd));
  }
  SECTION("a command in the power-up wait") {
    Seq s; s.nop(100); s.precharge(0, true); s.nop(4);
    CHECK(s.only(SdramFault::kPowerUp));
  }
  SECTION("ACTIVE before the initialisation is complete (3 refreshes of 8)") {
    Seq s;
    s.nop(20000); s.precharge(0, true); s.nop(2);
    for (int i = 0; i < 3; ++i) { s.refresh(); s.nop(6); }
    s.mode(0x23); s.nop(2); s.active(0, 1); s.nop(4);
    CHECK(s.only(SdramFault::kInit));
  }
  SECTION("ACTIVE to a bank with a row open") {
    Seq s; s.init(); s.active(0, 5); s.nop(8); s.active(0, 6); s.nop(4);
    CHECK(s.only(SdramFault::kRowOpen));
  }
  SECTION("a row open longer than tRAS max (100 us)") {
    Seq s; s.init(); s.active(1, 9); s.nop(10001); s.precharge(1); s.nop(4);
    CHECK(s.only(SdramFault::kTrasMax));
    Seq u; u.init(); u.active(1, 9); u.nop(9990); u.precharge(1); u.nop(4);
    CHECK(u.m.faults().empty());
  }
  SECTION("REFRESH with a row open") {
    Seq s; s.init(); s.active(2, 5); s.nop(8); s.refresh(); s.nop(8);
    CHECK(s.only(SdramFault::kBanksOpen));
  }
  SECTION("bus contention: WRITE right after a READ") {
    Seq s; s.init(); s.active(0, 5); s.nop(3); s.read(0, 0); s.nop(3); s.write(0, 8, 1); s.nop(7, true); s.nop(4);
    CHECK(s.only(SdramFault::kContention));
  }
  SECTION("CAS latency 2 at 7.5 ns") {
    SdramTiming t; t.tck_ps = 7500;
    Seq s(t); s.nop(30000); s.precharge(0, true); s.nop(3);
    for (int i = 0; i < 8; ++i) { s.refresh(); s.nop(9); }
    s.mode(0x23); s.nop(3);
    CHECK(s.only(SdramFault::kMode));
  }
  SECTION("a missed refresh") {
    // Refreshes every 7.8 us for 70 ms: fine. Then one 64 ms gap: caught.
    Seq s; s.init();
    for (int i = 0; i < 9000; ++i) { s.refresh(); s.nop(779); }
    CHECK(s.m.faults().empty());
    s.nop(6400000);
    CHECK(s.only(SdramFault::kMissedRefresh));
  }
  SECTION("refreshes at 8.5 us: each row misses its 64 ms") {
    Seq s; s.init();
    for (int i = 0; i < 8300; ++i) { s.refresh(); s.nop(849); }
    CHECK(s.only(SdramFault::kMissedRefresh));
  }
}

namespace {

// ---- 2. the controller against the model ----
struct TrafficStats {
  uint64_t cycles = 0, bytes = 0, words_checked = 0, mismatches = 0, requests = 0;
  uint64_t refreshes = 0, activates = 0;
  std::string first_fault;
  size_t faults = 0;
  bool trcd = false, trp = false;
};

// Burst address -> (bank, row, column of its first word).
inline void split(uint32_t b, int& bank, int& row, int& col) {
  row = int(b >> 8);
  bank = int((b >> 6) & 3);
  col = int(b & 63) * 8;
}

template <class M>
TrafficStats run_traffic(const SdramTiming& t, uint64_t cycles, uint32_t seed, bool sequential,
                         bool check = true) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<M>(ctx.get());
  SdramModel chip(t, seed);
  std::mt19937 rng(seed);
  constexpr uint32_t kBursts = 1u << 21;
  // The plain memory, starting from the chip's power-up contents (read through its back door).
  std::vector<uint16_t> plain(size_t(kBursts) * 8);
  for (uint32_t b = 0; b < kBursts; ++b) {
    int bank, row, col;
    split(b, bank, row, col);
    for (int i = 0; i < 8; ++i) plain[size_t(b) * 8 + size_t(i)] = chip.at(bank, row, col + i);
  }

  m->clk_i = 0;
  m->rst_ni = 0;
  m->req_valid_i = 0;
  m->eval();
  m->clk_i = 1;
  m->eval();
  m->rst_ni = 1;

  std::deque<std::pair<uint16_t, uint8_t>> wq;  // write words still to be taken
  std::deque<uint16_t> rq;                      // read words still due
  bool req_pending = false;
  uint32_t seq_addr = 0;
  TrafficStats st;
  uint64_t start = 0;
  bool started = false;
  for (uint64_t c = 0; c < cycles || (!rq.empty() && c < cycles + 2000); ++c) {
    // Next request: made when the controller is free.
    if (!req_pending && m->req_ready_o && rq.empty() && wq.empty() && c < cycles) {
      const bool write = sequential ? false : (rng() % 100) < 40;
      uint32_t len = sequential ? 32 : 1 + ((rng() % 4 == 0) ? 31 : rng() % 8);
      uint32_t addr;
      if (sequential) { addr = seq_addr; seq_addr = (seq_addr + len) % kBursts; }
      else if (rng() % 2) addr = rng() % kBursts;                    // anywhere
      else addr = ((rng() % 4) << 8) | ((rng() % 4) << 6) | (rng() % 64);  // hot rows
      m->req_write_i = write;
      m->req_addr_i = addr;
      m->req_len_i = len - 1;
      for (uint32_t k = 0; k < len; ++k) {
        const uint32_t b = (addr + k) % kBursts;
        for (int i = 0; i < 8; ++i) {
          uint16_t& w = plain[size_t(b) * 8 + size_t(i)];
          if (write) {
            const uint16_t v = uint16_t(rng());
            const uint8_t mask = (rng() % 8 == 0) ? uint8_t(rng() % 4) : 3;
            wq.push_back({v, mask});
            if (mask & 1) w = uint16_t((w & 0xFF00) | (v & 0x00FF));
            if (mask & 2) w = uint16_t((w & 0x00FF) | (v & 0xFF00));
          } else {
            rq.push_back(w);
          }
        }
      }
      req_pending = true;
      ++st.requests;
      st.bytes += uint64_t(len) * 16;
    }
    m->req_valid_i = req_pending;
    m->wdata_i = wq.empty() ? 0 : wq.front().first;
    m->wmask_i = wq.empty() ? 0 : wq.front().second;
    m->sdram_dq_i = chip.dq_for_edge(chip.edge());
    m->clk_i = 0;
    m->eval();

    const SdramPins p = sdram_pins_of(*m);
    REQUIRE(m->sdram_cke_o == 1);
    chip.tick(p);

    if (m->init_done_o && !started) { started = true; start = c; }
    if (req_pending && m->req_ready_o) req_pending = false;  // taken at this edge
    if (m->wdata_ready_o) {
      REQUIRE(!wq.empty());
      wq.pop_front();
    }
    if (m->rdata_valid_o) {
      REQUIRE(!rq.empty());
      ++st.words_checked;
      if (check && m->rdata_o != rq.front()) ++st.mismatches;
      rq.pop_front();
    }
    m->clk_i = 1;
    m->eval();
    st.cycles = c + 1 - start;
  }
  CHECK(rq.empty());
  CHECK(wq.empty());
  st.faults = chip.faults().size();
  st.first_fault = chip.first_fault();
  st.trcd = chip.has(SdramFault::kTrcd);
  st.trp = chip.has(SdramFault::kTrp);
  st.refreshes = chip.refreshes();
  st.activates = chip.activates();
  return st;
}

}  // namespace

TEST_CASE("sdram_ctrl: random traffic for 70 ms at 100 MHz, CAS latency 2: no fault, no error", "[rtl]") {
  SdramTiming t;
  t.tck_ps = 10000;
  const TrafficStats st = run_traffic<Vsdram_ctrl_cl2>(t, 7000000, 3, false);
  INFO(st.first_fault);
  CHECK(st.faults == 0);
  CHECK(st.mismatches == 0);
  CHECK(st.words_checked > 1000000);
  // 64 ms / 7.8 us refreshes at least.
  CHECK(st.refreshes >= 8192 + 8);
  std::printf("sdram_ctrl 100 MHz CL2 random: %llu requests, %llu words checked, %.3f bytes/cycle "
              "(%.0f MB/s), %llu refreshes, %llu activates in %llu cycles\n",
              (unsigned long long)st.requests, (unsigned long long)st.words_checked,
              double(st.bytes) / double(st.cycles), double(st.bytes) / double(st.cycles) * 100.0,
              (unsigned long long)st.refreshes, (unsigned long long)st.activates,
              (unsigned long long)st.cycles);
  const TrafficStats sq = run_traffic<Vsdram_ctrl_cl2>(t, 1000000, 4, true);
  INFO(sq.first_fault);
  CHECK(sq.faults == 0);
  CHECK(sq.mismatches == 0);
  std::printf("sdram_ctrl 100 MHz CL2 sequential 512-byte lines: %.3f bytes/cycle (%.0f MB/s)\n",
              double(sq.bytes) / double(sq.cycles), double(sq.bytes) / double(sq.cycles) * 100.0);
  CHECK(double(sq.bytes) / double(sq.cycles) > 1.7);
}

TEST_CASE("sdram_ctrl: random traffic at 133 MHz, CAS latency 3: no fault, no error", "[rtl]") {
  SdramTiming t;
  t.tck_ps = 7500;
  const TrafficStats st = run_traffic<Vsdram_ctrl_cl3>(t, 1500000, 5, false);
  INFO(st.first_fault);
  CHECK(st.faults == 0);
  CHECK(st.mismatches == 0);
  CHECK(st.words_checked > 100000);
  std::printf("sdram_ctrl 133 MHz CL3 random: %.3f bytes/cycle (%.0f MB/s)\n",
              double(st.bytes) / double(st.cycles), double(st.bytes) / double(st.cycles) * 133.3);
}

TEST_CASE("sdram_ctrl: a controller built with short tRCD and tRP is caught by the model", "[rtl]") {
  SdramTiming t;
  t.tck_ps = 10000;
  const TrafficStats st = run_traffic<Vsdram_ctrl_bad>(t, 100000, 6, false, false);
  INFO(st.first_fault);
  CHECK(st.trcd);
  CHECK(st.trp);
}

TEST_CASE("sdram_arbiter: three clients onto one controller, random traffic, no fault, no error", "[rtl]") {
  using board_sig::get_bits;
  using board_sig::set_bits;
  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<Vsdram_arbiter>(ctx.get());
  SdramTiming t;
  t.tck_ps = 10000;
  SdramModel chip(t, 31);
  std::mt19937 rng(32);
  constexpr uint32_t kBursts = 1u << 21;
  std::vector<uint16_t> plain(size_t(kBursts) * 8);
  for (uint32_t b = 0; b < kBursts; ++b) {
    int bank, row, col;
    split(b, bank, row, col);
    for (int i = 0; i < 8; ++i) plain[size_t(b) * 8 + size_t(i)] = chip.at(bank, row, col + i);
  }
  struct Client {
    bool valid = false, write = false;
    uint32_t addr = 0, len = 0;
    std::vector<std::pair<uint16_t, uint8_t>> words;  // of the request waiting
    std::deque<std::pair<uint16_t, uint8_t>> wq;      // write words granted, not yet taken
    std::deque<uint16_t> rq;                          // read words granted, not yet returned
    uint64_t requests = 0, bytes = 0, mismatches = 0;
  };
  std::array<Client, 3> cl;
  m->clk_i = 0;
  m->rst_ni = 0;
  m->req_valid_i = 0;
  m->eval();
  m->clk_i = 1;
  m->eval();
  m->rst_ni = 1;
  const uint64_t cycles = 400000;
  uint64_t start = 0;
  for (uint64_t c = 0; c < cycles + 3000; ++c) {
    if (!start && m->init_done_o) start = c;
    for (int k = 0; k < 3; ++k) {
      Client& x = cl[size_t(k)];
      // A new request when the last is granted (its data may still flow): client 0 (the
      // highest priority, e.g. video) light, client 2 as often as it can.
      static const unsigned kEvery[3] = {400, 200, 3};
      if (!x.valid && c < cycles && m->init_done_o && rng() % kEvery[k] == 0) {
        x.valid = true;
        x.write = rng() % 2;
        x.len = 1 + ((rng() % 4 == 0) ? 31 : rng() % 8);
        x.addr = (rng() % 2) ? rng() % kBursts : (((rng() % 4) << 8) | ((rng() % 4) << 6) | (rng() % 64));
        x.words.clear();
        if (x.write)
          for (uint32_t i = 0; i < 8 * x.len; ++i)
            x.words.push_back({uint16_t(rng()), uint8_t((rng() % 8 == 0) ? rng() % 4 : 3)});
      }
      set_bits(m->req_valid_i, k, 1, x.valid);
      set_bits(m->req_write_i, k, 1, x.write);
      set_bits(m->req_addr_i, 21 * k, 21, x.addr);
      set_bits(m->req_len_i, 6 * k, 6, x.len - 1);
      set_bits(m->wdata_i, 16 * k, 16, x.wq.empty() ? 0 : x.wq.front().first);
      set_bits(m->wmask_i, 2 * k, 2, x.wq.empty() ? 0 : x.wq.front().second);
    }
    m->sdram_dq_i = chip.dq_for_edge(chip.edge());
    m->clk_i = 0;
    m->eval();
    const SdramPins p = sdram_pins_of(*m);
    chip.tick(p);
    int granted = 0;
    for (int k = 0; k < 3; ++k) {
      Client& x = cl[size_t(k)];
      if (get_bits(m->wdata_ready_o, k, 1)) {
        REQUIRE(!x.wq.empty());
        x.wq.pop_front();
      }
      if (get_bits(m->rdata_valid_o, k, 1)) {
        REQUIRE(!x.rq.empty());
        if (m->rdata_o != x.rq.front()) ++x.mismatches;
        x.rq.pop_front();
      }
      if (x.valid && get_bits(m->req_ready_o, k, 1)) {
        // Granted: the controller runs it after every request granted before it.
        ++granted;
        size_t wi = 0;
        for (uint32_t b = 0; b < x.len; ++b)
          for (int i = 0; i < 8; ++i) {
            uint16_t& w = plain[size_t((x.addr + b) % kBursts) * 8 + size_t(i)];
            if (x.write) {
              const auto [v, mask] = x.words[wi++];
              x.wq.push_back({v, mask});
              if (mask & 1) w = uint16_t((w & 0xFF00) | (v & 0x00FF));
              if (mask & 2) w = uint16_t((w & 0x00FF) | (v & 0xFF00));
            } else {
              x.rq.push_back(w);
            }
          }
        x.valid = false;
        ++x.requests;
        x.bytes += 16ull * x.len;
      }
    }
    REQUIRE(granted <= 1);
    m->clk_i = 1;
    m->eval();
  }
  INFO(chip.first_fault());
  CHECK(chip.faults().empty());
  uint64_t bytes = 0;
  for (int k = 0; k < 3; ++k) {
    const Client& x = cl[size_t(k)];
    INFO("client " << k);
    CHECK(x.mismatches == 0);
    CHECK(x.wq.empty());
    CHECK(x.rq.empty());
    CHECK(x.requests > 100);
    bytes += x.bytes;
  }
  std::printf("sdram_arbiter 3 clients at 100 MHz: %.3f bytes/cycle in all; client 0 / 1 / 2: "
              "%llu / %llu / %llu requests\n", double(bytes) / double(cycles - start),
              (unsigned long long)cl[0].requests, (unsigned long long)cl[1].requests,
              (unsigned long long)cl[2].requests);
}
