// Whole-frame check shared by the image tests: a `tvr` command line -> FrameConfig (the
// shared parser), the frame through the RTL (tb/sim.h) and through the reference, compared
// pixel for pixel (rgba and depth).
#pragma once
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "compare.h"
#include "sim.h"
#include "tvr/cli_options.h"
#include "tvr/renderer.h"

struct FrameRun {
  tvr::FrameConfig cfg;
  tvr_tb::SimResult rtl;
  tvr::FrameResult ref;
};

inline FrameRun run_frame(std::vector<std::string> args, const tvr_tb::SimOptions& opt = {}) {
  args.push_back("--out");
  args.push_back("unused.png");  // the parser wants an output; nothing is written
  const tvr::CliOptions o = tvr::CliParser("tvr-sim").parse(args);
  const tvr::Volume vol = tvr::load_source(o);
  FrameRun run;
  run.cfg = tvr::make_config(o, vol);
  run.rtl = tvr_tb::sim_frame(run.cfg, vol, opt);
  run.ref = tvr::render_frame(run.cfg, vol, 2);
  std::string cmd;
  for (const auto& a : args) cmd += a + " ";
  INFO("tvr-sim " << cmd);
  REQUIRE(run.rtl.failure == "");
  REQUIRE(run.rtl.error_code == 0);
  const auto diff = tvr_tb::first_difference(run.rtl.image, run.ref.image);
  if (diff) {
    INFO("first difference at viewport (" << diff->x << ", " << diff->y << "): rtl rgba " << std::hex << diff->rtl_rgba
                                          << " depth " << diff->rtl_depth << ", ref rgba " << diff->ref_rgba << " depth "
                                          << diff->ref_depth);
    CHECK(tvr_tb::count_differences(run.rtl.image, run.ref.image) == 0);
  }
  CHECK(run.rtl.counters.pixels == uint64_t(run.cfg.out_w) * run.cfg.out_h);
  return run;
}
