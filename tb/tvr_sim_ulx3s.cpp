// tvr-sim-ulx3s: the ULX3S system (rtl/board/tvr_board_sdram_system.sv: UART bridge, core,
// volume in SDRAM through the brick cache, double frame buffer, DVI) simulated whole, at the
// clocks of the bitstream (tvr_board_ulx3s_dvi.sv's PLL: core and SDRAM 20.833 MHz, pixel 25 MHz,
// TMDS shift 125 MHz). `tvr-sim-ulx3s render SOURCE [tvr flags] [--out FILE.png]`:
//   - the SDRAM pins drive tb/sdram_model.h (data-sheet timings; any fault fails the run);
//   - the UART pins are a pseudo-terminal driven by scripts/tvr_host.py `show` (the host's own
//     protocol code), which loads the memory image (tvr::board_image, as `tvr board-image`
//     writes it) and the frame's registers, scans, starts and waits for the frame;
//   - the TMDS pins are cut into symbols and frames by tb/tmds.h; once the frame has been
//     handed to the display, the next whole frames on screen are decoded and the viewport
//     (centred on 640x480) is compared pixel for pixel with the reference's rgb (and the rest
//     of the screen must be black).
// Prints the core cycles of the frame, fps at the core clock, SDRAM bytes read for it and the
// cache's fills. Exit 0: equal; 1: mismatch, SDRAM fault, host error, hang; 2: usage.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "Vboard_ulx3s.h"
#include "sdram_model.h"
#include "tmds.h"
#include "tvr/board_image.h"
#include "tvr/cli_options.h"
#include "tvr/image_io.h"
#include "tvr/regmap.h"
#include "tvr/renderer.h"
#include "tvr/slice.h"

#ifndef TVR_ULX3S_CLKS_PER_BIT
#error "TVR_ULX3S_CLKS_PER_BIT (the model's UART clocks per bit) must be defined"
#endif

namespace {

const char* kProgram = "tvr-sim-ulx3s";
// Clock periods in ps (tvr_board_ulx3s_dvi.sv: VCO 625 MHz / 30, / 25, / 5).
constexpr int64_t kCorePs = 48000, kPixelPs = 40000, kShiftPs = 8000;
constexpr double kCoreMhz = 1e6 / double(kCorePs);
constexpr int kScreenW = 640, kScreenH = 480;

struct Options {
  std::string host = TVR_SOURCE_DIR "/scripts/tvr_host.py";
  bool preload = false;        // the image written into the SDRAM model, not over the UART
  double max_ms = 0;           // simulated time limit (0: from the image size)
  std::string keep_dir;        // keep the image and register files here
};

std::string temp_dir() {
  char tmpl[] = "/tmp/tvr-sim-ulx3s-XXXXXX";
  if (!mkdtemp(tmpl)) throw tvr::Error("cannot make a temporary folder");
  return tmpl;
}

void write_file(const std::string& path, const void* data, size_t n) {
  std::ofstream f(path, std::ios::binary);
  f.write(static_cast<const char*>(data), std::streamsize(n));
  if (!f) throw tvr::Error(path + ": write failed");
}

// The host script on the slave side of a pseudo-terminal; the simulation owns the master.
struct Host {
  int master = -1, slave = -1;
  pid_t pid = -1;
  int status = 0;
  bool exited = false;

  void start(const std::vector<std::string>& args) {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) throw tvr::Error("no pseudo-terminal");
    const std::string dev = ptsname(master);
    slave = open(dev.c_str(), O_RDWR | O_NOCTTY);  // held open: the master never sees a hang-up
    if (slave < 0) throw tvr::Error(dev + ": cannot open");
    termios t{};
    tcgetattr(slave, &t);
    cfmakeraw(&t);
    tcsetattr(slave, TCSANOW, &t);
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    std::vector<std::string> argv = {"python3", args[0], "--port", dev};
    argv.insert(argv.end(), args.begin() + 1, args.end());
    pid = fork();
    if (pid < 0) throw tvr::Error("fork failed");
    if (pid == 0) {
      std::vector<char*> cargv;
      for (auto& a : argv) cargv.push_back(a.data());
      cargv.push_back(nullptr);
      execvp("python3", cargv.data());
      std::perror("tvr-sim-ulx3s: python3");
      _exit(127);
    }
  }
  bool poll_exit() {
    if (!exited && pid > 0 && waitpid(pid, &status, WNOHANG) == pid) exited = true;
    return exited;
  }
  bool ok() const { return exited && WIFEXITED(status) && WEXITSTATUS(status) == 0; }
  ~Host() {
    if (pid > 0 && !exited) {
      kill(pid, SIGTERM);
      waitpid(pid, &status, 0);
    }
    if (master >= 0) close(master);
    if (slave >= 0) close(slave);
  }
};

// 8N1 at ClksPerBit core cycles per bit, both directions.
struct UartModel {
  std::deque<uint8_t> to_board;
  int rx_bit = -1, rx_clk = 0;   // sending: bit index (-1 idle; 0 start, 1..8 data, 9 stop)
  uint16_t rx_frame = 0;
  int tx_bit = -1, tx_clk = 0;   // receiving from the board
  uint8_t tx_byte = 0;
  uint64_t framing_errors = 0;
  // The host's CTRL START write ('W', CTRL, 1) as it goes to the board: the frame's first cycle.
  static constexpr uint64_t kStartWrite = 0x57000001000000ull;
  uint64_t last7 = 0;
  bool start_sent = false;

  // The level on the board's rx pin for this cycle.
  int rx_level() {
    if (rx_bit < 0) {
      if (to_board.empty()) return 1;
      rx_frame = uint16_t(0x200 | (to_board.front() << 1));  // start 0, data LSB first, stop 1
      last7 = (last7 << 8 | to_board.front()) & 0xFFFFFFFFFFFFFFull;
      to_board.pop_front();
      start_sent = last7 == kStartWrite;
      rx_bit = 0;
      rx_clk = 0;
    }
    const int level = (rx_frame >> rx_bit) & 1;
    if (++rx_clk == TVR_ULX3S_CLKS_PER_BIT) {
      rx_clk = 0;
      if (++rx_bit == 10) rx_bit = -1;
    }
    return level;
  }
  // The board's tx pin this cycle; returns a byte when one is complete (else -1). Each bit is
  // sampled in its middle, counted from the start bit's falling edge.
  int tx_sample(int level) {
    constexpr int kCpb = TVR_ULX3S_CLKS_PER_BIT;
    if (tx_bit < 0) {
      if (level == 0) { tx_bit = 0; tx_clk = kCpb / 2; }
      return -1;
    }
    if (--tx_clk > 0) return -1;
    tx_clk = kCpb;
    if (tx_bit == 0 && level != 0) { tx_bit = -1; return -1; }  // a glitch, not a start bit
    if (tx_bit >= 1 && tx_bit <= 8) tx_byte = uint8_t((tx_byte >> 1) | (level << 7));
    if (tx_bit == 9) {
      tx_bit = -1;
      if (!level) ++framing_errors;
      return tx_byte;
    }
    ++tx_bit;
    return -1;
  }
};

tvr::ImageKind color_kind(const tvr::FrameConfig& cfg) {
  if (cfg.op == tvr::Op::Slice || (cfg.mode != tvr::Mode::Composite && !cfg.shade)) return tvr::ImageKind::Gray8;
  return tvr::ImageKind::Rgb8;
}

// One decoded screen: the viewport's rgb (centred on 640x480) and the pixels around it that
// are not black. Empty when the screen is not a whole 640x480 frame.
struct Screen {
  std::vector<uint32_t> rgb;
  size_t stray = 0;
};

Screen viewport_of(const tvr_tb::DviFrame& fr, int w, int h) {
  Screen s;
  if (fr.errors || fr.rows.size() != size_t(kScreenH)) return s;
  const int x0 = (kScreenW - w) / 2, y0 = (kScreenH - h) / 2;
  for (int y = 0; y < kScreenH; ++y) {
    if (fr.rows[size_t(y)].size() != size_t(kScreenW)) return Screen{};
    for (int x = 0; x < kScreenW; ++x) {
      const uint32_t rgb = fr.rows[size_t(y)][size_t(x)];
      if (x >= x0 && x < x0 + w && y >= y0 && y < y0 + h) s.rgb.push_back(rgb);
      else if (rgb != 0) ++s.stray;
    }
  }
  return s;
}

// The reference's rgb as the screen shows it ({r, g, b} in bits 23..0).
std::vector<uint32_t> screen_rgb(const tvr::Image& img) {
  std::vector<uint32_t> v;
  for (uint32_t p : img.rgba) v.push_back((p & 0xFF) << 16 | (p & 0xFF00) | ((p >> 16) & 0xFF));
  return v;
}

size_t differences(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) n += a[i] != b[i];
  return n + (a.size() > b.size() ? a.size() - b.size() : b.size() - a.size());
}

int run(int argc, char** argv) {
  Options opt;
  int frames = 1;
  double azimuth_step = 0;
  tvr::CliParser parser(kProgram);
  parser.add_option("--host", "FILE", "the host script (default: scripts/tvr_host.py of the source tree)",
                    [&](const std::string& v) { opt.host = v; });
  parser.add_switch("--preload", "write the memory image into the SDRAM model instead of over the UART (long volumes)",
                    [&] { opt.preload = true; });
  parser.add_option("--max-ms", "MS", "simulated time limit, ms (default: from the image size and frames)",
                    [&](const std::string& v) { opt.max_ms = tvr::parse_real("--max-ms", v, 1, 1e7); });
  parser.add_option("--keep", "DIR", "write the memory image and register file into DIR (else a temporary folder)",
                    [&](const std::string& v) { opt.keep_dir = v; });
  parser.add_option("--frames", "N", "stream N views, the azimuth advanced by --azimuth-step each (as tvr --frames)",
                    [&](const std::string& v) { frames = int(tvr::parse_int("--frames", v, 1, 1000)); });
  parser.add_option("--azimuth-step", "DEG", "azimuth step between --frames views (default 0)",
                    [&](const std::string& v) { azimuth_step = tvr::parse_real("--azimuth-step", v, -360, 360); });
  const tvr::CliOptions o = parser.parse(argc, argv);
  if (o.help) {
    std::cout << parser.usage();
    return 0;
  }
  if (o.render.lanes != 4) throw tvr::UsageError("--lanes: the ULX3S system is built for P = 4");
  const tvr::Volume vol = tvr::load_source(o);
  std::vector<tvr::FrameConfig> cfgs;
  for (int n = 0; n < frames; ++n) {
    tvr::CliOptions on = o;
    on.view = tvr::turntable_view(o, azimuth_step, n);
    cfgs.push_back(tvr::make_config(on, vol));
  }
  const tvr::FrameConfig& cfg = cfgs.back();
  if (cfg.out_w > TVR_ULX3S_FB || cfg.out_h > TVR_ULX3S_FB)
    throw tvr::UsageError("the viewport " + std::to_string(cfg.out_w) + "x" + std::to_string(cfg.out_h) +
                          " is larger than the board's frame buffer (" + std::to_string(TVR_ULX3S_FB) + "x" +
                          std::to_string(TVR_ULX3S_FB) + ")");
  std::printf("%s: %s %s, %dx%dx%d, P = 4, %ux%u on 640x480, %d frame(s)\n", kProgram, o.command.c_str(),
              vol.name.c_str(), vol.nx(), vol.ny(), vol.nz(), cfg.out_w, cfg.out_h, frames);
  std::fflush(stdout);
  // Every frame's reference first: each screen decoded must be one of them, in order.
  std::vector<std::vector<uint32_t>> refs;
  for (const tvr::FrameConfig& c : cfgs)
    refs.push_back(screen_rgb(c.op == tvr::Op::Slice ? tvr::slice_image(c, vol) : tvr::render_frame(c, vol, o.threads).image));
  const int w = int(cfg.out_w), h = int(cfg.out_h);

  // The memory image and the register file, as the host reads them.
  const std::vector<uint8_t> image = tvr::board_image(vol, 4);
  const std::string dir = opt.keep_dir.empty() ? temp_dir() : opt.keep_dir;
  const std::string image_path = dir + "/volume.img", regs_path = dir + "/frames.regs", stats_path = dir + "/host.txt";
  write_file(image_path, image.data(), image.size());
  const std::string regs = tvr::register_file_text(cfgs);
  write_file(regs_path, regs.data(), regs.size());
  std::remove(stats_path.c_str());

  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<Vboard_ulx3s>(ctx.get());
  tvr_tb::SdramTiming timing;
  timing.tck_ps = kCorePs;
  tvr_tb::SdramModel chip(timing, 7);
  if (opt.preload) {
    for (size_t b = 0; b < image.size(); b += 2) {
      const uint32_t wd = uint32_t(b >> 1);
      chip.at(int((wd >> 9) & 3), int(wd >> 11), int(wd & 511)) = uint16_t(image[b] | (image[b + 1] << 8));
    }
  }

  Host host;
  std::vector<std::string> hargs = {opt.host, "--timeout", "3600", "show", "--regs", regs_path, "--stats", stats_path,
                                    "--wait", "3600"};
  if (!opt.preload) {
    hargs.push_back("--image");
    hargs.push_back(image_path);
  }
  host.start(hargs);

  // Time limit: the load at the UART's pace, the scan (every brick once), generous frames.
  const double load_ms = opt.preload ? 0 : double(image.size()) * 10 * TVR_ULX3S_CLKS_PER_BIT / (kCoreMhz * 1e3);
  const double limit_ms =
      opt.max_ms > 0 ? opt.max_ms : 1 + load_ms * 1.2 + double(image.size()) / 1e4 + 2000.0 * frames;

  UartModel uart;
  std::array<tvr_tb::TmdsLaneDecoder, 4> lanes;
  tvr_tb::DviCapture capture;
  m->clk_i = 0;
  m->clk_pixel_i = 0;
  m->clk_shift_i = 0;
  m->rst_ni = 0;
  m->rst_pixel_ni = 0;
  m->uart_rx_i = 1;
  m->sdram_dq_i = 0;
  m->eval();

  uint64_t core_cycles = 0, fills = 0, takes = 0;
  struct FrameTimes { uint64_t start = 0, handed = 0, fills0 = 0, fills1 = 0, takes0 = 0, takes1 = 0; };
  std::vector<FrameTimes> times;
  bool watching = false;
  size_t screens_seen = 0, screens_checked = 0;
  int shown = -1;   // the last frame seen on screen
  std::string failure;
  const int64_t limit_ps = int64_t(limit_ms * 1e9);
  int64_t t = 0;
  const int64_t core_phase = 3000;  // the core's edges fall between the pixel clock's
  for (;; t += 1000) {
    if (t > limit_ps) {
      failure = "frame " + std::to_string(shown + 1) + " not on screen after " + std::to_string(limit_ms) +
                " ms of simulated time";
      break;
    }
    const bool shift_edge = watching && t % (kShiftPs / 2) == 0;
    const bool pixel_edge = t % (kPixelPs / 2) == 0;
    const bool core_edge = (t - core_phase) % (kCorePs / 2) == 0 && t >= core_phase;
    if (!shift_edge && !pixel_edge && !core_edge) continue;
    const bool core_rise = core_edge && ((t - core_phase) / (kCorePs / 2)) % 2 == 0;
    if (core_rise) {
      // Edge `core_cycles`: the pins as they stand, the host's bytes, the UART pins.
      if (core_cycles >= 4) {  // the pins are the controller's from its reset on
        m->sdram_dq_i = chip.dq_for_edge(chip.edge());
        chip.tick(tvr_tb::sdram_pins_of(*m));
      }
      const int byte = uart.tx_sample(m->uart_tx_o);
      if (byte >= 0) {
        const uint8_t b = uint8_t(byte);
        if (write(host.master, &b, 1) != 1) { failure = "the host's terminal took no byte"; break; }
      }
      if ((core_cycles & 63) == 0 && uart.to_board.size() < 64) {
        uint8_t buf[256];
        const ssize_t n = read(host.master, buf, sizeof buf);
        for (ssize_t i = 0; i < n; ++i) uart.to_board.push_back(buf[i]);
      }
      if (core_cycles == 4) m->rst_ni = 1;
      if (m->fill_o) ++fills;
      takes += uint64_t(__builtin_popcount(m->mem_take_o));
      if (uart.start_sent) {
        uart.start_sent = false;
        if (times.empty() || times.back().handed) times.push_back(FrameTimes{core_cycles, 0, fills, 0, takes, 0});
        else times.back() = FrameTimes{core_cycles, 0, fills, 0, takes, 0};  // image bytes that looked like START
      }
      if (m->frame_o && !times.empty() && !times.back().handed) {
        times.back().handed = core_cycles;
        times.back().fills1 = fills;
        times.back().takes1 = takes;
        watching = true;
      }
      if (m->error_o) { failure = "the board's error flag (a lost volume byte or a viewport too big)"; break; }
      if (!chip.faults().empty()) { failure = "SDRAM: " + chip.first_fault(); break; }
      ++core_cycles;
      if ((core_cycles & 0x3FFF) == 0 && host.poll_exit() && !host.ok()) {
        failure = "the host script failed (exit " + std::to_string(WEXITSTATUS(host.status)) + ")";
        break;
      }
    }
    if (pixel_edge) {
      const bool rise = (t / (kPixelPs / 2)) % 2 == 0;
      m->clk_pixel_i = rise;
      if (rise && t >= 5 * kPixelPs) m->rst_pixel_ni = 1;
    }
    if (core_edge) m->clk_i = core_rise;
    if (shift_edge) m->clk_shift_i = (t / (kShiftPs / 2)) % 2 == 0;
    // uart_rx changes with the falling core edge (the board samples at the rising one)
    if (core_edge && !core_rise) m->uart_rx_i = uart.rx_level();
    m->eval();
    if (shift_edge) {
      bool done[4];
      for (int l = 0; l < 4; ++l) done[l] = lanes[size_t(l)].push_bit((m->tmds_o >> l) & 1);
      if (done[0] && done[1] && done[2]) capture.push(lanes[0].symbol(), lanes[1].symbol(), lanes[2].symbol());
      // Each whole screen is one rendered frame, never a mix: the one shown before or a later one.
      while (screens_seen < capture.frames().size()) {
        const Screen sc = viewport_of(capture.frames()[screens_seen++], w, h);
        if (screens_seen == 1) continue;  // the first one after the serializer started may be cut
        ++screens_checked;
        if (sc.rgb.empty()) { failure = "screen " + std::to_string(screens_seen) + " is not a whole 640x480 frame"; break; }
        if (sc.stray) { failure = std::to_string(sc.stray) + " pixels outside the viewport are not black"; break; }
        int match = -1;
        for (int k = std::max(shown, 0); k < frames && match < 0; ++k)
          if (differences(sc.rgb, refs[size_t(k)]) == 0) match = k;
        if (match < 0) {
          bool black = true;
          for (uint32_t p : sc.rgb) black &= p == 0;
          if (black && shown < 0) continue;  // nothing handed to the display yet
          const int k = std::max(shown, 0);
          failure = "screen " + std::to_string(screens_seen) + " is no rendered frame: " +
                    std::to_string(differences(sc.rgb, refs[size_t(k)])) + " of " + std::to_string(w * h) +
                    " pixels differ from frame " + std::to_string(k) +
                    (k + 1 < frames ? ", " + std::to_string(differences(sc.rgb, refs[size_t(k + 1)])) + " from frame " +
                                          std::to_string(k + 1) : std::string());
          if (!o.out.empty()) {
            tvr::Image bad;
            bad.w = w;
            bad.h = h;
            for (uint32_t p : sc.rgb) { bad.rgba.push_back(tvr::pack_rgba(p >> 16, (p >> 8) & 255, p & 255, 255)); bad.depth.push_back(0); }
            tvr::write_image(o.out, bad, tvr::ImageKind::Rgb8);
          }
          break;
        }
        shown = match;
        if (!o.out.empty() && match == frames - 1) {
          tvr::Image img;
          img.w = w;
          img.h = h;
          for (uint32_t p : sc.rgb) { img.rgba.push_back(tvr::pack_rgba(p >> 16, (p >> 8) & 255, p & 255, 255)); img.depth.push_back(0); }
          tvr::write_image(o.out, img, color_kind(cfg));
        }
      }
      if (!failure.empty()) break;
      if (shown == frames - 1 && host.poll_exit()) break;
    }
  }
  for (int i = 0; i < 200 && !host.poll_exit(); ++i) usleep(10000);

  std::string host_out;
  {
    std::ifstream f(stats_path);
    std::getline(f, host_out, '\0');
  }
  if (failure.empty() && !host.ok()) failure = "the host script failed";
  if (failure.empty())
    for (int l = 0; l < 3; ++l)
      if (lanes[size_t(l)].errors()) failure = "TMDS lane " + std::to_string(l) + ": " + lanes[size_t(l)].first_error();
  if (!failure.empty()) {
    std::fprintf(stderr, "%s: FAIL: %s (at %.3f ms, core cycle %llu)\n", kProgram, failure.c_str(), double(t) / 1e9,
                 (unsigned long long)core_cycles);
    return 1;
  }

  std::printf("host             %s", host_out.c_str());
  if (!host_out.empty() && host_out.back() != '\n') std::printf("\n");
  std::printf("%-6s %10s %8s %9s %10s %8s %9s\n", "frame", "cycles", "fps", "bricks", "MB/s", "requests", "hit rate");
  for (size_t n = 0; n < times.size(); ++n) {
    const FrameTimes& ft = times[n];
    if (!ft.handed) continue;
    const uint64_t cyc = ft.handed - ft.start, nf = ft.fills1 - ft.fills0, nr = ft.takes1 - ft.takes0;
    std::printf("%-6zu %10llu %8.1f %9llu %10.1f %8llu %8.2f%%\n", n, (unsigned long long)cyc,
                kCoreMhz * 1e6 / double(cyc), (unsigned long long)nf, double(nf * 512) * kCoreMhz / double(cyc),
                (unsigned long long)nr, nr ? 100.0 * (1.0 - double(nf) / double(nr)) : 100.0);
  }
  std::printf("cycles: CTRL START (seen on the UART) to the frame buffer's last pixel, at %.3f MHz; fps: that rate "
              "(the screen swaps at 59.5 Hz); bricks: SDRAM fetches of 512 bytes in that time (bound %.1f MB/s); "
              "hit rate: 1 - fetches / the core's volume requests\n", kCoreMhz, 2 * kCoreMhz);
  std::printf("sdram            no timing fault, %.3f ms simulated; %zu screens decoded and checked\n", double(t) / 1e9,
              screens_checked);
  std::printf("%s: PASS: every decoded DVI screen was a whole rendered frame, the last == reference (%dx%d rgb, at "
              "(%d, %d) on 640x480)\n", kProgram, w, h, (kScreenW - w) / 2, (kScreenH - h) / 2);
  return 0;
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
