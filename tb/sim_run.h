// SimRun<Model>: one frame through a Verilated tvr_top (sim.h). The testbench pieces:
// memory model (mem_model.h), AXI4-Lite driver (axil_write/axil_read), stream capture with
// back-pressure and protocol checks, trace window (harness.h). Included once per build.
#pragma once
#include <cstdio>
#include <random>
#include <sstream>

#include "bits.h"
#include "harness.h"
#include "sim.h"
#include "tvr/addr_unit.h"
#include "tvr/error.h"

namespace tvr_tb {

template <class Model, int Lanes, int MemAddrW>
class SimRun {
 public:
  SimRun(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt)
      : cfg_(cfg), opt_(opt), mem_(memory_image(cfg, vol), opt.mem), rng_(opt.seed ^ 0x5bd1e995) {
    if (!opt.trace_path.empty()) h_.open_trace(opt.trace_path, opt.trace_start, opt.trace_cycles);
    limit_ = opt.cycle_limit ? opt.cycle_limit : default_cycle_limit(cfg, opt);
  }

  // The volume as the memory holds it for this build, whatever the (maybe bad) registers say.
  static std::vector<std::vector<uint8_t>> memory_image(const tvr::FrameConfig& cfg, const tvr::Volume& vol) {
    tvr::FrameConfig layout = cfg;
    layout.lanes = Lanes;
    layout.stride_y = (uint32_t(vol.nx()) + Lanes - 1) / Lanes;
    layout.stride_z = layout.stride_y * uint32_t(vol.ny());
    layout.k_axis = std::min<uint32_t>(cfg.k_axis, 2);
    return tvr::AddrUnit(layout).memory_image(vol);
  }

  SimResult run() {
    SimResult r;
    r.cycle_limit = limit_;
    auto& t = h_.top();
    t.s_axil_awvalid = t.s_axil_wvalid = t.s_axil_arvalid = 0;
    t.s_axil_bready = t.s_axil_rready = 0;
    t.s_axil_wstrb = 0xF;
    t.mem_req_ready_i = 0;
    t.mem_rsp_valid_i = 0;
    t.vol_wr_valid_i = 0;
    t.vol_wr_be_i = 0;
    t.px_tready_i = 0;
    h_.reset();
    try {
      program();
      for (uint32_t a : opt_.read_back) {
        bool slverr = false;
        r.read_back.push_back(axil_read(a, &slverr));
        r.read_back_slverr.push_back(slverr);
      }
      // A leaping frame needs the brick map: built from the volume writes where the core has
      // leaping, else by CTRL.SCAN (which a core without leaping refuses with error 8).
      const bool wants_map = cfg_.op == tvr::Op::Render && cfg_.leap;
      const bool leaping = wants_map && (features_ & tvr::reg::kFeatureLeap);
      auto load_map = [&] {
        if (leaping && opt_.volume_writes && cfg_.validate().empty()) write_volume();
        else if (wants_map && opt_.scan_first) scan();
      };
      load_map();
      for (const SimFault& f : opt_.faults) {
        if (!failure_.empty()) break;
        r.fault_outcomes.push_back(fault_frame(f));
        if (f.kind == SimFault::Kind::Reset) {
          program();
          load_map();
        }
      }
      if (opt_.clear_faults) axil_write(tvr::reg::kCtrl, tvr::reg::kCtrlClear);
      pixels_.clear();
      frame(r);
      for (const tvr::Volume& v : opt_.reloads) {
        if (!failure_.empty()) break;
        mem_.replace(memory_image(cfg_, v));
        if (leaping && opt_.volume_writes && cfg_.validate().empty()) write_volume();
        pixels_.clear();
        frame(r);
      }
    } catch (const tvr::Error& e) {
      fail(e.what());
    }
    r.scan_cycles = scan_cycles_;
    r.load_cycles = load_cycles_;
    r.total_cycles = h_.cycle();
    r.mem_requests = mem_.requests();
    r.mem_max_in_flight = mem_.max_in_flight();
    if (!mem_.error().empty() && failure_.empty()) failure_ = mem_.error();
    r.image.w = int(cfg_.out_w);
    r.image.h = int(cfg_.out_h);
    const size_t n = size_t(cfg_.out_w) * cfg_.out_h;
    if (r.error_code == 0 && failure_.empty() && pixels_.size() != n)
      fail("stream: " + std::to_string(pixels_.size()) + " pixels, expected " + std::to_string(n));
    r.image.rgba.assign(n, 0);
    r.image.depth.assign(n, tvr::kNoDepth);
    for (size_t i = 0; i < std::min(n, pixels_.size()); ++i) {
      r.image.rgba[i] = uint32_t(pixels_[i]);
      r.image.depth[i] = uint16_t(pixels_[i] >> 32);
    }
    r.failure = failure_;
    return r;
  }

 private:
  // ID, PARAMS, FEATURES, the configuration and LUTs, the extra writes, WATCHDOG.
  void program() {
    check_id();
    for (const auto& w : tvr::register_writes(cfg_)) axil_write(w.addr, w.data);
    for (const auto& w : opt_.extra_writes) axil_write(w.addr, w.data, /*allow_error=*/true);
    if (opt_.watchdog) axil_write(tvr::reg::kWatchdog, opt_.watchdog);
  }

  // A frame cut by a fault (SimFault); its pixels are dropped.
  SimFaultOutcome fault_frame(const SimFault& f) {
    using K = SimFault::Kind;
    auto& t = h_.top();
    SimFaultOutcome o;
    pixels_.clear();
    axil_write(tvr::reg::kCtrl, tvr::reg::kCtrlStart);
    const uint64_t t0 = h_.cycle();
    while (h_.cycle() - t0 < f.at && !t.irq_o) cycle();
    if (t.irq_o) {
      o.before_end = false;
      for (int i = 0; i < 4; ++i) cycle();
      o.status = axil_read(tvr::reg::kStatus);
      o.pixels = pixels_.size();
      pixels_.clear();
      return o;
    }
    const uint64_t tf = h_.cycle();
    cut_ = true;
    if (f.kind == K::Reset) {
      mem_.drop_in_flight();
      h_.reset();
      mem_wait_ = 0;
      px_wait_ = false;
      cut_ = false;
      o.pixels = pixels_.size();
      pixels_.clear();
      o.status = axil_read(tvr::reg::kStatus);
      return o;
    }
    if (f.kind == K::Abort) axil_write(tvr::reg::kCtrl, tvr::reg::kCtrlAbort);
    else mem_.hang(true);
    size_t seen = pixels_.size();
    uint64_t quiet = h_.cycle();
    while (!t.irq_o) {
      if (h_.cycle() - tf > limit_) {
        fail("hang: no DONE after the fault within " + std::to_string(limit_) + " cycles");
        break;
      }
      if (f.kind == K::MemPause && mem_.hung() && h_.cycle() - tf >= 3 * uint64_t(opt_.watchdog) / 2) mem_.hang(false);
      cycle();
      if (pixels_.size() != seen) seen = pixels_.size(), quiet = h_.cycle();
    }
    o.to_done = h_.cycle() - tf;
    o.to_quiet = quiet - tf;
    mem_.hang(false);  // a pause may outlast a frame that needed no more reads
    if (f.kind == K::MemHang) mem_.drop_in_flight();
    for (int i = 0; i < 4; ++i) cycle();
    if (pixels_.size() != seen) fail("pixel stream: a pixel after the cut frame's DONE");
    o.status = axil_read(tvr::reg::kStatus);
    o.pixels = pixels_.size();
    cut_ = false;
    px_wait_ = false;
    pixels_.clear();
    return o;
  }

  // START, the pixel stream until DONE, STATUS and the counters.
  void frame(SimResult& r) {
    auto& t = h_.top();
    const uint64_t start = h_.cycle();
    axil_write(tvr::reg::kCtrl, tvr::reg::kCtrlStart);
    const size_t frame_pixels = size_t(cfg_.out_w) * cfg_.out_h;
    while (!t.irq_o) {
      if (opt_.progress && ((h_.cycle() - start) & 0x3FFFF) == 0)
        std::fprintf(stderr, "\r  %.1f M cycles, %.1f M voxel reads, %zu of %zu pixels out (%.0f %%)\033[K",
                     (h_.cycle() - start) / 1e6, mem_.requests() / 1e6, pixels_.size(), frame_pixels,
                     100.0 * double(pixels_.size()) / double(frame_pixels));
      if (h_.cycle() - start > limit_) {
        fail("hang: no DONE within the cycle limit of " + std::to_string(limit_) + " cycles (override with --cycle-limit)");
        break;
      }
      cycle();
    }
    if (opt_.progress) std::fprintf(stderr, "\r\033[K");
    for (int i = 0; i < 4; ++i) cycle();  // a pixel after DONE would be an error
    r.status = axil_read(tvr::reg::kStatus);
    r.error_code = tvr::reg::status_error_code(r.status);
    uint64_t* c = &r.counters.cycles;
    for (uint32_t a = tvr::reg::kCntCycles, i = 0; a <= tvr::reg::kCntPixels; a += 4, ++i) c[i] = axil_read(a);
  }

  // The volume written in flat order, one word (P banks) per cycle, as whoever fills the
  // memory shows the core its writes; then BRICKS_VALID must follow within a few cycles.
  void write_volume() {
    auto& t = h_.top();
    const uint64_t t0 = h_.cycle();
    const auto& banks = mem_.contents();
    const uint64_t words = uint64_t(cfg_.stride_z) * cfg_.dims[2];  // a valid configuration's
    for (uint64_t w = 0; w < words; ++w) {
      t.vol_wr_valid_i = 1;
      t.vol_wr_addr_i = uint32_t(w);
      t.vol_wr_be_i = (1u << Lanes) - 1;
      for (int p = 0; p < Lanes; ++p) set_bits(t.vol_wr_data_i, p * 8, 8, w < banks[p].size() ? banks[p][w] : 0);
      cycle();
    }
    t.vol_wr_valid_i = 0;
    for (int i = 0; i < 8; ++i) cycle();
    const uint32_t s = axil_read(tvr::reg::kStatus);
    if (!(s & tvr::reg::kStatusBricksValid))
      throw tvr::Error("volume writes: BRICKS_VALID is not set after the whole volume was written (STATUS " + hex(s) + ")");
    load_cycles_ = h_.cycle() - t0;
  }

  void fail(const std::string& what) {
    if (failure_.empty()) failure_ = what + " (cycle " + std::to_string(h_.cycle()) + ")";
  }

  // One clock cycle: memory, stream, AXI handshakes sampled before the edge.
  void cycle() {
    auto& t = h_.top();
    const uint64_t cyc = h_.cycle();
    mem_.begin_cycle(cyc);
    const uint32_t rsp = mem_.rsp_valid();
    t.mem_rsp_valid_i = rsp;
    for (int p = 0; p < Lanes; ++p) set_bits(t.mem_rsp_data_i, p * 8, 8, mem_.rsp_data(p));
    t.px_tready_i = opt_.out_stall > 0 ? !std::bernoulli_distribution(opt_.out_stall)(rng_) : 1;
    h_.eval_low();
    const uint32_t valid = uint32_t(t.mem_req_valid_o);
    t.mem_req_ready_i = mem_.ready(valid);
    h_.eval_low();

    // memory requests
    const uint32_t fire = valid & uint32_t(t.mem_req_ready_i);
    for (int p = 0; p < Lanes; ++p) addr_[p] = uint32_t(get_bits(t.mem_req_addr_o, p * MemAddrW, MemAddrW));
    for (int p = 0; p < Lanes; ++p) {
      // (a hung memory sees nothing: the core may give up the request it stalls)
      if (!mem_.hung() && (mem_wait_ >> p & 1u) && (!(valid >> p & 1u) || addr_[p] != wait_addr_[p]))
        fail("memory port: bank " + std::to_string(p) + " request changed before it was accepted");
      wait_addr_[p] = addr_[p];
    }
    mem_wait_ = valid & ~fire;

    // pixel stream
    const uint64_t px = uint64_t(t.px_tdata_o) | (uint64_t(t.px_tuser_o) << 48) | (uint64_t(t.px_tlast_o) << 49);
    // (a cut frame's stream may stop mid-beat, as at a reset)
    if (!cut_ && px_wait_ && (!t.px_tvalid_o || px != px_wait_data_)) fail("pixel stream: beat changed before it was accepted");
    px_wait_ = t.px_tvalid_o && !t.px_tready_i;
    px_wait_data_ = px;
    if (t.px_tvalid_o && t.px_tready_i) take_pixel(t.px_tdata_o, t.px_tuser_o, t.px_tlast_o);

    // AXI4-Lite
    aw_fire_ = t.s_axil_awvalid && t.s_axil_awready;
    w_fire_ = t.s_axil_wvalid && t.s_axil_wready;
    b_fire_ = t.s_axil_bvalid && t.s_axil_bready;
    bresp_ = t.s_axil_bresp;
    ar_fire_ = t.s_axil_arvalid && t.s_axil_arready;
    r_fire_ = t.s_axil_rvalid && t.s_axil_rready;
    rdata_ = t.s_axil_rdata;
    rresp_ = t.s_axil_rresp;

    h_.edge();
    mem_.edge(fire, addr_, rsp);
  }

  void take_pixel(uint64_t data, bool sof, bool eol) {
    const size_t i = pixels_.size();
    const uint32_t w = cfg_.out_w;
    if (i >= size_t(w) * cfg_.out_h) {
      fail("pixel stream: more than the " + std::to_string(size_t(w) * cfg_.out_h) + " pixels of the frame");
      return;
    }
    if (sof != (i == 0)) fail("pixel stream: tuser " + std::to_string(sof) + " on pixel " + std::to_string(i));
    if (eol != (i % w == w - 1)) fail("pixel stream: tlast " + std::to_string(eol) + " on pixel " + std::to_string(i));
    pixels_.push_back(data);
  }

  void axil_write(uint32_t addr, uint32_t data, bool allow_error = false) {
    auto& t = h_.top();
    t.s_axil_awaddr = addr;
    t.s_axil_wdata = data;
    t.s_axil_awvalid = t.s_axil_wvalid = 1;
    bool aw = true, w = true;
    const uint64_t t0 = h_.cycle();
    while (aw || w) {
      cycle();
      if (aw_fire_) aw = false, t.s_axil_awvalid = 0;
      if (w_fire_) w = false, t.s_axil_wvalid = 0;
      timeout(t0, addr, "write");
    }
    t.s_axil_bready = 1;
    do {
      cycle();
      timeout(t0, addr, "write response");
    } while (!b_fire_);
    t.s_axil_bready = 0;
    if (bresp_ != 0 && !allow_error)
      throw tvr::Error("AXI4-Lite: write of " + hex(data) + " to " + name(addr) + " answered SLVERR");
  }

  uint32_t axil_read(uint32_t addr, bool* slverr = nullptr) {
    auto& t = h_.top();
    t.s_axil_araddr = addr;
    t.s_axil_arvalid = 1;
    const uint64_t t0 = h_.cycle();
    do {
      cycle();
      timeout(t0, addr, "read");
    } while (!ar_fire_);
    t.s_axil_arvalid = 0;
    t.s_axil_rready = 1;
    do {
      cycle();
      timeout(t0, addr, "read data");
    } while (!r_fire_);
    t.s_axil_rready = 0;
    if (slverr) *slverr = rresp_ != 0;
    else if (rresp_ != 0) throw tvr::Error("AXI4-Lite: read of " + name(addr) + " answered SLVERR");
    return rdata_;
  }

  void timeout(uint64_t t0, uint32_t addr, const char* what) {
    if (h_.cycle() - t0 > 1000) throw tvr::Error(std::string("AXI4-Lite: ") + what + " of " + name(addr) + " not answered in 1000 cycles");
  }

  void check_id() {
    const uint32_t id = axil_read(tvr::reg::kId);
    if (id != tvr::reg::kIdValue) throw tvr::Error("ID register reads " + hex(id) + ", expected " + hex(tvr::reg::kIdValue));
    const uint32_t params = axil_read(tvr::reg::kParams);
    if ((params & 0xF) != uint32_t(Lanes))
      throw tvr::Error("PARAMS says P = " + std::to_string(params & 0xF) + ", the testbench was built for " + std::to_string(Lanes));
    features_ = axil_read(tvr::reg::kFeatures);
  }

  void scan() {
    const uint64_t t0 = h_.cycle();
    axil_write(tvr::reg::kCtrl, tvr::reg::kCtrlScan);
    for (;;) {
      for (int i = 0; i < 16; ++i) cycle();
      const uint32_t s = axil_read(tvr::reg::kStatus);
      if (s & tvr::reg::kStatusBricksValid) break;
      if (s & tvr::reg::kStatusError) throw tvr::Error("brick scan ended with error code " + std::to_string(tvr::reg::status_error_code(s)));
      if (h_.cycle() - t0 > limit_) throw tvr::Error("hang: the brick scan did not end within " + std::to_string(limit_) + " cycles");
    }
    scan_cycles_ = h_.cycle() - t0;
  }

  static std::string hex(uint32_t v) {
    std::ostringstream s;
    s << "0x" << std::hex << v;
    return s.str();
  }
  static std::string name(uint32_t addr) {
    const std::string n = tvr::register_name(addr);
    return n.empty() ? hex(addr) : n + " (" + hex(addr) + ")";
  }

  const tvr::FrameConfig& cfg_;
  SimOptions opt_;
  Harness<Model> h_;
  MemModel mem_;
  std::mt19937_64 rng_;
  uint64_t limit_ = 0;
  std::vector<uint32_t> addr_ = std::vector<uint32_t>(Lanes, 0), wait_addr_ = std::vector<uint32_t>(Lanes, 0);
  uint32_t mem_wait_ = 0;
  bool px_wait_ = false;
  bool cut_ = false;  // a fault cuts the frame
  uint64_t px_wait_data_ = 0;
  std::vector<uint64_t> pixels_;
  bool aw_fire_ = false, w_fire_ = false, b_fire_ = false, ar_fire_ = false, r_fire_ = false;
  uint32_t bresp_ = 0, rresp_ = 0, rdata_ = 0;
  uint64_t scan_cycles_ = 0, load_cycles_ = 0;
  uint32_t features_ = 0;
  std::string failure_;
};

}  // namespace tvr_tb
