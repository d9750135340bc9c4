// tvr-sim: the `tvr` command line run on the RTL. `tvr-sim render|slice SOURCE [tvr flags]
// [testbench flags]` builds the FrameConfig with the reference, programs the Verilated
// tvr_top through AXI4-Lite, serves its memory banks, captures the pixel stream, renders the
// reference in the same process and compares pixel for pixel (rgba and depth). Prints the
// cycles, samples per cycle and every counter. Exit 0: identical; 1: mismatch, hang or error;
// 2: command-line error. Twin: ref/cli/tvr.cpp. Flags: tb/README.md.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "compare.h"
#include "sim.h"
#include "sim_flags.h"
#include "tvr/cli_options.h"
#include "tvr/image_io.h"
#include "tvr/regmap.h"
#include "tvr/renderer.h"

#ifndef TVR_SIM_LANES
#error "TVR_SIM_LANES (the build's P) must be defined"
#endif

namespace {

#ifdef TVR_SIM_LITE
const char* kProgram = "tvr-sim-lite";
#else
const char* kProgram = TVR_SIM_LANES == 4 ? "tvr-sim" : TVR_SIM_LANES == 8 ? "tvr-sim-p8" : "tvr-sim-p1";
#endif

std::string stem_of(const std::string& out) {
  const size_t slash = out.find_last_of('/'), dot = out.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) return out.substr(0, dot);
  return out;
}

tvr::ImageKind color_kind(const tvr::FrameConfig& cfg) {
  if (cfg.op == tvr::Op::Slice || (cfg.mode != tvr::Mode::Composite && !cfg.shade)) return tvr::ImageKind::Gray8;
  return cfg.mode == tvr::Mode::Composite ? tvr::ImageKind::Rgba8 : tvr::ImageKind::Rgb8;
}

void dump_registers(const std::string& path, const tvr::FrameConfig& cfg) {
  std::ofstream f(path);
  if (!f) throw tvr::Error(path + ": cannot write the register dump");
  f << "# tvr register writes for one frame: ADDR DATA (hex), in order; the last line starts it\n";
  char line[64];
  for (const auto& w : tvr::register_writes(cfg)) {
    std::snprintf(line, sizeof line, "0x%03x 0x%08x", w.addr, w.data);
    f << line << "  # " << tvr::register_name(w.addr) << "\n";
  }
  std::snprintf(line, sizeof line, "0x%03x 0x%08x", tvr::reg::kCtrl, tvr::reg::kCtrlStart);
  f << line << "  # CTRL START\n";
  if (!f) throw tvr::Error(path + ": write failed");
}

void print_counters(const tvr_tb::SimResult& r, const tvr::FrameStats& ref, bool render) {
  const auto& c = r.counters;
  std::printf("%-16s %12s %12s\n", "counter", "rtl", "ref");
  auto row = [](const char* n, uint64_t v, long long refv) {
    if (refv >= 0) std::printf("%-16s %12llu %12lld\n", n, (unsigned long long)v, refv);
    else std::printf("%-16s %12llu %12s\n", n, (unsigned long long)v, "-");
  };
  row("cycles", c.cycles, -1);
  row("samples", c.samples, render ? (long long)ref.samples : -1);
  row("leaps", c.leaps, render ? (long long)ref.leaps : -1);
  row("leap_steps", c.leap_steps, render ? (long long)ref.leap_steps : -1);
  row("early_term", c.early_term, render ? (long long)ref.early_term : -1);
  row("bundles", c.bundles, render ? (long long)ref.bundles : -1);
  row("stall_req", c.stall_req, -1);
  row("stall_rsp", c.stall_rsp, -1);
  row("stall_out", c.stall_out, -1);
  row("pixels", c.pixels, -1);
  std::printf("samples/cycle    %12.3f\n", c.cycles ? double(c.samples) / double(c.cycles) : 0.0);
  if (r.scan_cycles) std::printf("brick scan       %12llu cycles (before START)\n", (unsigned long long)r.scan_cycles);
  if (r.load_cycles)
    std::printf("volume writes    %12llu cycles (before START; the brick map built from them)\n",
                (unsigned long long)r.load_cycles);
  std::printf("memory           %12llu requests, at most %zu in flight per bank\n",
              (unsigned long long)r.mem_requests, r.mem_max_in_flight);
}

// Where a viewport pixel comes from: the base-plane column/row (render) or the voxel (slice).
void explain_pixel(const tvr::FrameConfig& cfg, const tvr::FrameResult& ref, int x, int y) {
  if (cfg.op == tvr::Op::Slice) {
    long long q[3];
    for (int a = 0; a < 3; ++a)
      q[a] = (int64_t(cfg.slice_o[a]) + int64_t(x) * cfg.slice_s[a] + int64_t(y) * cfg.slice_t[a] + 32768) >> 16;
    std::printf("  from voxel (x, y, z) = (%lld, %lld, %lld) (nearest)\n", q[0], q[1], q[2]);
    return;
  }
  const int64_t u = int64_t(cfg.warp_t[0]) + int64_t(cfg.warp_m[0]) * x + int64_t(cfg.warp_m[1]) * y;
  const int64_t v = int64_t(cfg.warp_t[1]) + int64_t(cfg.warp_m[2]) * x + int64_t(cfg.warp_m[3]) * y;
  const long long col = (u + 32768) >> 16, row = (v + 32768) >> 16;
  std::printf("  from base-plane column %lld, row %lld (ray i = %lld, j = %lld)\n", col, row, col + cfg.i0, row + cfg.j0);
  if (col >= 0 && row >= 0 && col < ref.bp.w && row < ref.bp.h) {
    const tvr::BpPixel& p = ref.bp.at(int(col), int(row));
    std::printf("  ref base-plane pixel: rgba 0x%08x depth %u hit (a, b, k) = (%u, %u, %u)\n", p.rgba, p.depth, p.hit_a,
                p.hit_b, p.hit_k);
  }
}

int run(int argc, char** argv) {
  tvr_tb::SimOptions sim;
  std::string dump_regs;
  bool no_compare = false;
  tvr::CliParser parser(kProgram);
  tvr_tb::add_sim_flags(parser, sim);
  parser.add_option("--dump-regs", "FILE", "write the frame's register writes (ADDR DATA per line) and go on",
                    [&](const std::string& v) { dump_regs = v; });
  parser.add_switch("--no-compare", "run only the RTL (no reference render, no comparison)", [&] { no_compare = true; });

  const tvr::CliOptions o = parser.parse(argc, argv);
  sim.progress = isatty(STDERR_FILENO);  // quiet in a log
  if (o.help) {
    std::cout << parser.usage();
    return 0;
  }
  if (o.render.lanes != TVR_SIM_LANES)
    throw tvr::UsageError("--lanes " + std::to_string(o.render.lanes) + ": " + kProgram + " is built for P = " +
                          std::to_string(TVR_SIM_LANES) + " (tvr-sim is P = 4, tvr-sim-p1 P = 1, tvr-sim-p8 P = 8)");
  const tvr::Volume vol = tvr::load_source(o);
  const tvr::FrameConfig cfg = tvr::make_config(o, vol);
  if (cfg.lanes != TVR_SIM_LANES)
    throw tvr::UsageError(std::string(kProgram) + " is built for P = " + std::to_string(TVR_SIM_LANES) + ", the frame is for P = " +
                          std::to_string(cfg.lanes));
  if (!dump_regs.empty()) dump_registers(dump_regs, cfg);

  const bool render = cfg.op == tvr::Op::Render;
  std::printf("%s: %s %s, %dx%dx%d, P = %u, %ux%u", kProgram, o.command.c_str(), vol.name.c_str(), vol.nx(), vol.ny(),
              vol.nz(), cfg.lanes, cfg.out_w, cfg.out_h);
  if (render) std::printf(", base plane %ux%u, k axis %c%s", cfg.bp_w, cfg.bp_h, "xyz"[cfg.k_axis], cfg.k_dir ? "-" : "+");
  std::printf("\n");

#ifdef TVR_SIM_LITE
  const tvr_tb::SimResult r = tvr_tb::sim_frame_lite(cfg, vol, sim);
#else
  const tvr_tb::SimResult r = tvr_tb::sim_frame(cfg, vol, sim);
#endif
  tvr::FrameResult ref;
  if (!no_compare) ref = tvr::render_frame(cfg, vol, o.threads);
  print_counters(r, ref.stats, render && !no_compare);

  const std::string stem = stem_of(o.out.empty() ? std::string(kProgram) : o.out);
  if (!r.failure.empty()) {
    std::fprintf(stderr, "%s: FAIL: %s\n", kProgram, r.failure.c_str());
    if (!r.image.rgba.empty()) tvr::write_image(stem + "-rtl.png", r.image, color_kind(cfg));
    return 1;
  }
  if (r.status & tvr::reg::kStatusError) {
    std::fprintf(stderr, "%s: FAIL: the core ended the frame with error code %u\n", kProgram, r.error_code);
#ifdef TVR_SIM_LITE
    std::fprintf(stderr, "%s: the reduced core has no shading, slices, leaping or bilinear warp (use --no-leap "
                 "--warp nearest), dims up to %u and base planes up to %ux%u (--downsample fits a volume)\n",
                 kProgram, 1u << TVR_LITE_MAX_DIM_LOG2, TVR_LITE_MAX_BP, TVR_LITE_MAX_BP);
#endif
    return 1;
  }
  if (!o.out.empty()) tvr::write_image(o.out, r.image, color_kind(cfg));
  if (!o.depth_out.empty()) tvr::write_image(o.depth_out, r.image, tvr::ImageKind::Depth16);
  if (no_compare) {
    std::printf("%s: RTL frame done (not compared)\n", kProgram);
    return 0;
  }
  const auto diff = tvr_tb::first_difference(r.image, ref.image);
  if (!diff) {
    std::printf("%s: PASS: RTL image == reference image (%dx%d, rgba and depth)\n", kProgram, r.image.w, r.image.h);
    return 0;
  }
  const size_t n = tvr_tb::count_differences(r.image, ref.image);
  tvr::write_image(stem + "-rtl.png", r.image, tvr::ImageKind::Rgba8);
  tvr::write_image(stem + "-ref.png", ref.image, tvr::ImageKind::Rgba8);
  tvr::write_image(stem + "-diff.png", tvr_tb::diff_image(r.image, ref.image), tvr::ImageKind::Rgb8);
  std::fprintf(stderr, "%s: FAIL: %zu of %d pixels differ; first at viewport (%d, %d): rtl rgba 0x%08x depth %u, ref rgba 0x%08x depth %u\n",
               kProgram, n, r.image.w * r.image.h, diff->x, diff->y, diff->rtl_rgba, diff->rtl_depth, diff->ref_rgba,
               diff->ref_depth);
  explain_pixel(cfg, ref, diff->x, diff->y);
  std::fprintf(stderr, "%s: wrote %s-rtl.png, %s-ref.png, %s-diff.png\n", kProgram, stem.c_str(), stem.c_str(), stem.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const tvr::UsageError& e) {
    std::cerr << kProgram << ": " << e.what() << "\n(" << kProgram << " --help lists the flags)\n";
    return 2;
  } catch (const tvr::Error& e) {
    std::cerr << kProgram << ": error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << kProgram << ": internal error: " << e.what() << "\n";
    return 1;
  }
}
