// The frame run through the RTL: programs tvr_top over AXI4-Lite from a FrameConfig, serves
// its memory from the AddrUnit memory image, captures the pixel stream, reads the counters.
// One function per build of tvr_top (P = 4: sim_frame_p4, P = 1: sim_frame_p1, P = 8:
// sim_frame_p8); sim_frame() picks the one for cfg.lanes. Used by tvr-sim and by the image tests.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mem_model.h"
#include "tvr/base_plane.h"
#include "tvr/frame_config.h"
#include "tvr/regmap.h"
#include "tvr/volume.h"

namespace tvr_tb {

// A fault injected into a frame that runs before the measured one (tests/rtl/test_faults.cpp):
//   Abort     CTRL.ABORT written `at` cycles after START
//   MemHang   the memory stops answering at `at` and forgets what it was asked (the watchdog
//             must end the frame); it answers again, reset, once DONE is seen
//   MemPause  the memory stops answering at `at` for 1.5 x WATCHDOG cycles, then answers all
//             it was asked (the watchdog ends the frame, the abort drains the answers)
//   Reset     rst_ni at `at` (the memory drops what is in flight), then the core programmed again
struct SimFault {
  enum class Kind { Abort, MemHang, MemPause, Reset } kind = Kind::Abort;
  uint64_t at = 0;
};
struct SimFaultOutcome {
  bool before_end = true;   // the fault came while the frame ran (else it had ended by itself)
  uint32_t status = 0;      // STATUS once DONE (Reset: after the reset)
  uint64_t to_done = 0;     // cycles from the fault to DONE
  uint64_t to_quiet = 0;    // cycles from the fault to the last pixel on the stream
  uint64_t pixels = 0;      // pixels of the cut frame
};

struct SimOptions {
  MemOptions mem;
  double out_stall = 0.0;       // px_tready low with this probability per cycle
  uint64_t seed = 1;            // for the stream back-pressure (the memory has its own)
  uint64_t cycle_limit = 0;     // 0: derived from the frame size and the memory options
  std::string trace_path;       // FST trace when not empty
  uint64_t trace_start = 0, trace_cycles = 0;
  // Leaping render, a build with a brick map: the volume is written through vol_wr_* before
  // START (the core builds its brick map from the writes); else CTRL.SCAN before START when
  // scan_first, else the START scans by itself.
  bool volume_writes = true;
  bool scan_first = true;
  // After the frame, each volume in turn replaces the memory's contents (written through
  // vol_wr_* when volume_writes, else behind the core's back) and the frame runs again with no
  // CTRL.SCAN: the core alone decides whether its brick map still holds. The result is the
  // last frame's.
  std::vector<tvr::Volume> reloads;
  std::vector<tvr::RegWrite> extra_writes;  // after the configuration, before START
  std::vector<uint32_t> read_back;          // registers read after the writes, before START
  std::vector<SimFault> faults;             // each in a frame of its own, before the measured frame
  uint32_t watchdog = 0;                    // WATCHDOG, written with the configuration
  bool clear_faults = false;                // CTRL.CLEAR after the fault frames
  bool progress = false;        // a progress line on stderr while the frame runs (for a terminal)
};

// Counter registers in the order of the map (CNT_CYCLES .. CNT_PIXELS).
struct SimCounters {
  uint64_t cycles = 0, samples = 0, leaps = 0, leap_steps = 0, early_term = 0, bundles = 0;
  uint64_t stall_req = 0, stall_rsp = 0, stall_out = 0, pixels = 0;
};

struct SimResult {
  tvr::Image image;
  uint32_t status = 0;
  uint32_t error_code = 0;      // STATUS[15:8]
  SimCounters counters;
  uint64_t scan_cycles = 0;     // CTRL.SCAN to BRICKS_VALID (scan_first)
  uint64_t load_cycles = 0;     // the volume writes to BRICKS_VALID (volume_writes)
  uint64_t total_cycles = 0;    // since reset, with the register writes
  uint64_t cycle_limit = 0;
  uint64_t mem_requests = 0;
  size_t mem_max_in_flight = 0;
  std::vector<uint32_t> read_back;      // values of SimOptions::read_back
  std::vector<bool> read_back_slverr;   // ... and whether the read answered SLVERR
  std::vector<SimFaultOutcome> fault_outcomes;  // one per SimOptions::faults
  std::string failure;          // hang, protocol or memory error; empty when the run was clean
};

// Default cycle limit for a frame (rtl/README.md: a hang becomes an error).
uint64_t default_cycle_limit(const tvr::FrameConfig& cfg, const SimOptions& opt);

SimResult sim_frame(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt);
SimResult sim_frame_p4(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt);
SimResult sim_frame_p1(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt);
SimResult sim_frame_p8(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt);
// The reduced build (P = 1, the iCE40 board's core; library tvr_sim_lite).
SimResult sim_frame_lite(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt);

}  // namespace tvr_tb
