// tvr: the command line of the reference renderer. `tvr render SOURCE [flags]` renders a
// frame exactly as the core does; `tvr slice SOURCE [flags]` extracts a slice. Flags and exit
// codes: ref/README.md, "Usage". Twin: tb/tvr_sim.cpp (the same command line on the RTL).
// Renders with FastRenderer unless --engine model; --frames N renders a turntable with the
// prepared volume reused. `tvr view ...` runs the window, tvr-view (viewer/), with the same
// arguments.
#include <malloc.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "tvr/board_image.h"
#include "tvr/cli_options.h"
#include "tvr/fast_renderer.h"
#include "tvr/ideal.h"
#include "tvr/image_io.h"
#include "tvr/renderer.h"

namespace {

bool gray_mode(const tvr::FrameConfig& cfg) { return cfg.op == tvr::Op::Slice || (cfg.mode != tvr::Mode::Composite && !cfg.shade); }

tvr::ImageKind color_kind(const tvr::FrameConfig& cfg) {
  if (gray_mode(cfg)) return tvr::ImageKind::Gray8;
  return cfg.mode == tvr::Mode::Composite ? tvr::ImageKind::Rgba8 : tvr::ImageKind::Rgb8;
}

// Options only tvr has (tvr-sim renders on the RTL and compares with the stage model).
struct TvrOptions {
  bool fast = true;       // --engine fast|model
  bool psnr = false;      // --psnr
  int frames = 1;         // --frames N
  double azimuth_step = 0;  // --azimuth-step DEG
  std::string image;      // board-image --image FILE
  std::string regs;       // board-image --regs FILE
};

// PATTERN with one printf-style integer conversion (%d, %03d, ...) filled with n; a name
// without one is used as it is.
std::string frame_name(const std::string& pattern, int n) {
  const size_t p = pattern.find('%');
  if (p == std::string::npos) return pattern;
  size_t q = p + 1;
  while (q < pattern.size() && (std::isdigit(static_cast<unsigned char>(pattern[q])) != 0)) ++q;
  char buf[32];
  const std::string spec = pattern.substr(p, q - p) + "d";
  std::snprintf(buf, sizeof buf, spec.c_str(), n);
  return pattern.substr(0, p) + buf + pattern.substr(q + 1);
}

// A --frames pattern must have exactly one %d conversion (flags: a 0 and a width only).
void check_pattern(const std::string& flag, const std::string& pattern, int frames) {
  if (pattern.empty()) return;
  const size_t p = pattern.find('%');
  if (p == std::string::npos) {
    if (frames > 1) throw tvr::UsageError(flag + " '" + pattern + "' names one file for " + std::to_string(frames) +
                                          " frames: give a pattern such as frame-%03d.png");
    return;
  }
  size_t q = p + 1;
  while (q < pattern.size() && q - p <= 3 && (std::isdigit(static_cast<unsigned char>(pattern[q])) != 0)) ++q;
  if (q >= pattern.size() || pattern[q] != 'd' || pattern.find('%', q) != std::string::npos)
    throw tvr::UsageError(flag + " '" + pattern + "': the frame number must be one %d (e.g. %03d), and no other %");
}

void write_bytes(const std::string& path, const void* data, size_t n) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw tvr::Error(path + ": cannot write (" + std::strerror(errno) + ")");
  const bool ok = std::fwrite(data, 1, n, f) == n;
  if (std::fclose(f) != 0 || !ok) throw tvr::Error(path + ": write failed");
}

// `tvr board-image`: the ULX3S board's memory image of the volume (tvr's readers and
// window/level) and the register writes of --frames views, for scripts/tvr_host.py show.
int board_image_command(const tvr::CliOptions& o, const TvrOptions& t) {
  if (t.image.empty() && t.regs.empty()) throw tvr::UsageError("board-image: give --image FILE and/or --regs FILE");
  if (o.command != "board-image") throw tvr::UsageError("--image and --regs belong to board-image");
  const tvr::Volume vol = tvr::load_source(o);
  std::vector<tvr::FrameConfig> frames;
  for (int n = 0; n < t.frames; ++n) {
    tvr::CliOptions on = o;
    on.view = tvr::turntable_view(o, t.azimuth_step, n);
    frames.push_back(tvr::make_config(on, vol));
  }
  if (!t.image.empty()) {
    const std::vector<uint8_t> img = tvr::board_image(vol, frames[0].lanes);
    write_bytes(t.image, img.data(), img.size());
    const tvr::BoardBrickGrid g = tvr::board_brick_grid(vol, frames[0].lanes);
    std::printf("tvr: %s: %dx%dx%d as %ux%ux%u bricks of 8^3, %zu bytes\n", t.image.c_str(), vol.nx(), vol.ny(), vol.nz(),
                g.nbx, g.nby, g.nbz, img.size());
  }
  if (!t.regs.empty()) {
    const std::string text = tvr::register_file_text(frames);
    write_bytes(t.regs, text.data(), text.size());
    std::printf("tvr: %s: %d frame(s) of register writes\n", t.regs.c_str(), t.frames);
  }
  return 0;
}

void write_outputs(const tvr::CliOptions& o, const tvr::FrameConfig& cfg, const tvr::FrameResult& res, int n) {
  if (!o.out.empty()) tvr::write_image(frame_name(o.out, n), res.image, color_kind(cfg));
  if (!o.depth_out.empty()) tvr::write_image(frame_name(o.depth_out, n), res.image, tvr::ImageKind::Depth16);
  if (!o.base_plane_out.empty()) {
    const std::string name = frame_name(o.base_plane_out, n);
    if (cfg.mode == tvr::Mode::Average) {
      std::vector<uint16_t> mean(res.bp.px.size());
      for (size_t i = 0; i < mean.size(); ++i) mean[i] = res.bp.px[i].mean88;
      tvr::write_gray16(name, res.bp.w, res.bp.h, mean);
    } else {
      tvr::Image bp;
      bp.w = res.bp.w;
      bp.h = res.bp.h;
      for (const tvr::BpPixel& p : res.bp.px) {
        bp.rgba.push_back(p.rgba);
        bp.depth.push_back(p.depth);
      }
      tvr::write_image(name, bp, color_kind(cfg));
    }
  }
}

// CPU time of the process (every thread), ms: on a shared machine the frame's wall time also
// counts the time other programs had the cores.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

void print_stats(const tvr::FrameConfig& cfg, const tvr::FrameResult& res, const tvr::Volume& vol, double prepare_ms,
                 double frame_cpu_ms) {
  const tvr::FrameStats& s = res.stats;
  std::printf("volume         %dx%dx%d, spacing %g,%g,%g%s%s\n", vol.nx(), vol.ny(), vol.nz(), vol.spacing[0],
              vol.spacing[1], vol.spacing[2], vol.axis_map ? ", " : "",
              vol.axis_map ? tvr::describe(*vol.axis_map).c_str() : "");
  std::printf("image          %dx%d\n", res.image.w, res.image.h);
  if (cfg.op == tvr::Op::Render) {
    std::printf("base plane     %ux%u, P = %u, k axis %c%s\n", cfg.bp_w, cfg.bp_h, cfg.lanes, "xyz"[cfg.k_axis],
                cfg.k_dir ? " (descending)" : "");
    std::printf("bundles        %llu (%llu ended early)\n", (unsigned long long)s.bundles, (unsigned long long)s.early_term);
    std::printf("samples        %llu\n", (unsigned long long)s.samples);
    std::printf("bricks leaped  %llu (%llu steps)\n", (unsigned long long)s.leaps, (unsigned long long)s.leap_steps);
    std::printf("voxels visited %llu of %zu\n", (unsigned long long)s.voxels_visited, vol.size());
  }
  std::printf("time           %.2f ms (cpu %.2f ms)\n", s.ms, frame_cpu_ms);
  if (prepare_ms > 0) std::printf("prepare        %.2f ms (in the time above: brick map, volume layout)\n", prepare_ms);
}

int run(int argc, char** argv) {
  tvr::CliParser parser("tvr");
  parser.add_command("view", "an interactive window (tvr-view; its flags: tvr view --help)");
  parser.add_command("board-image", "the ULX3S board's memory image (--image) and frames' registers (--regs)");
  TvrOptions t;
  parser.add_option("--image", "FILE", "board-image: the volume as the board's SDRAM image (bricks of 8^3)",
                    [&t](const std::string& v) { t.image = v; });
  parser.add_option("--regs", "FILE", "board-image: the register writes of each frame (--frames views), for tvr_host.py",
                    [&t](const std::string& v) { t.regs = v; });
  parser.add_option("--engine", "fast|model", "render with the fast path (default) or the stage model", [&t](const std::string& v) {
    if (v != "fast" && v != "model") throw tvr::UsageError("--engine '" + v + "' is not fast or model");
    t.fast = v == "fast";
  });
  parser.add_switch("--psnr", "with --stats: also the PSNR against the float ideal render (seconds)", [&t] { t.psnr = true; });
  parser.add_option("--frames", "N", "render N views, the azimuth advanced by --azimuth-step each (--out frame-%03d.png)",
                    [&t](const std::string& v) { t.frames = int(tvr::parse_int("--frames", v, 1, 100000)); });
  parser.add_option("--azimuth-step", "DEG", "azimuth step between --frames views (default 0)",
                    [&t](const std::string& v) { t.azimuth_step = tvr::parse_real("--azimuth-step", v, -360, 360); });
  const tvr::CliOptions o = parser.parse(argc, argv);
  if (o.help) {
    std::cout << parser.usage();
    return 0;
  }
  check_pattern("--out", o.out, t.frames);
  check_pattern("--depth-out", o.depth_out, t.frames);
  check_pattern("--base-plane-out", o.base_plane_out, t.frames);
  if (t.frames > 1 && o.command == "slice") throw tvr::UsageError("--frames applies to render, not slice");
  if (t.psnr && !o.stats) throw tvr::UsageError("--psnr is a --stats line: give --stats too");
  if (o.command == "board-image" || !t.image.empty() || !t.regs.empty()) return board_image_command(o, t);

  // A frame allocates a few MB of planes, some on the pool's threads; kept in the heap they are
  // reused frame after frame, where glibc's defaults (mmap above 128 KB, the heap's top given
  // back above 128 KB free) can give fresh pages that the kernel zeroes (seen in profiles:
  // page clearing up to a tenth of the time).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  const tvr::Volume vol = tvr::load_source(o);
  std::unique_ptr<tvr::FastRenderer> fast;
  if (t.fast) fast = std::make_unique<tvr::FastRenderer>(vol, o.threads);
  const bool progress = t.frames > 1 && isatty(STDERR_FILENO) != 0;
  double prepared_ms = 0;
  for (int n = 0; n < t.frames; ++n) {
    tvr::CliOptions on = o;
    on.view = tvr::turntable_view(o, t.azimuth_step, n);
    const tvr::FrameConfig cfg = tvr::make_config(on, vol);
    const double cpu0 = cpu_ms();
    const tvr::FrameResult res = fast ? fast->render(cfg) : tvr::render_frame(cfg, vol, o.threads);
    const double frame_cpu_ms = cpu_ms() - cpu0;
    const double prepare_ms = fast ? fast->prepare_ms() - prepared_ms : 0;
    prepared_ms += prepare_ms;
    write_outputs(o, cfg, res, n);
    if (o.stats) {
      if (t.frames > 1) std::printf("frame          %d of %d, azimuth step %g\n", n, t.frames, t.azimuth_step * n);
      print_stats(cfg, res, vol, prepare_ms, frame_cpu_ms);
      if (t.psnr && cfg.op == tvr::Op::Render)
        std::printf("psnr vs ideal  %.2f dB\n", tvr::psnr(res.image, tvr::ideal_render(vol, on.view, o.render)));
      std::fflush(stdout);
    }
    if (progress) std::fprintf(stderr, "\rtvr: frame %d of %d", n + 1, t.frames);
  }
  if (progress) std::fprintf(stderr, "\n");
  return 0;
}

// Replaces this process with tvr-view: beside this program, else where the build put it, else
// on PATH. Returns only when none could be run.
int exec_viewer(char** argv) {
  std::string self(4096, '\0');
  const ssize_t n = readlink("/proc/self/exe", self.data(), self.size() - 1);
  std::vector<std::string> tries;
  if (n > 0) {
    self.resize(size_t(n));
    tries.push_back(self.substr(0, self.find_last_of('/') + 1) + "tvr-view");
  }
#ifdef TVR_VIEW_EXE
  tries.push_back(TVR_VIEW_EXE);
#endif
  for (const std::string& t : tries) execv(t.c_str(), argv);
  execvp("tvr-view", argv);
  std::cerr << "tvr: view: cannot run tvr-view (" << std::strerror(errno)
            << "); build it with `cmake --build build --target tvr-view`\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "view") return exec_viewer(argv);
  try {
    return run(argc, argv);
  } catch (const tvr::UsageError& e) {
    std::cerr << "tvr: " << e.what() << "\n(tvr --help lists the flags)\n";
    return 2;
  } catch (const tvr::Error& e) {
    std::cerr << "tvr: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tvr: internal error: " << e.what() << "\n";
    return 1;
  }
}
