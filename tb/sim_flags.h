// The testbench's own command-line flags (memory latency, jitter, stalls, bandwidth, output
// stalls, seed, trace, cycle limit, core scan), registered on a tvr::CliParser. Shared by
// tvr-sim and tvr-soak, so a soak frame replays with the same flags on tvr-sim.
#pragma once
#include "sim.h"
#include "tvr/cli_options.h"

namespace tvr_tb {

// Adds the flags of tb/README.md ("tvr-sim") that set `sim`; `sim` must outlive the parse.
void add_sim_flags(tvr::CliParser& parser, SimOptions& sim);

}  // namespace tvr_tb
