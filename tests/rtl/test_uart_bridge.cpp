// Whole frames through rtl/board/tvr_board_core.sv over the modelled UART: the host side of
// the byte protocol (the same as scripts/tvr_host.py) programs the registers from
// tvr::register_writes(), loads the volume in the flat bank order (word * P + bank), starts
// the frame and reads the pixels back; they must equal the reference image, rgba and depth.
// The model's build: P = 4, MaxBp 64x64, 2048 words per bank, 4 clocks per UART bit.
// Built with TVR_BOARD_GATE (tvr_gate_tests, tests/rtl/units_gate.cmake) it holds only the
// gate-level check: the RTL and the Yosys netlist of the gate build (scripts/gate_check.sh).
// Built with TVR_BOARD_ICEBREAKER (tvr_icebreaker_tests, units_board.cmake) it checks the
// iCEBreaker build of tvr_board_core (P = 1, MaxBp 32, dims <= 32, no shading, slices,
// leaping or bilinear warp, the volume in a single-port RAM) on the real CT, downsampled.
#include <catch2/catch.hpp>

#include <deque>
#include <memory>
#include <sstream>
#include <vector>

#ifdef TVR_BOARD_GATE
#include "Vboard_gate.h"  // the Yosys netlist of the gate build
#include "Vboard_rtl.h"   // the RTL of the same build
#else
#include "Vboard_core.h"
#endif
#ifdef TVR_BOARD_ICEBREAKER
#include "tvr/cli_options.h"
#endif
#include "tvr/addr_unit.h"
#include "tvr/regmap.h"
#include "tvr/renderer.h"
#include "tvr/slice.h"
#include "tvr/view.h"

namespace {

#ifdef TVR_BOARD_GATE
constexpr int kClksPerBit = TVR_GATE_CLKS_PER_BIT;  // units_gate.cmake
constexpr uint32_t kLanes = TVR_GATE_LANES;
constexpr uint32_t kWordsPerBank = TVR_GATE_VOL_DEPTH;
#elif defined(TVR_BOARD_ICEBREAKER)
constexpr int kClksPerBit = TVR_ICE_CLKS_PER_BIT;  // units_board.cmake
constexpr uint32_t kLanes = 1;
constexpr uint32_t kWordsPerBank = TVR_ICE_VOL_DEPTH;
#else
constexpr int kClksPerBit = 4;  // units_board.cmake: -GClksPerBit=4
constexpr uint32_t kLanes = 4;
constexpr uint32_t kWordsPerBank = 2048;
#endif
constexpr uint8_t kStatusOk = 0xA0;

// The board model with a UART on each side: bytes in are serialised 8N1 onto uart_rx_i,
// uart_tx_o is sampled at the middle of each bit.
template <class Model>
class UartBoard {
 public:
  UartBoard() : ctx_(new VerilatedContext), m_(new Model(ctx_.get())) {
    m_->uart_rx_i = 1;
    m_->rst_ni = 0;
    for (int i = 0; i < 4; ++i) tick();
    m_->rst_ni = 1;
    tick();
    rx_.clear();  // the line is undefined until reset: drop what the model saw
    rx_phase_ = 0;
  }
  ~UartBoard() { m_->final(); }

  void send(std::initializer_list<uint8_t> bytes) { for (uint8_t b : bytes) tx_.push_back(b); }
  void send32(uint32_t v) { for (int i = 0; i < 4; ++i) tx_.push_back(uint8_t(v >> (8 * i))); }
  void send16(uint32_t v) { for (int i = 0; i < 2; ++i) tx_.push_back(uint8_t(v >> (8 * i))); }

  // Runs until n bytes have been received (or the cycle budget is spent); returns them.
  std::vector<uint8_t> receive(size_t n, uint64_t budget) {
    const uint64_t end = cycles_ + budget;
    while (rx_.size() < n && cycles_ < end) tick();
    std::vector<uint8_t> out;
    while (!rx_.empty() && out.size() < n) {
      out.push_back(rx_.front());
      rx_.pop_front();
    }
    return out;
  }
  // Runs until every queued byte has left the host.
  void drain(uint64_t budget) {
    const uint64_t end = cycles_ + budget;
    while ((!tx_.empty() || tx_phase_ != 0) && cycles_ < end) tick();
  }
  uint64_t cycles() const { return cycles_; }
  bool irq() const { return m_->irq_o; }

  std::vector<uint8_t> loaded;  // the flat bank image the last volume load wrote

 private:
  void tick() {
    // host -> board line: 10 bits per byte, kClksPerBit cycles each
    if (tx_phase_ == 0 && !tx_.empty()) {
      tx_frame_ = (uint32_t(tx_.front()) << 1) | (1u << 9);
      tx_.pop_front();
      tx_phase_ = 10 * kClksPerBit;
    }
    if (tx_phase_ > 0) {
      const int bit = 9 - (tx_phase_ - 1) / kClksPerBit;
      m_->uart_rx_i = (tx_frame_ >> bit) & 1;
      --tx_phase_;
    } else {
      m_->uart_rx_i = 1;
    }
    m_->clk_i = 0;
    m_->eval();
    // board -> host line
    const int line = m_->uart_tx_o;
    if (rx_phase_ == 0) {
      if (!line) { rx_phase_ = 1; rx_byte_ = 0; }
    } else {
      ++rx_phase_;
      const int pos = rx_phase_ - kClksPerBit / 2;  // cycles past the middle of the start bit
      if (pos > 0 && pos % kClksPerBit == 0) {
        const int bit = pos / kClksPerBit;  // 1..8 data, 9 stop
        if (bit <= 8) rx_byte_ |= uint8_t(line << (bit - 1));
        else { rx_.push_back(rx_byte_); rx_phase_ = 0; REQUIRE(line == 1); }
      }
    }
    m_->clk_i = 1;
    m_->eval();
    ++cycles_;
  }

  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Model> m_;
  std::deque<uint8_t> tx_, rx_;
  uint32_t tx_frame_ = 0;
  int tx_phase_ = 0, rx_phase_ = 0;
  uint8_t rx_byte_ = 0;
  uint64_t cycles_ = 0;
};

constexpr uint64_t kByteCycles = 10 * kClksPerBit;

template <class B>
void write_reg(B& b, uint32_t addr, uint32_t data) {
  b.send({0x57});
  b.send16(addr);
  b.send32(data);
}

template <class B>
uint32_t read_reg(B& b, uint32_t addr) {
  b.send({0x52});
  b.send16(addr);
  const auto r = b.receive(5, 20 * kByteCycles);
  REQUIRE(r.size() == 5);
  REQUIRE(r[0] == kStatusOk);
  return uint32_t(r[1]) | uint32_t(r[2]) << 8 | uint32_t(r[3]) << 16 | uint32_t(r[4]) << 24;
}

// Registers (streamed; one status byte back per write), volume, START, pixels back.
// reuse_volume: no load when the board already holds this bank image.
template <class B>
tvr::Image run_frame_over_uart(B& b, const tvr::FrameConfig& cfg, const tvr::Volume& vol,
                               bool reuse_volume = false) {
  const auto writes = tvr::register_writes(cfg);
  for (const auto& w : writes) write_reg(b, w.addr, w.data);
  const auto acks = b.receive(writes.size(), (writes.size() * 8 + 20) * kByteCycles);
  REQUIRE(acks.size() == writes.size());
  for (uint8_t a : acks) REQUIRE(int(a) == kStatusOk);

  const tvr::AddrUnit au(cfg);
  const tvr::BankImage img = au.memory_image(vol);
  REQUIRE(au.bank_words() <= kWordsPerBank);
  std::vector<uint8_t> flat(size_t(au.bank_words()) * kLanes);
  for (uint32_t p = 0; p < kLanes; ++p)
    for (uint32_t w = 0; w < au.bank_words(); ++w) flat[size_t(w) * kLanes + p] = img[p][w];
  if (!reuse_volume || b.loaded != flat) {
    b.send({0x56});
    b.send32(0);
    b.send32(uint32_t(flat.size()));
    for (uint8_t v : flat) b.send({v});
    const auto vack = b.receive(1, (flat.size() + 30) * kByteCycles);
    REQUIRE(vack.size() == 1);
    REQUIRE(int(vack[0]) == kStatusOk);
    b.loaded = flat;
  }

  write_reg(b, tvr::reg::kCtrl, tvr::reg::kCtrlStart);
  REQUIRE(b.receive(1, 20 * kByteCycles) == std::vector<uint8_t>{kStatusOk});

  const uint32_t n = cfg.out_w * cfg.out_h;
  b.send({0x50});
  b.send32(n);
  const auto px = b.receive(size_t(n) * 6 + 1, (uint64_t(n) * 6 + 40) * kByteCycles + 2000000);
  REQUIRE(px.size() == size_t(n) * 6 + 1);
  REQUIRE(int(px.back()) == kStatusOk);  // tuser on exactly the first pixel, nothing lost

  tvr::Image out;
  out.w = int(cfg.out_w);
  out.h = int(cfg.out_h);
  for (uint32_t i = 0; i < n; ++i) {
    const uint8_t* p = &px[size_t(i) * 6];
    out.rgba.push_back(uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24);
    out.depth.push_back(uint16_t(p[4] | p[5] << 8));
  }
  const uint32_t status = read_reg(b, tvr::reg::kStatus);
  CHECK((status & tvr::reg::kStatusDone) != 0);
  CHECK((status & tvr::reg::kStatusError) == 0);
  CHECK(read_reg(b, tvr::reg::kCntPixels) == n);
  return out;
}

void require_same(const tvr::Image& rtl, const tvr::Image& ref) {
  REQUIRE(rtl.w == ref.w);
  REQUIRE(rtl.h == ref.h);
  for (size_t i = 0; i < ref.rgba.size(); ++i) {
    INFO("pixel (" << i % ref.w << ", " << i / ref.w << ") rgba rtl " << std::hex << rtl.rgba[i]
                    << " ref " << ref.rgba[i]);
    REQUIRE(rtl.rgba[i] == ref.rgba[i]);
    REQUIRE(rtl.depth[i] == ref.depth[i]);
  }
}

#ifndef TVR_BOARD_ICEBREAKER
tvr::FrameConfig render_config(const tvr::Volume& vol, tvr::Mode mode, bool shade) {
  tvr::View view;
  tvr::view_from_angles(30, 20, view);
  view.viewport_w = view.viewport_h = 20;
  tvr::RenderOptions opt;
  opt.lanes = kLanes;
  opt.mode = mode;
  opt.shade = shade;
  return tvr::make_frame_config(vol, view, opt);
}
#endif

#ifndef TVR_BOARD_GATE
TEST_CASE("uart_bridge: ping, ID register and an unknown command", "[rtl]") {
  UartBoard<Vboard_core> b;
  b.send({0x49});
  const auto ping = b.receive(1, 20 * kByteCycles);
  REQUIRE(ping.size() == 1);
  REQUIRE(int(ping[0]) == kStatusOk);
  CHECK(read_reg(b, tvr::reg::kId) == tvr::reg::kIdValue);
  b.send({0x13});
  REQUIRE(b.receive(1, 20 * kByteCycles) == std::vector<uint8_t>{0xEE});
  write_reg(b, tvr::reg::kThreshold, 77);
  REQUIRE(b.receive(1, 20 * kByteCycles) == std::vector<uint8_t>{kStatusOk});
  CHECK(read_reg(b, tvr::reg::kThreshold) == 77);
}

#endif

struct Case {
  const char* what;
  tvr::FrameConfig cfg;
};

#ifndef TVR_BOARD_ICEBREAKER
std::vector<Case> bridge_cases(const tvr::Volume& vol) {
  std::vector<Case> cases = {
      {"firsthit, Phong", render_config(vol, tvr::Mode::FirstHit, true)},
      {"mip", render_config(vol, tvr::Mode::Mip, false)},
  };
  tvr::SliceOptions so;
  so.viewport_w = so.viewport_h = 16;
  so.axes = std::array<double, 6>{1, 0.3, 0.2, -0.2, 1, 0.4};
  so.trilinear = true;
  cases.push_back({"oblique slice, trilinear", tvr::make_slice_config(vol, so, kLanes)});
  return cases;
}
#endif

}  // namespace

#if !defined(TVR_BOARD_GATE) && !defined(TVR_BOARD_ICEBREAKER)
TEST_CASE("uart_bridge: frames loaded and read over the UART equal the reference", "[rtl]") {
  const tvr::Volume vol = tvr::make_phantom("sphere:16");
  UartBoard<Vboard_core> b;
  for (const Case& c : bridge_cases(vol)) {
    INFO(c.what);
    const tvr::Image ref = c.cfg.op == tvr::Op::Slice ? tvr::slice_image(c.cfg, vol)
                                                      : tvr::render_frame(c.cfg, vol, 1).image;
    const tvr::Image rtl = run_frame_over_uart(b, c.cfg, vol);
    require_same(rtl, ref);
  }
}

#elif defined(TVR_BOARD_GATE)
namespace {

// A 16 x 16 viewport: the pixel read-back over the UART is most of a frame's cycles.
tvr::FrameConfig gate_config(const tvr::Volume& vol, tvr::Mode mode, bool shade,
                             tvr::NormalMethod normals = tvr::NormalMethod::PolygonSum) {
  tvr::View view;
  tvr::view_from_angles(30, 20, view);
  view.viewport_w = view.viewport_h = 16;
  tvr::RenderOptions opt;
  opt.lanes = kLanes;
  opt.mode = mode;
  opt.shade = shade;
  opt.normals = normals;
  return tvr::make_frame_config(vol, view, opt);
}

// Netlist and RTL frame by frame: identical pixels, and those of the reference.
void check_gate_frames(const tvr::Volume& vol, const std::vector<Case>& cases) {
  UartBoard<Vboard_rtl> rtl_board;
  UartBoard<Vboard_gate> gate_board;
  for (const Case& c : cases) {
    INFO(c.what);
    const tvr::Image ref = c.cfg.op == tvr::Op::Slice ? tvr::slice_image(c.cfg, vol)
                                                      : tvr::render_frame(c.cfg, vol, 1).image;
    REQUIRE(tvr::config_error_code(c.cfg, TVR_GATE_MAX_BP, TVR_GATE_MAX_BP,
                                   1u << TVR_GATE_MAX_DIM_LOG2) == 0);  // fits the build
    const tvr::Image rtl = run_frame_over_uart(rtl_board, c.cfg, vol, true);
    require_same(rtl, ref);
    const tvr::Image gate = run_frame_over_uart(gate_board, c.cfg, vol, true);
    require_same(gate, rtl);
    // The frame must show something, or equality says little.
    size_t lit = 0;
    for (uint32_t px : ref.rgba) lit += (px & 0xFFFFFFu) != 0;
    CHECK(lit > ref.rgba.size() / 10);
  }
}

}  // namespace

TEST_CASE("gate: the netlist renders the sphere like the RTL and the reference", "[rtl][gate]") {
  const tvr::Volume vol = tvr::make_phantom("sphere:16");
  tvr::SliceOptions so;
  so.viewport_w = so.viewport_h = 16;
  so.axes = std::array<double, 6>{1, 0.3, 0.2, -0.2, 1, 0.4};
  so.trilinear = true;
  check_gate_frames(vol, {{"firsthit, Phong", gate_config(vol, tvr::Mode::FirstHit, true)},
                          {"mip", gate_config(vol, tvr::Mode::Mip, false)},
                          {"composite", gate_config(vol, tvr::Mode::Composite, false)},
                          {"oblique slice, trilinear", tvr::make_slice_config(vol, so, kLanes)}});
}

TEST_CASE("gate: the netlist renders shepp-logan like the RTL and the reference", "[rtl][gate]") {
  const tvr::Volume vol = tvr::make_phantom("shepp-logan:16");
  check_gate_frames(vol, {{"firsthit, Phong, gradient normals",
                           gate_config(vol, tvr::Mode::FirstHit, true, tvr::NormalMethod::Gradient)},
                          {"average", gate_config(vol, tvr::Mode::Average, false)}});
}
#endif

#ifdef TVR_BOARD_ICEBREAKER
namespace {

// A frame of the engine CT downsampled by 12 (22 x 22 x 10: fits dims <= 32 and the 32 x 32
// base plane), as `tvr render` would make it for the iCEBreaker's core.
struct IceFrame {
  tvr::Volume vol;
  tvr::FrameConfig cfg;
};

IceFrame engine_frame(std::vector<std::string> mode, bool leap) {
  std::vector<std::string> args = {"render", std::string(TVR_DATA_DIR) + "/engine.256x256x110", "--downsample", "12",
                                   "--viewport", "24x24", "--azimuth", "40", "--elevation", "25", "--warp", "nearest",
                                   "--lanes", "1", "--out", "unused.png"};
  if (!leap) args.push_back("--no-leap");
  args.insert(args.end(), mode.begin(), mode.end());
  const tvr::CliOptions o = tvr::CliParser("tvr-sim").parse(args);
  IceFrame f{tvr::load_source(o), {}};
  f.cfg = tvr::make_config(o, f.vol);
  return f;
}

constexpr uint32_t kIceMaxBp = 32, kIceMaxDim = 32, kIceFeatures = 0;

}  // namespace

TEST_CASE("icebreaker: the engine CT / 12 over the UART equals the reference in every built projection", "[rtl][image]") {
  UartBoard<Vboard_core> b;
  CHECK(read_reg(b, tvr::reg::kFeatures) == kIceFeatures);
  const std::vector<std::vector<std::string>> modes = {
      {"--mode", "firsthit", "--threshold", "80"}, {"--mode", "average"}, {"--mode", "mip"},
      {"--mode", "minip"}};
  for (const auto& m : modes) {
    INFO(m[1]);
    const IceFrame f = engine_frame(m, false);
    REQUIRE(tvr::config_error_code(f.cfg, kIceMaxBp, kIceMaxBp, kIceMaxDim, kIceFeatures) == 0);
    const tvr::Image ref = tvr::render_frame(f.cfg, f.vol, 1).image;
    require_same(run_frame_over_uart(b, f.cfg, f.vol, true), ref);
    // The frame shows the engine (MinIP: only rays that stay inside the metal are lit).
    size_t lit = 0;
    for (uint32_t px : ref.rgba) lit += (px & 0xFFFFFFu) != 0;
    CHECK(lit > ref.rgba.size() / (m[1] == "minip" ? 100 : 10));
    CHECK(read_reg(b, tvr::reg::kCntCycles) > 0);
    CHECK(read_reg(b, tvr::reg::kCntSamples) == 0);  // the event counters are not built
  }
}

TEST_CASE("icebreaker: a leaping or a composite frame ends at once with error 8 over the UART", "[rtl]") {
  UartBoard<Vboard_core> b;
  for (const IceFrame& f : {engine_frame({"--mode", "mip"}, true),
                            engine_frame({"--mode", "composite", "--tf", "ct-bone"}, false)}) {
    REQUIRE(tvr::config_error_code(f.cfg) == 0);  // the full core renders it
    REQUIRE(tvr::config_error_code(f.cfg, kIceMaxBp, kIceMaxBp, kIceMaxDim, kIceFeatures) == tvr::reg::kErrFeature);
    const auto writes = tvr::register_writes(f.cfg);
    for (const auto& w : writes) write_reg(b, w.addr, w.data);
    write_reg(b, tvr::reg::kCtrl, tvr::reg::kCtrlStart);
    const auto acks = b.receive(writes.size() + 1, (writes.size() * 8 + 30) * kByteCycles);
    REQUIRE(acks.size() == writes.size() + 1);
    const uint32_t status = read_reg(b, tvr::reg::kStatus);
    CHECK((status & tvr::reg::kStatusDone) != 0);
    CHECK((status & tvr::reg::kStatusError) != 0);
    CHECK(tvr::reg::status_error_code(status) == tvr::reg::kErrFeature);
    CHECK(read_reg(b, tvr::reg::kCntPixels) == 0);
  }
}
#endif
