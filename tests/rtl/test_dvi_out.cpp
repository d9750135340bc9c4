// rtl/board/tvr_dvi_out.sv (640x480 at 60 Hz, the serializer's simulation model) seen at its
// pins: the four lanes sampled at every edge of the 5x shift clock, each cut into symbols by
// tb/tmds.h's lane decoder (boundary from the control tokens), rebuilt into frames. Checks the
// raster (525 lines of 800 symbols, hsync 96 wide, vsync 2 lines, 640x480 active pixels at
// their place after the syncs), every pixel against the source's pattern, the clock lane, and
// that every symbol is a legal, DC-balanced one; then with the pixel clock rising 1 and 3
// shift cycles later (the serializer's toggle synchroniser takes any phase).
#include <catch2/catch.hpp>

#include <memory>

#include "Vdvi_out.h"
#include "tmds.h"

using tvr_tb::DviCapture;
using tvr_tb::DviFrame;
using tvr_tb::TmdsLaneDecoder;

namespace {

// The pixel source's pattern for frame n: a hash of (x, y, n).
uint32_t pattern(uint32_t x, uint32_t y, uint32_t n) {
  uint32_t h = x * 0x9E3779B1u ^ (y + 0x7F4A7C15u) * 0x85EBCA77u ^ n * 0xC2B2AE3Du;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  return h & 0xFFFFFFu;
}

// One run with the pixel clock rising at shift cycle `phase` (0..4) of its five; `frames`
// captured frames are checked (2 need 3 frames of simulation).
void check_dvi(int phase, size_t frames_checked) {
  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<Vdvi_out>(ctx.get());
  constexpr int kHTotal = 800, kVTotal = 525;
  constexpr uint64_t kFrameCycles = uint64_t(kHTotal) * kVTotal;

  m->clk_pixel_i = 0;
  m->clk_shift_i = 0;
  m->rst_ni = 0;
  m->px_rgb_i = 0;
  m->eval();
  m->rst_ni = 1;
  m->eval();

  std::array<TmdsLaneDecoder, 4> lanes;
  DviCapture capture;
  uint32_t source_frame = 0;
  bool frames_seen = false;
  uint64_t clock_words = 0, bad_clock_words = 0;
  // Lock in frame 0, capture frames 1 .. (each closed by the next vsync).
  const uint64_t pixel_cycles = (frames_checked + 1) * kFrameCycles + 20 * kHTotal;
  bool req = false;
  uint32_t rx = 0, ry = 0;
  for (uint64_t sc = 0; sc < 5 * pixel_cycles; ++sc) {
    const int s = int(sc % 5);
    m->clk_shift_i = 1;
    if (s == phase) {
      // The block-RAM-like source: the request seen before the edge is answered after it.
      req = m->px_de_o;
      rx = m->px_x_o;
      ry = m->px_y_o;
      if (m->frame_o) {
        if (frames_seen) ++source_frame;
        frames_seen = true;
      }
      m->clk_pixel_i = 1;
    }
    m->eval();
    if (s == phase) {
      m->px_rgb_i = req ? pattern(rx, ry, source_frame) : 0xABCDEF;  // blanking: junk
      m->eval();
    }
    for (int half = 0; half < 2; ++half) {
      if (half == 1) {
        m->clk_shift_i = 0;
        if (s == (phase + 2) % 5) m->clk_pixel_i = 0;  // low for the second 5 half periods
        m->eval();
      }
      bool done[4];
      for (int l = 0; l < 4; ++l) done[l] = lanes[size_t(l)].push_bit((m->tmds_o >> l) & 1);
      if (done[0] && done[1] && done[2])
        capture.push(lanes[0].symbol(), lanes[1].symbol(), lanes[2].symbol());
      // The clock lane is cut at the blue lane's boundary: 0000011111 (ones first).
      if (done[0]) {
        ++clock_words;
        if (lanes[3].word() != 0x01F) ++bad_clock_words;
      }
    }
  }

  for (int l = 0; l < 3; ++l) {
    INFO("lane " << l << ": " << lanes[size_t(l)].first_error());
    CHECK(lanes[size_t(l)].locked());
    CHECK(lanes[size_t(l)].errors() == 0);
    CHECK(lanes[size_t(l)].max_abs_disparity() <= 8);
  }
  CHECK(clock_words > frames_checked * kFrameCycles);
  CHECK(bad_clock_words == 0);

  const auto& frames = capture.frames();
  REQUIRE(frames.size() >= frames_checked);
  for (size_t f = 0; f < frames_checked; ++f) {
    const DviFrame& fr = frames[f];
    INFO("captured frame " << f);
    CHECK(fr.errors == 0);
    CHECK(fr.lines == kVTotal);
    CHECK(fr.vsync_lines == 2);
    CHECK(fr.line_lengths.size() == size_t(kVTotal - 1));
    bool lengths_ok = true, widths_ok = true, starts_ok = true;
    for (int len : fr.line_lengths) lengths_ok &= len == kHTotal;
    for (int w : fr.hsync_widths) widths_ok &= w == 96;
    for (int st : fr.de_row_starts) starts_ok &= st == 96 + 48;
    CHECK(lengths_ok);
    CHECK(fr.hsync_widths.size() == size_t(kVTotal));
    CHECK(widths_ok);
    CHECK(starts_ok);
    // The first active row follows vsync (2 lines) and the back porch (33): it is sent before
    // the hsync of line 34 counted from the vsync's first line.
    CHECK(fr.active_row_first_line == 2 + 33 - 1);
    REQUIRE(fr.rows.size() == 480);
    // The capture's frame f holds the source's frame f + 1 (frame 0 was being locked on).
    size_t bad_pixels = 0, short_rows = 0;
    for (size_t y = 0; y < fr.rows.size(); ++y) {
      if (fr.rows[y].size() != 640) { ++short_rows; continue; }
      for (size_t x = 0; x < 640; ++x)
        if (fr.rows[y][x] != pattern(uint32_t(x), uint32_t(y), uint32_t(f + 1))) ++bad_pixels;
    }
    CHECK(short_rows == 0);
    CHECK(bad_pixels == 0);
  }
}

}  // namespace

TEST_CASE("dvi_out: 640x480 at 60 Hz decoded from the TMDS pins, every pixel", "[rtl]") {
  check_dvi(0, 2);
}

TEST_CASE("dvi_out: any phase of the pixel clock against the shift clock gives the same frame", "[rtl]") {
  for (int phase : {1, 3}) {
    INFO("pixel clock rising at shift cycle " << phase);
    check_dvi(phase, 1);
  }
}
