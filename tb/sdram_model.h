// SdramModel: the ULX3S's 32 MB SDR SDRAM (IS42S16160-class, 256 Mb: 4 banks x 8192 rows x
// 512 columns x 16 bit) at its pins, cycle by cycle, with the data sheet's timings. It stores
// the data and records a fault for every violated timing, illegal command or missed refresh; a
// bench fails its run when faults() is not empty. Header only.
//
// Timings (SdramTiming): for each parameter the slower of the AC tables of two 256 Mb x16
// parts sold for this socket, Micron MT48LC16M16A2 (-75) and Alliance AS4C16M16SA (-7); the
// IS42S16160 data sheet gives the same organisation (8192 refreshes / 64 ms, CAS latency 2 or
// 3, bursts 1..8 and full page), its AC table was not at hand. A controller that passes here
// meets both tables.
//
// Protocol, per rising clock edge n (tick()): the command pins (CS#, RAS#, CAS#, WE#, BA, A,
// DQM) and the controller's DQ output and its enable, as sampled at that edge. Read data:
// the word of a READ at edge n, beat i, is sampled by the controller at edge n + i + CL;
// dq_for_edge(e) says what the chip drives in the cycle before edge e (or that it drives
// nothing: then a random word, as a floating bus would give). Write data: beat i of a WRITE at
// edge n is taken at edge n + i. DQM masks write beats at once and read words two edges ahead.
//
// What the model demands beyond the data sheet (and says so in its messages): complete bursts
// before a PRECHARGE of their bank, one idle bus cycle between the chip's last read word and
// the controller driving DQ, no auto precharge, sequential bursts, programmed-length write
// bursts, CKE high (no power down or self refresh).
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <random>
#include <string>
#include <vector>

namespace tvr_tb {

struct SdramTiming {
  int64_t tck_ps = 10000;          // the controller's clock period
  // Data-sheet values, ps.
  int64_t trcd = 21000;            // ACTIVE to READ / WRITE
  int64_t trp = 21000;             // PRECHARGE to ACTIVE / REFRESH / MODE
  int64_t tras_min = 44000;        // ACTIVE to PRECHARGE
  int64_t tras_max = 100000000;    // a row open at most 100 us
  int64_t trc = 66000;             // ACTIVE to ACTIVE, same bank
  int64_t trrd = 15000;            // ACTIVE to ACTIVE, another bank
  int64_t twr = 15000;             // last write beat to PRECHARGE
  int64_t trfc = 66000;            // REFRESH to REFRESH / ACTIVE / MODE
  int64_t tmrd = 14000;            // MODE to any command, and at least 2 clocks
  int64_t tck_min_cl2 = 10000;     // clock period limits by CAS latency
  int64_t tck_min_cl3 = 7500;
  int64_t power_up = 200000000;    // 200 us of NOP / INHIBIT after power and clock are stable
  int init_refreshes = 8;          // AUTO REFRESH commands before the first ACTIVE
  int64_t refresh_window = 64000000000;  // 64 ms: every row refreshed within it
  int rows = 8192;                 // one AUTO REFRESH refreshes one row of every bank
};

enum class SdramFault {
  kPowerUp, kInit, kTrcd, kTrp, kTras, kTrasMax, kTrc, kTrrd, kTwr, kTrfc, kTmrd, kClosedRow,
  kRowOpen, kBanksOpen, kMissedRefresh, kMode, kContention, kUnsupported, kBurst
};

inline const char* sdram_fault_name(SdramFault f) {
  static const char* names[] = {"power-up", "init", "tRCD", "tRP", "tRAS", "tRAS max", "tRC",
                                "tRRD", "tWR", "tRFC", "tMRD", "closed row", "row open",
                                "banks open", "missed refresh", "mode", "bus contention",
                                "unsupported", "burst"};
  return names[int(f)];
}

struct SdramPins {
  bool cs_n = true, ras_n = true, cas_n = true, we_n = true;
  unsigned ba = 0, a = 0, dqm = 0;
  uint16_t dq = 0;     // the controller's output
  bool dq_oe = false;  // the controller drives DQ
};

// The pins a Verilated model with tvr_sdram_ctrl's sdram_*_o ports drives.
template <class Model>
SdramPins sdram_pins_of(const Model& m) {
  SdramPins p;
  p.cs_n = m.sdram_cs_n_o;
  p.ras_n = m.sdram_ras_n_o;
  p.cas_n = m.sdram_cas_n_o;
  p.we_n = m.sdram_we_n_o;
  p.ba = m.sdram_ba_o;
  p.a = m.sdram_a_o;
  p.dqm = m.sdram_dqm_o;
  p.dq = m.sdram_dq_o;
  p.dq_oe = m.sdram_dq_oe_o;
  return p;
}

class SdramModel {
 public:
  static constexpr int kBanks = 4, kRows = 8192, kCols = 512;
  static constexpr int64_t kNever = INT64_MIN / 4;

  explicit SdramModel(const SdramTiming& t = SdramTiming{}, uint32_t seed = 1)
      : t_(t), rng_(seed), mem_(size_t(kBanks) * kRows * kCols), row_refreshed_(size_t(t.rows), 0) {
    for (auto& w : mem_) w = uint16_t(rng_());  // power-up contents: anything
  }

  // One rising edge with the pins as sampled there.
  void tick(const SdramPins& p) {
    const int64_t n = edge_;
    now_ = n * t_.tck_ps;
    // The controller may drive only when the chip does not, with one idle cycle after it.
    if (p.dq_oe && (drives(n) || drives(n - 1)))
      fault(SdramFault::kContention, "the controller drives DQ while (or one cycle after) the chip drives read data");
    // DQM two edges ahead masks read words.
    for (auto& w : reads_)
      if (w.sample_edge == n + 2 && ((p.dqm & 3) == 3)) w.masked = true;

    const bool cmd = !p.cs_n;
    const int op = cmd ? (int(!p.ras_n) << 2 | int(!p.cas_n) << 1 | int(!p.we_n)) : 0;
    if (op != 0 && now_ < t_.power_up)
      fault(SdramFault::kPowerUp, "a command before the " + std::to_string(t_.power_up / 1000000) +
                                      " us power-up wait");
    if (op != 0 && mrs_at_ != kNever && n - mrs_edge_ < mrd_edges())
      fault(SdramFault::kTmrd, "a command within tMRD of MODE REGISTER SET");
    switch (op) {
      case 0: break;                                        // NOP / INHIBIT
      case 0b100: cmd_active(p); break;                     // RAS
      case 0b010: cmd_rw(p, false); break;                  // CAS: READ
      case 0b011: cmd_rw(p, true); break;                   // CAS WE: WRITE
      case 0b101: cmd_precharge(p); break;                  // RAS WE
      case 0b110: cmd_refresh(); break;                     // RAS CAS
      case 0b111: cmd_mode(p); break;                       // RAS CAS WE
      case 0b001: cmd_burst_stop(); break;                  // WE
    }
    // Write beat of this edge (a WRITE command above made beat 0).
    if (wr_.active) {
      const int bl = burst_len();
      if (wr_.beat < bl) {
        Bank& b = bank_[size_t(wr_.bank)];
        uint16_t& w = at(wr_.bank, b.row, col_of(wr_.col, wr_.beat));
        if (!(p.dqm & 1)) w = uint16_t((w & 0xFF00) | (p.dq & 0x00FF));
        if (!(p.dqm & 2)) w = uint16_t((w & 0x00FF) | (p.dq & 0xFF00));
        if ((p.dqm & 3) != 3 && !p.dq_oe) fault(SdramFault::kBurst, "a write beat with DQ not driven");
        b.last_write_beat = now_;
        if (++wr_.beat == bl) wr_.active = false;
      }
    }
    // Bookkeeping: rows open too long, the refresh deadline, read words already sampled.
    for (int i = 0; i < kBanks; ++i)
      if (bank_[size_t(i)].open && now_ - bank_[size_t(i)].act_at > t_.tras_max)
        fault(SdramFault::kTrasMax, "bank " + std::to_string(i) + " open longer than tRAS max");
    if (init_at_ != kNever && now_ - row_refreshed_[size_t(ref_ptr_)] > t_.refresh_window) {
      if (!refresh_missed_)
        fault(SdramFault::kMissedRefresh, "missed refresh: row " + std::to_string(ref_ptr_) +
                                              " not refreshed for " + std::to_string(t_.refresh_window / 1000000000) + " ms");
      refresh_missed_ = true;  // once
    }
    while (!reads_.empty() && reads_.front().sample_edge <= n) reads_.pop_front();
    ++edge_;
  }

  // What the chip drives in the cycle before edge e (valid false: nothing, a random word).
  uint16_t dq_for_edge(int64_t e, bool* valid = nullptr) {
    for (const auto& w : reads_)
      if (w.sample_edge == e && !w.masked) {
        if (valid) *valid = true;
        return w.value;
      }
    if (valid) *valid = false;
    return uint16_t(rng_());
  }
  int64_t edge() const { return edge_; }  // the next edge tick() takes

  // Direct access (bank, row, column) for benches.
  uint16_t& at(int bank, int row, int col) {
    return mem_[(size_t(bank) * kRows + size_t(row)) * kCols + size_t(col)];
  }

  struct Fault {
    SdramFault kind;
    int64_t edge;
    std::string what;
  };
  const std::vector<Fault>& faults() const { return faults_; }
  bool has(SdramFault k) const {
    for (const auto& f : faults_) if (f.kind == k) return true;
    return false;
  }
  std::string first_fault() const {
    if (faults_.empty()) return "";
    return "edge " + std::to_string(faults_[0].edge) + " (" + sdram_fault_name(faults_[0].kind) + "): " + faults_[0].what;
  }
  uint64_t refreshes() const { return refreshes_; }
  uint64_t activates() const { return activates_; }
  uint64_t reads() const { return read_cmds_; }
  uint64_t writes() const { return write_cmds_; }
  int cas_latency() const { return cl_; }

 private:
  struct Bank {
    bool known = false;  // precharged since power-up
    bool open = false;
    int row = 0;
    int64_t act_at = kNever, pre_at = kNever, last_write_beat = kNever;
  };
  struct ReadWord {
    int64_t sample_edge, beat_edge;
    int bank;
    uint16_t value;
    bool masked;
  };
  struct WriteBurst {
    bool active = false;
    int bank = 0, col = 0, beat = 0;
  };

  void fault(SdramFault k, const std::string& what) {
    if (faults_.size() < 1000) faults_.push_back({k, edge_, what});
  }
  bool drives(int64_t e) const {
    for (const auto& w : reads_) if (w.sample_edge == e && !w.masked) return true;
    return false;
  }
  bool since(int64_t at, int64_t need) const { return at == kNever || now_ - at >= need; }
  int64_t mrd_edges() const { return std::max<int64_t>(2, (t_.tmrd + t_.tck_ps - 1) / t_.tck_ps); }
  int burst_len() const { return bl_; }
  int col_of(int col, int beat) const {
    if (bl_ >= kCols) return (col + beat) % kCols;
    return (col & ~(bl_ - 1)) | ((col + beat) & (bl_ - 1));
  }
  bool init_done() const {
    return init_at_ != kNever && mrs_at_ != kNever && init_refs_ >= t_.init_refreshes;
  }
  std::string bank_name(int b) const { return "bank " + std::to_string(b); }

  void cmd_active(const SdramPins& p) {
    const int b = int(p.ba & 3), row = int(p.a & 0x1FFF);
    Bank& bk = bank_[size_t(b)];
    ++activates_;
    if (!init_done())
      fault(SdramFault::kInit, "ACTIVE before the initialisation (precharge all, " +
                                   std::to_string(t_.init_refreshes) + " refreshes, mode register) was complete");
    if (bk.open) fault(SdramFault::kRowOpen, "ACTIVE to " + bank_name(b) + " with row " + std::to_string(bk.row) + " open");
    if (!since(bk.pre_at, t_.trp)) fault(SdramFault::kTrp, "ACTIVE within tRP of PRECHARGE, " + bank_name(b));
    if (!since(bk.act_at, t_.trc)) fault(SdramFault::kTrc, "ACTIVE within tRC of ACTIVE, " + bank_name(b));
    if (!since(last_act_, t_.trrd)) fault(SdramFault::kTrrd, "ACTIVE within tRRD of an ACTIVE to another bank");
    if (!since(ref_at_, t_.trfc)) fault(SdramFault::kTrfc, "ACTIVE within tRFC of REFRESH");
    bk.open = true;
    bk.row = row;
    bk.act_at = now_;
    last_act_ = now_;
  }

  void cmd_rw(const SdramPins& p, bool write) {
    const int b = int(p.ba & 3), col = int(p.a & 0x1FF);
    Bank& bk = bank_[size_t(b)];
    const char* name = write ? "WRITE" : "READ";
    (write ? write_cmds_ : read_cmds_)++;
    if (p.a & 0x400) fault(SdramFault::kUnsupported, std::string(name) + " with auto precharge (A10): not modelled");
    if (!bk.open) {
      fault(SdramFault::kClosedRow, std::string(name) + " to " + bank_name(b) + ", which has no open row");
      return;
    }
    if (!since(bk.act_at, t_.trcd)) fault(SdramFault::kTrcd, std::string(name) + " within tRCD of ACTIVE, " + bank_name(b));
    // A new column command ends the burst before it (legal on the chip).
    wr_.active = false;
    const int64_t n = edge_;
    if (write) {
      for (const auto& w : reads_)
        if (w.sample_edge >= n - 1)
          fault(SdramFault::kContention, "WRITE while read data is still due on the bus");
      reads_.clear();
      wr_ = WriteBurst{true, b, col, 0};
    } else {
      // Words of an earlier READ not yet read out of the array are cut.
      while (!reads_.empty() && reads_.back().beat_edge >= n) reads_.pop_back();
      for (int i = 0; i < bl_; ++i)
        reads_.push_back({n + i + cl_, n + i, b, at(b, bk.row, col_of(col, i)), false});
    }
  }

  void cmd_precharge(const SdramPins& p) {
    const bool all = p.a & 0x400;
    for (int b = 0; b < kBanks; ++b) {
      if (!all && b != int(p.ba & 3)) continue;
      Bank& bk = bank_[size_t(b)];
      if (bk.open) {
        if (!since(bk.act_at, t_.tras_min)) fault(SdramFault::kTras, "PRECHARGE within tRAS of ACTIVE, " + bank_name(b));
        if (!since(bk.last_write_beat, t_.twr)) fault(SdramFault::kTwr, "PRECHARGE within tWR of the last write beat, " + bank_name(b));
        if (wr_.active && wr_.bank == b) fault(SdramFault::kBurst, "PRECHARGE during a write burst, " + bank_name(b));
        for (const auto& w : reads_)
          if (w.bank == b && w.beat_edge >= edge_) {
            fault(SdramFault::kBurst, "PRECHARGE during a read burst, " + bank_name(b) + " (the model wants complete bursts)");
            break;
          }
      }
      if (bk.open || !bk.known) bk.pre_at = now_;
      bk.open = false;
      bk.known = true;
    }
    if (all && init_at_ == kNever && now_ >= t_.power_up) {
      init_at_ = now_;  // the refresh deadline counts from here
      for (auto& r : row_refreshed_) r = now_;
    }
  }

  void cmd_refresh() {
    ++refreshes_;
    check_all_idle("AUTO REFRESH");
    if (!since(ref_at_, t_.trfc)) fault(SdramFault::kTrfc, "AUTO REFRESH within tRFC of REFRESH");
    for (int b = 0; b < kBanks; ++b)
      if (!since(bank_[size_t(b)].act_at, t_.trc)) fault(SdramFault::kTrc, "AUTO REFRESH within tRC of ACTIVE, " + bank_name(b));
    ref_at_ = now_;
    if (init_at_ != kNever) {
      row_refreshed_[size_t(ref_ptr_)] = now_;
      ref_ptr_ = (ref_ptr_ + 1) % t_.rows;
      ++init_refs_;
      refresh_missed_ = false;
    }
  }

  void cmd_mode(const SdramPins& p) {
    check_all_idle("MODE REGISTER SET");
    if (!since(ref_at_, t_.trfc)) fault(SdramFault::kTrfc, "MODE REGISTER SET within tRFC of REFRESH");
    const unsigned a = p.a;
    const unsigned bl = a & 7, cl = (a >> 4) & 7;
    if (bl <= 3) bl_ = 1 << bl;
    else if (bl == 7) bl_ = kCols;
    else fault(SdramFault::kMode, "reserved burst length code " + std::to_string(bl));
    if (a & 8) fault(SdramFault::kUnsupported, "interleaved bursts: not modelled");
    if (cl == 2 || cl == 3) cl_ = int(cl);
    else fault(SdramFault::kMode, "reserved CAS latency " + std::to_string(cl));
    if ((cl == 2 && t_.tck_ps < t_.tck_min_cl2) || (cl == 3 && t_.tck_ps < t_.tck_min_cl3))
      fault(SdramFault::kMode, "CAS latency " + std::to_string(cl) + " at a clock period of " +
                                   std::to_string(t_.tck_ps) + " ps is too fast for the chip");
    if ((a >> 7) & 3) fault(SdramFault::kMode, "reserved operating mode");
    if (a & 0x200) fault(SdramFault::kUnsupported, "single-location write bursts: not modelled");
    if ((a >> 10) & 7) fault(SdramFault::kMode, "reserved mode bits A12..A10 set");
    mrs_at_ = now_;
    mrs_edge_ = edge_;
  }

  void cmd_burst_stop() {
    wr_.active = false;
    while (!reads_.empty() && reads_.back().beat_edge >= edge_) reads_.pop_back();
  }

  void check_all_idle(const std::string& what) {
    for (int b = 0; b < kBanks; ++b) {
      const Bank& bk = bank_[size_t(b)];
      if (!bk.known || bk.open) {
        fault(SdramFault::kBanksOpen, what + " with " + bank_name(b) + (bk.open ? " open" : " not yet precharged"));
        return;
      }
      if (!since(bk.pre_at, t_.trp)) fault(SdramFault::kTrp, what + " within tRP of PRECHARGE, " + bank_name(b));
    }
  }

  SdramTiming t_;
  std::mt19937 rng_;
  std::vector<uint16_t> mem_;
  std::vector<int64_t> row_refreshed_;
  Bank bank_[kBanks];
  std::deque<ReadWord> reads_;
  WriteBurst wr_;
  int64_t edge_ = 0, now_ = 0;
  int64_t last_act_ = kNever, ref_at_ = kNever, mrs_at_ = kNever, mrs_edge_ = 0, init_at_ = kNever;
  int bl_ = 1, cl_ = 2;
  int ref_ptr_ = 0, init_refs_ = 0;
  bool refresh_missed_ = false;
  uint64_t refreshes_ = 0, activates_ = 0, read_cmds_ = 0, write_cmds_ = 0;
  std::vector<Fault> faults_;
};

}  // namespace tvr_tb
