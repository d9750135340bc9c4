// The testbench flags of tvr-sim and tvr-soak (sim_flags.h).
#include "sim_flags.h"

namespace tvr_tb {

void add_sim_flags(tvr::CliParser& parser, SimOptions& sim) {
  parser.add_option("--mem-latency", "N", "memory latency: responses 1+N cycles after the request (default 0)",
                    [&](const std::string& v) { sim.mem.latency = unsigned(tvr::parse_int("--mem-latency", v, 0, 100000)); });
  parser.add_option("--mem-jitter", "N", "extra random latency 0..N per request, in order per bank (default 0)",
                    [&](const std::string& v) { sim.mem.jitter = unsigned(tvr::parse_int("--mem-jitter", v, 0, 100000)); });
  parser.add_option("--mem-stall", "P", "probability a bank's ready is low in a cycle (default 0)",
                    [&](const std::string& v) { sim.mem.stall = tvr::parse_real("--mem-stall", v, 0.0, 0.95); });
  parser.add_option("--mem-bandwidth", "R", "requests accepted per cycle over all banks (default: no limit)",
                    [&](const std::string& v) { sim.mem.bandwidth = tvr::parse_real("--mem-bandwidth", v, 0.01, 64.0); });
  parser.add_option("--out-stall", "P", "probability px_tready is low in a cycle (default 0)",
                    [&](const std::string& v) { sim.out_stall = tvr::parse_real("--out-stall", v, 0.0, 0.95); });
  parser.add_option("--seed", "N", "seed of the random stalls and latencies (default 1)", [&](const std::string& v) {
    sim.mem.seed = uint64_t(tvr::parse_int("--seed", v, 0, 2147483647));
    sim.seed = sim.mem.seed + 1;
  });
  parser.add_option("--trace", "FILE.fst", "write an FST waveform", [&](const std::string& v) { sim.trace_path = v; });
  parser.add_option("--trace-start", "N", "first traced cycle (default 0)",
                    [&](const std::string& v) { sim.trace_start = uint64_t(tvr::parse_int("--trace-start", v, 0, 2147483647)); });
  parser.add_option("--trace-cycles", "N", "cycles to trace (default: all)",
                    [&](const std::string& v) { sim.trace_cycles = uint64_t(tvr::parse_int("--trace-cycles", v, 1, 2147483647)); });
  parser.add_option("--cycle-limit", "N", "cycles after START before a hang is declared (default: from the frame size)",
                    [&](const std::string& v) { sim.cycle_limit = uint64_t(tvr::parse_int("--cycle-limit", v, 1, 2147483647)); });
  parser.add_option("--abort-at", "N", "first a frame cut by CTRL.ABORT N cycles after its START (repeatable)",
                    [&](const std::string& v) {
                      sim.faults.push_back({SimFault::Kind::Abort, uint64_t(tvr::parse_int("--abort-at", v, 1, 2147483647))});
                    });
  parser.add_switch("--host-scan", "CTRL.SCAN before START (default: the volume written through vol_wr_*, the "
                    "core builds its brick map from the writes)", [&] { sim.volume_writes = false; });
  parser.add_switch("--core-scan", "neither: the core scans the bricks itself after START",
                    [&] { sim.volume_writes = false; sim.scan_first = false; });
}

}  // namespace tvr_tb
