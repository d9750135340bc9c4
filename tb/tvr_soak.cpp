// tvr-soak: random frames through the RTL, each against the reference, pixel for pixel.
//   tvr-soak [--frames N] [--seed S] [--lanes 1,4] [--phantoms-only] [--stop-on-failure]
// Frame i draws its whole command line (source and size, view and roll, window, viewport,
// mode, threshold, TF, shading, normals, smoothing, light, warp, template, leaping, slices,
// P, memory latency, jitter, stalls, bandwidth, output stalls, a frame cut by CTRL.ABORT
// before it) from the seed S + i, parses
// it with the same parser as tvr-sim (tvr::CliParser + tvr_tb::add_sim_flags), renders it on
// the RTL (tvr_tb::sim_frame) and on the reference (tvr::render_frame) and compares. A
// failing frame prints the tvr-sim command that replays it, and `tvr-soak --seed S+i
// --frames 1` replays it too. Exit 0: every frame identical; 1: a mismatch, hang, protocol
// error or error status; 2: command-line error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "compare.h"
#include "sim.h"
#include "sim_flags.h"
#include "tvr/cli_options.h"
#include "tvr/renderer.h"

#ifndef TVR_SOAK_DATA_DIR
#define TVR_SOAK_DATA_DIR "data"
#endif

namespace {

// The RTL builds this testbench has (sim_frame() picks one by P).
std::vector<uint32_t> built_lanes() {
  std::vector<uint32_t> p;
#ifdef TVR_SIM_HAVE_P1
  p.push_back(1);
#endif
#ifdef TVR_SIM_HAVE_P4
  p.push_back(4);
#endif
#ifdef TVR_SIM_HAVE_P8
  p.push_back(8);
#endif
  return p;
}

const char* replay_program(uint32_t lanes) { return lanes == 4 ? "tvr-sim" : lanes == 1 ? "tvr-sim-p1" : "tvr-sim-p8"; }

// A reproducible draw: std::mt19937_64 is the same everywhere; the helpers below do their own
// scaling so the frames do not depend on the standard library's distributions.
class Draw {
 public:
  explicit Draw(uint64_t seed) : rng_(seed) {}
  uint64_t bits() { return rng_(); }
  int range(int lo, int hi) { return lo + int(rng_() % uint64_t(hi - lo + 1)); }  // lo..hi
  double real(double lo, double hi) { return lo + (hi - lo) * double(rng_() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return real(0, 1) < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[size_t(range(0, int(v.size()) - 1))]; }

 private:
  std::mt19937_64 rng_;
};

std::string fmt(double v, int decimals = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}
std::string vec3(double x, double y, double z) { return fmt(x) + "," + fmt(y) + "," + fmt(z); }

struct SoakOptions {
  uint64_t frames = 100, seed = 1;
  std::vector<uint32_t> lanes = built_lanes();
  bool phantoms_only = false, stop_on_failure = false;
  std::string data_dir = TVR_SOAK_DATA_DIR;
};

// A random unit vector (uniform on the sphere).
void unit_vector(Draw& d, double v[3]) {
  for (;;) {
    double l2 = 0;
    for (int i = 0; i < 3; ++i) {
      v[i] = d.real(-1, 1);
      l2 += v[i] * v[i];
    }
    if (l2 > 0.01 && l2 <= 1) {
      for (int i = 0; i < 3; ++i) v[i] /= std::sqrt(l2);
      return;
    }
  }
}

// The command line of one frame (what follows the program name), and its P.
std::vector<std::string> draw_frame(uint64_t seed, const SoakOptions& so, uint32_t& lanes) {
  Draw d(seed);
  std::vector<std::string> a;
  const bool slice = d.chance(0.2);
  a.push_back(slice ? "slice" : "render");

  // Source: a phantom of a random size, or now and then a real volume shrunk to a small frame.
  int n = 0;            // the largest dimension, for window and slice scales
  double dims[3] = {};  // the volume's dimensions, for slice origins inside it
  const std::string engine = so.data_dir + "/engine.256x256x110", brain = so.data_dir + "/brain.256x256x109";
  if (!so.phantoms_only && d.chance(0.1)) {
    const bool is_engine = d.chance(0.5);
    const int ds = d.pick(std::vector<int>{8, 12, 16});
    a.push_back(is_engine ? engine : brain);
    a.insert(a.end(), {"--downsample", std::to_string(ds)});
    n = (256 + ds - 1) / ds;
    dims[0] = dims[1] = n;
    dims[2] = double((is_engine ? 110 : 109) + ds - 1) / ds;
  } else {
    n = d.range(4, 28);
    dims[0] = dims[1] = dims[2] = n;
    a.insert(a.end(), {"--phantom", d.pick(std::vector<std::string>{"shepp-logan", "sphere", "box", "torus", "slab"}) +
                                        ":" + std::to_string(n)});
  }
  if (d.chance(0.25)) a.insert(a.end(), {"--spacing", vec3(d.real(0.5, 2), d.real(0.5, 2), d.real(0.5, 2))});
  const int w = d.chance(0.1) ? d.range(1, 4) : d.range(4, 40), h = d.chance(0.1) ? d.range(1, 4) : d.range(4, 40);
  a.insert(a.end(), {"--viewport", std::to_string(w) + "x" + std::to_string(h)});
  lanes = d.pick(so.lanes);
  a.insert(a.end(), {"--lanes", std::to_string(lanes)});

  if (slice) {
    if (d.chance(0.4)) {
      a.insert(a.end(), {"--preset", d.pick(std::vector<std::string>{"axial", "sagittal", "coronal"})});
      a.insert(a.end(), {"--position", fmt(d.real(0, 1))});
    } else {
      double s[3], t[3], o[3];
      unit_vector(d, s);
      do unit_vector(d, t);
      while (std::fabs(s[0] * t[0] + s[1] * t[1] + s[2] * t[2]) > 0.95);
      const double step = double(n) / std::max(w, h) * d.real(0.4, 1.6);
      for (int i = 0; i < 3; ++i) o[i] = d.real(0.1, 0.9) * (dims[i] - 1);  // the plane through a voxel inside
      a.insert(a.end(), {"--origin", vec3(o[0], o[1], o[2])});
      a.insert(a.end(), {"--axes", vec3(s[0] * step, s[1] * step, s[2] * step) + "," + vec3(t[0] * step, t[1] * step, t[2] * step)});
    }
    if (d.chance(0.5)) a.push_back("--trilinear");
  } else {
    // View: azimuth/elevation, or a free VPN with a random VUP (any roll).
    if (d.chance(0.4)) {
      a.insert(a.end(), {"--azimuth", fmt(d.real(-180, 180), 1), "--elevation", fmt(d.real(-90, 90), 1)});
    } else {
      double vpn[3], vup[3];
      unit_vector(d, vpn);
      if (d.chance(0.15)) {  // axis-aligned views: exact ties in the base-plane choice
        for (double& c : vpn) c = 0;
        vpn[d.range(0, 2)] = d.chance(0.5) ? 1 : -1;
      }
      do unit_vector(d, vup);
      while (std::fabs(vpn[0] * vup[0] + vpn[1] * vup[1] + vpn[2] * vup[2]) > 0.9);
      a.insert(a.end(), {"--vpn", vec3(vpn[0], vpn[1], vpn[2]), "--vup", vec3(vup[0], vup[1], vup[2])});
    }
    if (d.chance(0.3)) {
      const double half = n * d.real(0.3, 1.0), cu = n * d.real(-0.3, 0.3), cv = n * d.real(-0.3, 0.3);
      const double aspect = d.real(0.5, 2);
      a.insert(a.end(), {"--window", fmt(cu - half) + "," + fmt(cu + half) + "," + fmt(cv - half * aspect) + "," +
                                         fmt(cv + half * aspect)});
    }
    const std::string mode = d.pick(std::vector<std::string>{"firsthit", "firsthit", "average", "mip", "minip", "composite", "composite"});
    a.insert(a.end(), {"--mode", mode});
    if (mode == "firsthit") a.insert(a.end(), {"--threshold", std::to_string(d.chance(0.1) ? d.range(0, 255) : d.range(20, 160))});
    if (mode == "composite") {
      if (d.chance(0.7)) a.insert(a.end(), {"--tf", d.pick(std::vector<std::string>{"gray", "ct-bone", "mri"})});
      if (d.chance(0.6)) a.insert(a.end(), {"--opacity-limit", fmt(d.chance(0.2) ? 1.0 : d.real(0.2, 1))});
    }
    if (d.chance(0.3)) a.push_back("--no-leap");
    if (d.chance(0.3)) a.insert(a.end(), {"--template", "projections"});
    if ((mode == "firsthit" || mode == "composite") && d.chance(0.6)) {
      a.insert(a.end(), {"--shading", "phong"});
      if (d.chance(0.6))
        a.insert(a.end(), {"--normals", d.pick(std::vector<std::string>{"gradient", "polygon", "sobel", "polygon-sum"})});
      if (d.chance(0.5)) a.insert(a.end(), {"--smooth", std::to_string(d.chance(0.5) ? 3 : 5) + "," + fmt(d.real(5, 90), 1)});
      if (d.chance(0.5)) {
        double l[3];
        unit_vector(d, l);
        a.insert(a.end(), {"--light", vec3(l[0], l[1], l[2])});
      }
      if (d.chance(0.4))
        a.insert(a.end(), {"--ka", fmt(d.real(0, 1)), "--kd", fmt(d.real(0, 1)), "--ks", fmt(d.real(0, 1))});
      if (d.chance(0.4)) a.insert(a.end(), {"--shininess", fmt(d.chance(0.2) ? d.real(0, 2) : d.real(1, 1000), 2)});
      if (d.chance(0.3)) a.insert(a.end(), {"--max-jump", std::to_string(d.range(1, 15))});
    }
    if (d.chance(0.4)) a.insert(a.end(), {"--warp", "nearest"});
  }

  // The memory and the output stream.
  if (d.chance(0.6)) a.insert(a.end(), {"--mem-latency", std::to_string(d.chance(0.2) ? d.range(20, 60) : d.range(0, 8))});
  if (d.chance(0.4)) a.insert(a.end(), {"--mem-jitter", std::to_string(d.range(1, 12))});
  if (d.chance(0.4)) a.insert(a.end(), {"--mem-stall", fmt(d.real(0.05, 0.7), 2)});
  if (d.chance(0.2)) a.insert(a.end(), {"--mem-bandwidth", fmt(d.real(0.3, double(lanes)), 2)});
  if (d.chance(0.4)) a.insert(a.end(), {"--out-stall", fmt(d.real(0.05, 0.8), 2)});
  if (!slice && d.chance(0.2)) a.push_back("--core-scan");
  if (d.chance(0.25)) a.insert(a.end(), {"--abort-at", std::to_string(d.range(1, 4000))});  // before the frame
  a.insert(a.end(), {"--seed", std::to_string(d.range(1, 1000000))});
  a.insert(a.end(), {"--threads", "1"});
  return a;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

// "render shepp-logan:17 composite phong", for the per-frame line.
std::string summary(const std::vector<std::string>& a) {
  std::string s = a[0];
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--phantom" || a[i] == "--mode" || a[i] == "--normals" || a[i] == "--preset") s += " " + a[i + 1];
    else if (a[i] == "--shading") s += " phong";
    else if (a[i] == "--smooth") s += " smooth";
    else if (a[i] == "--axes") s += " oblique";
    else if (a[i] == "--trilinear" || a[i] == "--no-leap" || a[i] == "--core-scan") s += " " + a[i].substr(2);
    else if (a[i] == "--abort-at") s += " abort@" + a[i + 1];
    else if (a[i] == "--downsample") s += " " + std::filesystem::path(a[1]).filename().string() + "/" + a[i + 1];
  }
  return s;
}

struct Outcome {
  bool pass = false;
  std::string what;  // PASS detail or the failure
  uint64_t cycles = 0;
  tvr_tb::SimCounters counters;
};

// One frame: parse, render on both sides, compare.
Outcome run_frame(const std::vector<std::string>& args, std::map<std::string, std::shared_ptr<tvr::Volume>>& volumes) {
  tvr_tb::SimOptions sim;
  tvr::CliParser parser("tvr-soak");
  tvr_tb::add_sim_flags(parser, sim);
  std::vector<std::string> parsed = args;
  parsed.push_back("--stats");  // the parser wants an output; nothing is written
  const tvr::CliOptions o = parser.parse(parsed);
  // Volumes are cached by source and volume options (a real volume takes a moment to load).
  const std::string key = o.source + "|" + std::to_string(o.volume.downsample) + "|" +
                          (o.volume.spacing ? vec3((*o.volume.spacing)[0], (*o.volume.spacing)[1], (*o.volume.spacing)[2]) : "");
  auto& vol = volumes[key];
  if (!vol) vol = std::make_shared<tvr::Volume>(tvr::load_source(o));
  const tvr::FrameConfig cfg = tvr::make_config(o, *vol);
  const tvr_tb::SimResult r = tvr_tb::sim_frame(cfg, *vol, sim);
  Outcome out;
  out.cycles = r.counters.cycles;
  out.counters = r.counters;
  if (!r.failure.empty()) return out.what = r.failure, out;
  for (const tvr_tb::SimFaultOutcome& f : r.fault_outcomes) {
    const uint32_t want = tvr::reg::kStatusDone | tvr::reg::kStatusError;
    if (f.before_end && ((f.status & (want | tvr::reg::kStatusBusy)) != want ||
                         tvr::reg::status_error_code(f.status) != tvr::reg::kErrAbort))
      return out.what = "the aborted frame ended with STATUS " + std::to_string(f.status) + ", not DONE + error 9", out;
  }
  if (r.status & tvr::reg::kStatusError) return out.what = "the core ended the frame with error code " + std::to_string(r.error_code), out;
  const tvr::FrameResult ref = tvr::render_frame(cfg, *vol, 1);
  if (r.image.w != ref.image.w || r.image.h != ref.image.h)
    return out.what = "image size " + std::to_string(r.image.w) + "x" + std::to_string(r.image.h) + ", reference " +
                      std::to_string(ref.image.w) + "x" + std::to_string(ref.image.h), out;
  if (const auto diff = tvr_tb::first_difference(r.image, ref.image)) {
    char b[200];
    std::snprintf(b, sizeof b, "%zu pixels differ; first at (%d, %d): rtl rgba 0x%08x depth %u, ref rgba 0x%08x depth %u",
                  tvr_tb::count_differences(r.image, ref.image), diff->x, diff->y, diff->rtl_rgba, diff->rtl_depth,
                  diff->ref_rgba, diff->ref_depth);
    return out.what = b, out;
  }
  out.pass = true;
  out.what = std::to_string(cfg.out_w) + "x" + std::to_string(cfg.out_h) + ", " + std::to_string(r.counters.cycles) + " cycles";
  return out;
}

std::vector<uint32_t> parse_lanes(const std::string& text) {
  std::vector<uint32_t> out;
  const auto built = built_lanes();
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const uint32_t p = uint32_t(tvr::parse_int("--lanes", item, 1, 8));
    if (std::find(built.begin(), built.end(), p) == built.end())
      throw tvr::UsageError("--lanes: this testbench has no build for P = " + item);
    out.push_back(p);
  }
  if (out.empty()) throw tvr::UsageError("--lanes: empty list");
  return out;
}

const char* kUsage =
    "Usage: tvr-soak [--frames N] [--seed S] [--lanes LIST] [--phantoms-only] [--stop-on-failure] [--data DIR]\n"
    "  Random frames through the RTL, each compared with the reference pixel for pixel.\n"
    "  --frames N          frames to run (default 100)\n"
    "  --seed S            frame i uses seed S + i (default 1); --seed S --frames 1 replays frame S\n"
    "  --lanes LIST        the P values to draw from, e.g. 1,4 (default: every build)\n"
    "  --phantoms-only     no downsampled real volumes (data/engine..., data/brain...)\n"
    "  --data DIR          where the real volumes are (default: the tree's data/)\n"
    "  --stop-on-failure   stop at the first failing frame\n";

int run(int argc, char** argv) {
  SoakOptions so;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw tvr::UsageError(f + ": missing value");
      return argv[++i];
    };
    if (f == "--frames") so.frames = uint64_t(tvr::parse_int(f, value(), 1, 100000000));
    else if (f == "--seed") so.seed = uint64_t(tvr::parse_int(f, value(), 0, 1L << 40));
    else if (f == "--lanes") so.lanes = parse_lanes(value());
    else if (f == "--phantoms-only") so.phantoms_only = true;
    else if (f == "--data") so.data_dir = value();
    else if (f == "--stop-on-failure") so.stop_on_failure = true;
    else if (f == "--help") return std::cout << kUsage, 0;
    else throw tvr::UsageError("unknown flag '" + f + "'");
  }
  if (!so.phantoms_only && !std::filesystem::exists(so.data_dir + "/engine.256x256x110"))
    throw tvr::UsageError("no " + so.data_dir + "/engine.256x256x110 (make data fetches it; or --phantoms-only)");

  std::map<std::string, std::shared_ptr<tvr::Volume>> volumes;
  uint64_t failed = 0, cycles = 0;
  uint64_t stalled_req = 0, stalled_rsp = 0, stalled_out = 0;  // frames that counted each stall cause
  const auto t0 = std::chrono::steady_clock::now();
  uint64_t done = 0;
  for (uint64_t i = 0; i < so.frames; ++i) {
    const uint64_t seed = so.seed + i;
    uint32_t lanes = 0;
    const std::vector<std::string> args = draw_frame(seed, so, lanes);
    Outcome out;
    try {
      out = run_frame(args, volumes);
    } catch (const std::exception& e) {
      out.what = std::string("rejected: ") + e.what();  // the generator should draw only valid frames
    }
    ++done;
    cycles += out.cycles;
    stalled_req += out.counters.stall_req > 0;
    stalled_rsp += out.counters.stall_rsp > 0;
    stalled_out += out.counters.stall_out > 0;
    std::printf("soak %llu/%llu seed %llu P=%u %s: %s (%s)\n", (unsigned long long)(i + 1), (unsigned long long)so.frames,
                (unsigned long long)seed, lanes, out.pass ? "PASS" : "FAIL", out.what.c_str(), summary(args).c_str());
    if (!out.pass) {
      ++failed;
      std::printf("  frame: %s\n  replay: build/tb/%s %s --out out/soak-%llu.png\n  or:     build/tb/tvr-soak --seed %llu --frames 1\n",
                  join(args).c_str(), replay_program(lanes), join(args).c_str(), (unsigned long long)seed,
                  (unsigned long long)seed);
      if (so.stop_on_failure) break;
    }
    std::fflush(stdout);
  }
  const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 60.0;
  std::printf("soak: %llu frames (seeds %llu..%llu), %llu passed, %llu failed; %.1f frames/min, %.0f RTL cycles per frame\n",
              (unsigned long long)done, (unsigned long long)so.seed, (unsigned long long)(so.seed + done - 1),
              (unsigned long long)(done - failed), (unsigned long long)failed, minutes > 0 ? done / minutes : 0.0,
              done ? double(cycles) / done : 0.0);
  std::printf("soak: stall causes counted (frames): request %llu, response %llu, output %llu\n",
              (unsigned long long)stalled_req, (unsigned long long)stalled_rsp, (unsigned long long)stalled_out);
  // A long soak that never stalls for one of the causes has not exercised its back-pressure.
  if (done >= 100 && (!stalled_req || !stalled_rsp || !stalled_out)) {
    std::printf("soak: FAIL: a stall cause was never counted in %llu frames\n", (unsigned long long)done);
    return 1;
  }
  return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const tvr::UsageError& e) {
    std::cerr << "tvr-soak: " << e.what() << "\n(tvr-soak --help lists the flags)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tvr-soak: error: " << e.what() << "\n";
    return 1;
  }
}
