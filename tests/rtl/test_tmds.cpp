// TMDS 8b/10b: tb/tmds.h (the encoder twin and the decoders) against words from an
// independent Python encoder written from the DVI 1.0 specification (tests/rtl/tmds_reference.py)
// and hand-checked words; then rtl/board/tvr_tmds_encoder.sv on random pixel and control
// streams: every symbol equals the twin's, the bit stream decodes back (boundary found from
// the control tokens at a random bit offset), running disparity within -8..+8.
#include <catch2/catch.hpp>

#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Vtmds_encoder.h"
#include "tmds.h"

using tvr_tb::TmdsLaneDecoder;
using tvr_tb::tmds_decode;
using tvr_tb::tmds_encode;

namespace {

struct PyVectors {
  std::map<std::pair<int, int>, std::pair<int, int>> data;  // (cnt, byte) -> (word, cnt after)
  std::map<int, int> ctrl;                                  // {C1, C0} -> word
  std::vector<int> reachable;
};

PyVectors python_vectors() {
  const std::string cmd = "python3 " TVR_SOURCE_DIR "/tests/rtl/tmds_reference.py";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  PyVectors v;
  char line[256];
  while (fgets(line, sizeof line, p)) {
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    if (kind == "data") {
      int c, d, q, c2;
      in >> c >> d >> q >> c2;
      v.data[{c, d}] = {q, c2};
    } else if (kind == "ctrl") {
      int c, q;
      in >> c >> q;
      v.ctrl[c] = q;
    } else if (kind == "reachable") {
      int c;
      while (in >> c) v.reachable.push_back(c);
    }
  }
  REQUIRE(pclose(p) == 0);
  return v;
}

}  // namespace

TEST_CASE("tmds: the C++ encoder and decoder equal the Python reference from the DVI 1.0 spec", "[rtl]") {
  const PyVectors py = python_vectors();
  REQUIRE(py.reachable == std::vector<int>{-8, -6, -4, -2, 0, 2, 4, 6, 8});
  REQUIRE(py.data.size() == 9 * 256);
  int mismatches = 0;
  for (const auto& [key, val] : py.data) {
    int cnt = key.first;
    const uint16_t q = tmds_encode(uint8_t(key.second), cnt);
    if (q != val.first || cnt != val.second) ++mismatches;
    if (tmds_decode(uint16_t(val.first)) != key.second) ++mismatches;
    if (tvr_tb::tmds_ctrl_index(uint16_t(val.first)) >= 0) ++mismatches;  // never a control token
  }
  CHECK(mismatches == 0);
  for (int c = 0; c < 4; ++c) CHECK(py.ctrl.at(c) == tvr_tb::kTmdsCtrl[c]);
}

TEST_CASE("tmds: hand-checked words", "[rtl]") {
  // 0x00: XOR chain, q_m = 0x100; at disparity 0 sent as is (eight zeros: cnt -8); at -8
  // inverted (q[9] = 1): 0x3FF, cnt -8 + 2 + 8 = 2.
  int cnt = 0;
  CHECK(tmds_encode(0x00, cnt) == 0x100);
  CHECK(cnt == -8);
  CHECK(tmds_encode(0x00, cnt) == 0x3FF);
  CHECK(cnt == 2);
  // 0xFF: XNOR chain, q_m[7:0] = 0xFF, q_m[8] = 0; at 0 inverted: 0x200, cnt -8.
  cnt = 0;
  CHECK(tmds_encode(0xFF, cnt) == 0x200);
  CHECK(cnt == -8);
  // 0x10: XOR chain gives 0xF0 (balanced), q_m[8] = 1: 0x1F0, cnt unchanged.
  cnt = 4;
  CHECK(tmds_encode(0x10, cnt) == 0x1F0);
  CHECK(cnt == 4);
  CHECK(tmds_decode(0x1F0) == 0x10);
  CHECK(tmds_decode(0x3FF) == 0x00);
}

TEST_CASE("tmds: the lane decoder locks at any bit offset and catches a corrupted word", "[rtl]") {
  std::mt19937 rng(7);
  for (int offset = 0; offset < 10; ++offset) {
    std::vector<int> bits(size_t(offset), 1);
    std::vector<uint8_t> sent;
    int cnt = 0;
    auto put = [&](uint16_t q) { for (int b = 0; b < 10; ++b) bits.push_back((q >> b) & 1); };
    for (int i = 0; i < 20; ++i) put(tvr_tb::kTmdsCtrl[i % 4]);
    for (int i = 0; i < 200; ++i) {
      sent.push_back(uint8_t(rng()));
      put(tmds_encode(sent.back(), cnt));
    }
    put(tvr_tb::kTmdsCtrl[1]);
    TmdsLaneDecoder dec;
    std::vector<uint8_t> got;
    for (int b : bits)
      if (dec.push_bit(b) && dec.symbol().de) got.push_back(dec.symbol().data);
    REQUIRE(dec.locked());
    CHECK(dec.errors() == 0);
    CHECK(got == sent);
    // The same stream with one data bit flipped: an error (wrong word for the disparity).
    bits[size_t(offset) + 10 * 20 + 10 * 37 + 3] ^= 1;
    TmdsLaneDecoder bad;
    for (int b : bits) bad.push_bit(b);
    CHECK(bad.errors() > 0);
  }
}

TEST_CASE("tmds: tvr_tmds_encoder equals the twin and its bit stream decodes back", "[rtl]") {
  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<Vtmds_encoder>(ctx.get());
  std::mt19937 rng(12);
  m->clk_i = 0;
  m->rst_ni = 0;
  m->de_i = 0;
  m->ctrl_i = 0;
  m->data_i = 0;
  m->eval();
  m->clk_i = 1;
  m->eval();
  m->rst_ni = 1;

  struct In { bool de; uint8_t data; int ctrl; };
  std::vector<In> inputs;
  // Periods: control runs of 12..40 symbols, data runs of 1..700 (biased bytes too: runs of
  // one value, few ones, many ones), as a raster would send.
  bool de = false;
  while (inputs.size() < 200000) {
    const int len = de ? 1 + int(rng() % 700) : 12 + int(rng() % 29);
    const int style = int(rng() % 4);
    const uint8_t same = uint8_t(rng());
    const int ctrl = int(rng() % 4);
    for (int i = 0; i < len; ++i) {
      uint8_t d = uint8_t(rng());
      if (style == 1) d = same;
      if (style == 2) d &= uint8_t(rng());
      if (style == 3) d |= uint8_t(rng());
      inputs.push_back({de, d, ctrl});
    }
    de = !de;
  }

  TmdsLaneDecoder dec;
  int cnt = 0;
  size_t word_mismatch = 0, decode_mismatch = 0, ctrl_mismatch = 0;
  const size_t latency = 2;
  for (size_t t = 0; t < inputs.size() + latency; ++t) {
    const In in = t < inputs.size() ? inputs[t] : In{false, 0, 0};
    m->clk_i = 0;
    m->de_i = in.de;
    m->data_i = in.data;
    m->ctrl_i = uint8_t(in.ctrl);
    m->eval();
    m->clk_i = 1;
    m->eval();
    if (t + 1 < latency) continue;
    // q_o now holds the symbol of input t + 1 - latency.
    const In& src = inputs[t + 1 - latency];
    const uint16_t q = uint16_t(m->q_o);
    uint16_t expect;
    if (src.de) expect = tmds_encode(src.data, cnt);
    else { expect = tvr_tb::kTmdsCtrl[size_t(src.ctrl)]; cnt = 0; }
    if (q != expect) ++word_mismatch;
    for (int b = 0; b < 10; ++b) {
      if (!dec.push_bit((q >> b) & 1)) continue;
      // The decoder locks within the first control period and then sees every symbol; its
      // symbol is the one just completed.
      const In& s = src;
      if (s.de != dec.symbol().de) ++ctrl_mismatch;
      else if (s.de && s.data != dec.symbol().data) ++decode_mismatch;
      else if (!s.de && s.ctrl != dec.symbol().ctrl) ++ctrl_mismatch;
    }
  }
  CHECK(word_mismatch == 0);
  CHECK(decode_mismatch == 0);
  CHECK(ctrl_mismatch == 0);
  INFO(dec.first_error());
  CHECK(dec.errors() == 0);
  CHECK(dec.symbols() > inputs.size() - 20);
  CHECK(dec.max_abs_disparity() <= 8);
  CHECK(dec.max_abs_disparity() >= 6);  // the random streams do reach the bounds' region
}
