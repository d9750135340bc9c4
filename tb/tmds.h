// TMDS (DVI 1.0) in C++: the encoder twin of rtl/board/tvr_tmds_encoder.sv, the 10b -> 8b
// decoder, a lane decoder that finds the symbol boundary in a bit stream from the control
// tokens and checks every symbol, and a frame capture that rebuilds the raster from the three
// channels (timings measured, active pixels stored). Header only.
#pragma once
#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace tvr_tb {

// The four control tokens, index {C1, C0} (bit 0 is sent first).
constexpr std::array<uint16_t, 4> kTmdsCtrl = {0x354, 0x0AB, 0x154, 0x2AB};

inline int popcount8(unsigned v) { return __builtin_popcount(v & 0xFFu); }

// One data symbol for byte d with running disparity cnt (ones minus zeros sent since the last
// control period); cnt is updated. DVI 1.0 section 3.2.2, as the RTL does it.
inline uint16_t tmds_encode(uint8_t d, int& cnt) {
  const int n1 = popcount8(d);
  const bool use_xnor = n1 > 4 || (n1 == 4 && !(d & 1));
  unsigned qm = d & 1u;
  for (int i = 1; i < 8; ++i) {
    const unsigned b = ((qm >> (i - 1)) ^ (d >> i)) & 1u;
    qm |= (use_xnor ? b ^ 1u : b) << i;
  }
  const unsigned qm8 = use_xnor ? 0 : 1;
  const int disp = 2 * popcount8(qm) - 8;  // N1 - N0 of q_m[7:0]
  unsigned q;
  if (cnt == 0 || disp == 0) {
    q = ((qm8 ^ 1u) << 9) | (qm8 << 8) | (qm8 ? qm : (~qm & 0xFFu));
    cnt += qm8 ? disp : -disp;
  } else if ((cnt > 0 && disp > 0) || (cnt < 0 && disp < 0)) {
    q = (1u << 9) | (qm8 << 8) | (~qm & 0xFFu);
    cnt += 2 * int(qm8) - disp;
  } else {
    q = (qm8 << 8) | qm;
    cnt += -2 * int(qm8 ^ 1u) + disp;
  }
  return uint16_t(q);
}

// 10b -> 8b: undo the inversion (q[9]) and the XOR / XNOR chain (q[8]).
inline uint8_t tmds_decode(uint16_t q) {
  const unsigned d = (q & 0x200) ? (~q & 0xFFu) : (q & 0xFFu);
  unsigned out = d & 1u;
  for (int i = 1; i < 8; ++i) {
    unsigned b = ((d >> i) ^ (d >> (i - 1))) & 1u;
    if (!(q & 0x100)) b ^= 1u;
    out |= b << i;
  }
  return uint8_t(out);
}

// -1 if q is not a control token, else {C1, C0}.
inline int tmds_ctrl_index(uint16_t q) {
  for (int i = 0; i < 4; ++i)
    if (kTmdsCtrl[i] == q) return i;
  return -1;
}

// One decoded symbol period of a lane.
struct TmdsSymbol {
  bool de = false;   // a data symbol
  uint8_t data = 0;  // de: the byte
  int ctrl = 0;      // !de: {C1, C0}
};

// A lane's receiver: bits in the order sent. It locks on the bit phase at which `lock_run`
// control tokens follow each other, then cuts the stream into symbols. Each data symbol must be
// the one the encoder sends for its byte at the tracked running disparity (reset by a control
// token); the disparity of the bits received since the last control token must equal the
// tracked one and stay within -8..+8. Any violation is counted with the first message kept.
class TmdsLaneDecoder {
 public:
  explicit TmdsLaneDecoder(int lock_run = 12) : lock_run_(lock_run) {}

  // Returns true when a symbol is complete (then symbol() holds it).
  bool push_bit(int bit) {
    shift_ = ((shift_ >> 1) | (unsigned(bit & 1) << 9)) & 0x3FFu;
    ++bits_;
    if (!locked_) {
      const int phase = int(bits_ % 10);
      if (bits_ >= 10 && tmds_ctrl_index(uint16_t(shift_)) >= 0) {
        if (++run_[phase] >= lock_run_) {
          locked_ = true;
          phase_ = phase;
          cnt_ = 0;  // the encoder's disparity is 0 in a control period
          stream_disp_ = 0;
        }
      } else {
        run_[phase] = 0;
      }
      return false;
    }
    if (int(bits_ % 10) != phase_) return false;
    decode(uint16_t(shift_));
    return true;
  }

  bool locked() const { return locked_; }
  const TmdsSymbol& symbol() const { return sym_; }
  uint16_t word() const { return uint16_t(shift_); }
  uint64_t symbols() const { return symbols_; }
  uint64_t errors() const { return errors_; }
  const std::string& first_error() const { return first_error_; }
  int max_abs_disparity() const { return max_abs_disp_; }

 private:
  void fail(const std::string& msg) {
    if (errors_++ == 0) first_error_ = "symbol " + std::to_string(symbols_) + ": " + msg;
  }
  void decode(uint16_t q) {
    ++symbols_;
    const int ones = __builtin_popcount(q);
    stream_disp_ += 2 * ones - 10;
    const int c = tmds_ctrl_index(q);
    if (c >= 0) {
      // Control tokens are balanced; the encoder starts the next data period from 0.
      sym_ = TmdsSymbol{false, 0, c};
      cnt_ = 0;
      stream_disp_ = 0;
      return;
    }
    sym_ = TmdsSymbol{true, tmds_decode(q), 0};
    int expect_cnt = cnt_;
    const uint16_t expect = tmds_encode(sym_.data, expect_cnt);
    if (expect != q)
      fail("word 0x" + hex(q) + " is not the encoding of 0x" + hex(sym_.data) + " at disparity " +
           std::to_string(cnt_) + " (0x" + hex(expect) + ")");
    cnt_ = expect_cnt;
    if (stream_disp_ != cnt_) fail("received disparity " + std::to_string(stream_disp_) +
                                   ", encoder's " + std::to_string(cnt_));
    if (std::abs(stream_disp_) > max_abs_disp_) max_abs_disp_ = std::abs(stream_disp_);
    if (std::abs(stream_disp_) > 8) fail("disparity " + std::to_string(stream_disp_) + " outside -8..8");
    stream_disp_ = cnt_;  // keep tracking from the encoder's state after a reported error
  }
  static std::string hex(unsigned v) {
    static const char* d = "0123456789abcdef";
    std::string s;
    do { s.insert(s.begin(), d[v & 15]); v >>= 4; } while (v);
    return s;
  }

  int lock_run_;
  unsigned shift_ = 0;
  uint64_t bits_ = 0;
  std::array<int, 10> run_{};
  bool locked_ = false;
  int phase_ = 0;
  int cnt_ = 0, stream_disp_ = 0, max_abs_disp_ = 0;
  TmdsSymbol sym_;
  uint64_t symbols_ = 0, errors_ = 0;
  std::string first_error_;
};

// Rebuilds frames from the three channels' symbols (blue carries {C1, C0} = {vsync, hsync}).
// A frame starts where vsync goes active; per frame it records the line count (hsync pulses),
// the hsync and vsync widths, the line length, and the active pixels (rows of de symbols).
struct DviFrame {
  int lines = 0;                        // hsync pulses in the frame
  int vsync_lines = 0;                  // lines with vsync active at the hsync pulse
  std::vector<int> hsync_widths;        // symbols per hsync pulse
  std::vector<int> line_lengths;        // symbols from one hsync start to the next
  std::vector<std::vector<uint32_t>> rows;  // active rows, each of {r, g, b} pixels
  std::vector<int> de_row_starts;       // symbols from hsync start to the row's first pixel
  int active_row_first_line = -1;       // line index (from vsync start) of the first active row
  int errors = 0;                       // channels disagreeing on de
};

class DviCapture {
 public:
  explicit DviCapture(bool sync_active_low = true) : active_(sync_active_low ? 0 : 1) {}

  // One symbol period of the three channels.
  void push(const TmdsSymbol& blue, const TmdsSymbol& green, const TmdsSymbol& red) {
    if (blue.de != green.de || blue.de != red.de) ++cur_.errors;
    const bool de = blue.de;
    const int hs = de ? hs_prev_ : (blue.ctrl & 1);
    const int vs = de ? vs_prev_ : ((blue.ctrl >> 1) & 1);
    const bool hs_on = hs == active_, vs_on = vs == active_;
    const bool hs_start = hs_on && !(hs_prev_ == active_);
    const bool vs_start = vs_on && !(vs_prev_ == active_);
    if (vs_start) {
      if (started_) frames_.push_back(cur_);
      cur_ = DviFrame{};
      started_ = true;
      line_ = -1;
    }
    if (started_) {
      if (hs_start) {
        if (line_ >= 0) cur_.line_lengths.push_back(pos_);
        ++line_;
        ++cur_.lines;
        if (vs_on) ++cur_.vsync_lines;
        pos_ = 0;
        hs_width_ = 0;
        in_row_ = false;
      }
      if (hs_on) ++hs_width_;
      if (!hs_on && hs_prev_ == active_ && line_ >= 0) cur_.hsync_widths.push_back(hs_width_);
      if (de) {
        if (!in_row_) {
          cur_.rows.emplace_back();
          cur_.de_row_starts.push_back(pos_);
          if (cur_.active_row_first_line < 0) cur_.active_row_first_line = line_;
          in_row_ = true;
        }
        cur_.rows.back().push_back((uint32_t(red.data) << 16) | (uint32_t(green.data) << 8) | blue.data);
      } else {
        in_row_ = false;
      }
      ++pos_;
    }
    hs_prev_ = hs;
    vs_prev_ = vs;
  }
  // Frames completed so far (each closed by the next vsync).
  const std::vector<DviFrame>& frames() const { return frames_; }

 private:
  int active_;
  int hs_prev_ = -1, vs_prev_ = -1;
  bool started_ = false, in_row_ = false;
  int line_ = -1, pos_ = 0, hs_width_ = 0;
  DviFrame cur_;
  std::vector<DviFrame> frames_;
};

}  // namespace tvr_tb
