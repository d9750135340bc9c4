// The viewer's state as a `tvr` command line (viewer_state.h).
#include "viewer_state.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "tvr/view.h"

namespace tvr_view {

const std::vector<std::string> kModes = {"firsthit", "average", "mip", "minip", "composite", "slice"};
const std::vector<std::string> kSlicePresets = {"axial", "sagittal", "coronal"};

namespace {

// Flags the window sets itself; the user's values only give the initial state.
const std::set<std::string> kControlled = {"--azimuth", "--elevation", "--vpn", "--mode", "--threshold", "--tf",
                                           "--shading", "--smooth", "--window", "--preset", "--position",
                                           "--out", "--depth-out", "--base-plane-out", "--stats"};
// Flags of both commands (the rest of the user's flags are render flags, or the slice's below).
const std::set<std::string> kAnyScope = {"--phantom", "--dims", "--type", "--spacing", "--window-level", "--endian",
                                         "--downsample", "--viewport", "--lanes", "--threads"};
const std::set<std::string> kSliceOnly = {"--origin", "--axes", "--trilinear"};
// The built-in switches (flags without a value) and the viewer's own.
const std::set<std::string> kSwitches = {"--no-leap", "--no-opacity-correction", "--trilinear", "--stats", "--help", "--rtl"};
// Render flags that need shading or a mode, dropped when the state does not have it.
const std::set<std::string> kShadingFlags = {"--normals", "--material", "--light", "--ka", "--kd", "--ks", "--shininess", "--max-jump"};
// Render flags of one mode only.
const std::set<std::string> kFirstHitFlags = {"--hit", "--material"};
const std::set<std::string> kCompositeFlags = {"--opacity-limit", "--no-opacity-correction"};

// The shortest of %.6g / %.17g that reads back as the same double.
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  if (std::strtod(b, nullptr) != v) std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

bool is_surface(const std::string& mode) { return mode == "firsthit" || mode == "composite"; }

}  // namespace

bool ViewerState::operator==(const ViewerState& o) const {
  return azimuth == o.azimuth && elevation == o.elevation && zoom == o.zoom && mode == o.mode &&
         threshold == o.threshold && tf == o.tf && shade == o.shade && smooth_k == o.smooth_k && preset == o.preset &&
         position == o.position;
}

FlagList split_flags(const std::vector<std::string>& args, std::string& source) {
  FlagList flags;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.compare(0, 2, "--") != 0) {
      source = a;
      continue;
    }
    if (const size_t eq = a.find('='); eq != std::string::npos) {
      flags.emplace_back(a.substr(0, eq), a.substr(eq + 1));
    } else if (kSwitches.count(a)) {
      flags.emplace_back(a, "");
    } else {
      if (i + 1 >= args.size()) throw tvr::UsageError(a + ": missing value");
      flags.emplace_back(a, args[++i]);
    }
  }
  return flags;
}

ViewerState initial_state(const tvr::CliOptions& o, const FlagList& flags) {
  ViewerState s;
  for (const auto& [flag, value] : flags) {
    if (flag == "--azimuth") s.azimuth = std::strtod(value.c_str(), nullptr);
    if (flag == "--elevation") s.elevation = std::strtod(value.c_str(), nullptr);
    if (flag == "--mode") s.mode = value;
    if (flag == "--tf") s.tf = value;
    if (flag == "--preset") {
      s.mode = "slice";
      s.preset = value;
    }
  }
  s.threshold = o.render.threshold;
  s.shade = o.render.shade;
  s.smooth_k = o.render.smooth_k;
  s.position = o.slice.position;
  return s;
}

std::vector<std::string> command_args(const std::string& source, const FlagList& user, const ViewerState& s,
                                      const std::string& window) {
  const bool slice = s.mode == "slice";
  const bool shade = s.shade && is_surface(s.mode);
  std::vector<std::string> a{slice ? "slice" : "render"};
  bool phantom = false;
  for (const auto& f : user) phantom |= f.first == "--phantom";
  if (!phantom) a.push_back(source);
  for (const auto& [flag, value] : user) {
    if (kControlled.count(flag) || flag == "--rtl") continue;
    const bool keep = kAnyScope.count(flag) || (slice ? kSliceOnly.count(flag) > 0 : !kSliceOnly.count(flag));
    if (!keep) continue;
    if (!slice && kShadingFlags.count(flag) && !shade) continue;
    if (!slice && kFirstHitFlags.count(flag) && s.mode != "firsthit") continue;
    if (!slice && kCompositeFlags.count(flag) && s.mode != "composite") continue;
    a.push_back(flag);
    if (!value.empty() || !kSwitches.count(flag)) a.push_back(value);
  }
  if (slice) {
    a.insert(a.end(), {"--preset", s.preset, "--position", num(s.position)});
    return a;
  }
  a.insert(a.end(), {"--azimuth", num(s.azimuth), "--elevation", num(s.elevation), "--mode", s.mode});
  if (s.mode == "firsthit") a.insert(a.end(), {"--threshold", std::to_string(s.threshold)});
  if (s.mode == "composite") a.insert(a.end(), {"--tf", s.tf});
  if (shade) {
    a.insert(a.end(), {"--shading", "phong"});
    if (s.smooth_k) a.insert(a.end(), {"--smooth", std::to_string(s.smooth_k) + "," + num(kSmoothDeg)});
  }
  if (!window.empty()) a.insert(a.end(), {"--window", window});
  return a;
}

tvr::CliOptions state_options(const tvr::Volume& vol, const std::string& source, const FlagList& user,
                              const ViewerState& s, std::vector<std::string>* args_out) {
  const tvr::CliParser parser("tvr");
  auto with_stats = [](std::vector<std::string> a) {
    a.push_back("--stats");  // an output flag, so the parser accepts the command
    return a;
  };
  std::vector<std::string> args = command_args(source, user, s, "");
  tvr::CliOptions o = parser.parse(with_stats(args));
  if (s.mode != "slice" && s.zoom != 1) {
    const tvr::ViewBasis b = tvr::view_basis(vol, o.view);
    const double cu = (b.window[0] + b.window[1]) / 2, hu = (b.window[1] - b.window[0]) / 2 / s.zoom;
    const double cv = (b.window[2] + b.window[3]) / 2, hv = (b.window[3] - b.window[2]) / 2 / s.zoom;
    const std::string window = num(cu - hu) + "," + num(cu + hu) + "," + num(cv - hv) + "," + num(cv + hv);
    args = command_args(source, user, s, window);
    o = parser.parse(with_stats(args));
  }
  if (args_out) *args_out = args;
  return o;
}

std::string shell_line(const std::vector<std::string>& args) {
  std::string line = "tvr";
  for (const std::string& a : args) {
    bool plain = !a.empty();
    for (char c : a) plain &= std::isalnum(static_cast<unsigned char>(c)) || std::string("-_.,/:=+").find(c) != std::string::npos;
    line += " " + (plain ? a : "'" + a + "'");
  }
  return line;
}

void turn(ViewerState& s, double d_azimuth, double d_elevation) {
  s.azimuth = std::fmod(s.azimuth + d_azimuth + 180.0, 360.0);
  if (s.azimuth < 0) s.azimuth += 360.0;
  s.azimuth -= 180.0;
  s.elevation = std::min(90.0, std::max(-90.0, s.elevation + d_elevation));
}

}  // namespace tvr_view
