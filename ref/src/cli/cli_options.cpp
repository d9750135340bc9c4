// The shared command-line parser of `tvr` and `tvr-sim` (see cli_options.h and the "Usage"
// section of ref/README.md).
#include "tvr/cli_options.h"

#include <cerrno>
#include <glm/gtc/matrix_transform.hpp>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "tvr/tf.h"

namespace tvr {

namespace {

enum class Scope { Any, Volume, Render, Slice };

struct Flag {
  const char* name;
  const char* metavar;  // nullptr: a switch
  Scope scope;
  const char* help;
};

// The built-in flags, in the order of the help text.
const Flag kFlags[] = {
    {"--phantom", "NAME[:SIZE]", Scope::Any, "built-in volume instead of a file: shepp-logan, sphere, box, torus, slab (SIZE 64)"},
    {"--dims", "XxYxZ", Scope::Volume, "raw file dimensions, 1..256 each"},
    {"--type", "T", Scope::Volume, "raw sample type: uint8, int8, uint16, int16"},
    {"--spacing", "sx,sy,sz", Scope::Any, "voxel spacing, overrides the header (positive)"},
    {"--window-level", "W,L|PRESET", Scope::Any, "16-bit to 8-bit window: W,L or ct-bone, ct-soft, ct-lung, mr, auto"},
    {"--endian", "little|big", Scope::Volume, "raw 16-bit byte order"},
    {"--downsample", "N", Scope::Any, "average N x N x N voxel blocks into one, 1..16 (small builds)"},
    {"--vrp", "x,y,z", Scope::Render, "view reference point, world (default: the volume centre)"},
    {"--vpn", "x,y,z", Scope::Render, "view-plane normal, towards the viewer (default 0,0,1)"},
    {"--vup", "x,y,z", Scope::Render, "view-up vector (default 0,1,0); with --azimuth/--elevation the axis they turn about"},
    {"--window", "umin,umax,vmin,vmax", Scope::Render, "view-plane window, world units (default: fits the volume)"},
    {"--viewport", "WxH", Scope::Any, "output size, 1..1024 each (default 256x256)"},
    {"--azimuth", "DEG", Scope::Render, "view direction about the --vup axis (default +y, from +z towards +x; instead of --vpn)"},
    {"--elevation", "DEG", Scope::Render, "view direction towards the --vup axis, -90..90"},
    {"--mode", "M", Scope::Render, "firsthit (default), average, mip, minip, composite"},
    {"--threshold", "V", Scope::Render, "firsthit: first voxel >= V hits, 0..255 (default 60)"},
    {"--hit", "voxel|subvoxel", Scope::Render, "firsthit: the hit voxel (default) or the threshold crossing before it"},
    {"--opacity-limit", "F", Scope::Render, "composite: early termination at opacity F, 0..1 (1 = off, default 0.95)"},
    {"--tf", "FILE|PRESET", Scope::Render, "composite transfer function: a file (ref/README.md) or gray, ct-bone, mri"},
    {"--no-opacity-correction", nullptr, Scope::Render, "composite: TF opacities as they are at every view (not corrected for the step length)"},
    {"--no-leap", nullptr, Scope::Render, "no space leaping (same image, more samples)"},
    {"--lanes", "P", Scope::Any, "rays per bundle and memory banks: 1, 2, 4, 8 (default 4)"},
    {"--template", "METHOD", Scope::Render, "ray template: calculus (default) or projections"},
    {"--shading", "none|phong", Scope::Render, "Phong shading (firsthit, composite), default none"},
    {"--normals", "M", Scope::Render, "polygon-sum (default, cross products summed), polygon (mean unit normal), gradient, sobel (3x3x3)"},
    {"--material", "value|white", Scope::Render, "firsthit: Phong on the hit value (default) or on white"},
    {"--smooth", "K,THR_DEG", Scope::Render, "smooth normals in KxK (3, 5) within THR_DEG degrees"},
    {"--light", "x,y,z", Scope::Render, "towards the light, world (default: from the viewer)"},
    {"--ka", "F", Scope::Render, "ambient, 0..1 (default 0.2)"},
    {"--kd", "F", Scope::Render, "diffuse, 0..1 (default 0.8)"},
    {"--ks", "F", Scope::Render, "specular, 0..1 (default 0.3)"},
    {"--shininess", "F", Scope::Render, "specular exponent, 0..1000 (default 16)"},
    {"--max-jump", "N", Scope::Render, "neighbour depth difference still on the surface, 1..15 (default 4)"},
    {"--warp", "nearest|bilinear", Scope::Render, "base plane to viewport resampling (default bilinear)"},
    {"--preset", "P", Scope::Slice, "axial, sagittal, coronal"},
    {"--origin", "x,y,z", Scope::Slice, "slice centre, index space"},
    {"--axes", "sx,sy,sz,tx,ty,tz", Scope::Slice, "in-plane directions of the slice, index space"},
    {"--position", "F", Scope::Slice, "preset plane at F of the axis, 0..1 (default 0.5)"},
    {"--trilinear", nullptr, Scope::Slice, "trilinear instead of nearest sampling"},
    {"--out", "FILE", Scope::Any, "the image (png, tif, ...; written only after success)"},
    {"--depth-out", "FILE", Scope::Render, "the depth image, 16 bit"},
    {"--base-plane-out", "FILE", Scope::Render, "the base-plane image (16 bit for average: the U8.8 mean)"},
    {"--stats", nullptr, Scope::Any, "print samples, leaps, voxels visited, time"},
    {"--threads", "N", Scope::Any, "threads, 1..256 (default: all cores)"},
    {"--help", nullptr, Scope::Any, "this text"},
};

const Flag* find_flag(const std::string& name) {
  for (const Flag& f : kFlags)
    if (name == f.name) return &f;
  return nullptr;
}

std::string choice_error(const std::string& flag, const std::string& v, const std::string& choices) {
  return flag + ": '" + v + "' is not one of " + choices;
}

std::array<int, 2> parse_size(const std::string& flag, const std::string& v, long lo, long hi) {
  const size_t x = v.find('x');
  if (x == std::string::npos) throw UsageError(flag + ": '" + v + "' is not WxH");
  return {int(parse_int(flag, v.substr(0, x), lo, hi)), int(parse_int(flag, v.substr(x + 1), lo, hi))};
}

glm::dvec3 parse_vec(const std::string& flag, const std::string& v, bool nonzero) {
  const auto r = parse_reals(flag, v, 3);
  const glm::dvec3 g{r[0], r[1], r[2]};
  if (nonzero && !(glm::length(g) > 0)) throw UsageError(flag + ": '" + v + "' is the zero vector");
  return g;
}

void apply(const std::string& flag, const std::string& v, CliOptions& o) {
  RenderOptions& r = o.render;
  if (flag == "--phantom") {
    o.source = v;
    o.volume.phantom = true;
  } else if (flag == "--dims") {
    const size_t x1 = v.find('x'), x2 = x1 == std::string::npos ? x1 : v.find('x', x1 + 1);
    if (x2 == std::string::npos) throw UsageError("--dims: '" + v + "' is not XxYxZ");
    o.volume.dims = std::array<int, 3>{int(parse_int(flag, v.substr(0, x1), 1, kMaxDim)),
                                       int(parse_int(flag, v.substr(x1 + 1, x2 - x1 - 1), 1, kMaxDim)),
                                       int(parse_int(flag, v.substr(x2 + 1), 1, kMaxDim))};
  } else if (flag == "--type") {
    if (v == "uint8") o.volume.type = SampleType::UInt8;
    else if (v == "int8") o.volume.type = SampleType::Int8;
    else if (v == "uint16") o.volume.type = SampleType::UInt16;
    else if (v == "int16") o.volume.type = SampleType::Int16;
    else throw UsageError(choice_error(flag, v, "uint8, int8, uint16, int16"));
  } else if (flag == "--spacing") {
    const auto s = parse_reals(flag, v, 3);
    for (double x : s)
      if (!(x > 0)) throw UsageError("--spacing: '" + v + "' must be positive");
    o.volume.spacing = std::array<double, 3>{s[0], s[1], s[2]};
  } else if (flag == "--window-level") {
    if (v.find(',') != std::string::npos) {
      const auto wl = parse_reals(flag, v, 2);
      if (!(wl[0] > 0)) throw UsageError("--window-level: window " + v.substr(0, v.find(',')) + " must be positive");
      o.volume.window_level = std::array<double, 2>{wl[0], wl[1]};
    } else if (v == "ct-bone" || v == "ct-soft" || v == "ct-lung" || v == "mr" || v == "auto") {
      o.volume.preset = v;
    } else {
      throw UsageError(choice_error(flag, v, "W,L, ct-bone, ct-soft, ct-lung, mr, auto"));
    }
  } else if (flag == "--downsample") {
    o.volume.downsample = int(parse_int(flag, v, 1, 16));
  } else if (flag == "--endian") {
    if (v == "little") o.volume.big_endian = false;
    else if (v == "big") o.volume.big_endian = true;
    else throw UsageError(choice_error(flag, v, "little, big"));
  } else if (flag == "--vrp") {
    o.view.vrp = parse_vec(flag, v, false);
  } else if (flag == "--vpn") {
    o.view.vpn = parse_vec(flag, v, true);
  } else if (flag == "--vup") {
    o.view.vup = parse_vec(flag, v, true);
  } else if (flag == "--window") {
    const auto w = parse_reals(flag, v, 4);
    if (!(w[0] < w[1]) || !(w[2] < w[3])) throw UsageError("--window: '" + v + "' is empty (need umin < umax, vmin < vmax)");
    o.view.window = std::array<double, 4>{w[0], w[1], w[2], w[3]};
  } else if (flag == "--viewport") {
    const auto s = parse_size(flag, v, 1, 1024);
    o.view.viewport_w = o.slice.viewport_w = s[0];
    o.view.viewport_h = o.slice.viewport_h = s[1];
  } else if (flag == "--azimuth" || flag == "--elevation") {
    (void)parse_real(flag, v, -1e6, 1e6);  // applied after parsing, both together
  } else if (flag == "--mode") {
    if (v == "firsthit") r.mode = Mode::FirstHit;
    else if (v == "average") r.mode = Mode::Average;
    else if (v == "mip") r.mode = Mode::Mip;
    else if (v == "minip") r.mode = Mode::MinIp;
    else if (v == "composite") r.mode = Mode::Composite;
    else throw UsageError(choice_error(flag, v, "firsthit, average, mip, minip, composite"));
  } else if (flag == "--threshold") {
    r.threshold = int(parse_int(flag, v, 0, 255));
  } else if (flag == "--opacity-limit") {
    r.opacity_limit = parse_real(flag, v, 0, 1);
  } else if (flag == "--tf") {
    try {
      r.tf = resolve_tf(v);
    } catch (const UsageError&) {
      throw;
    } catch (const Error& e) {
      throw UsageError(std::string("--tf: ") + e.what());
    }
    r.tf_set = true;
  } else if (flag == "--no-opacity-correction") {
    r.opacity_correction = false;
  } else if (flag == "--no-leap") {
    r.leap = false;
  } else if (flag == "--lanes") {
    const long p = parse_int(flag, v, 1, 8);
    if (p != 1 && p != 2 && p != 4 && p != 8) throw UsageError("--lanes: " + v + " is not 1, 2, 4 or 8");
    r.lanes = uint32_t(p);
  } else if (flag == "--template") {
    if (v == "calculus") r.template_method = TemplateMethod::Calculus;
    else if (v == "projections") r.template_method = TemplateMethod::Projections;
    else throw UsageError(choice_error(flag, v, "calculus, projections"));
  } else if (flag == "--shading") {
    if (v == "none") r.shade = false;
    else if (v == "phong") r.shade = true;
    else throw UsageError(choice_error(flag, v, "none, phong"));
  } else if (flag == "--normals") {
    if (v == "polygon") r.normals = NormalMethod::PolygonMean;
    else if (v == "polygon-sum") r.normals = NormalMethod::PolygonSum;
    else if (v == "gradient") r.normals = NormalMethod::Gradient;
    else if (v == "sobel") r.normals = NormalMethod::Sobel;
    else throw UsageError(choice_error(flag, v, "polygon-sum, polygon, gradient, sobel"));
  } else if (flag == "--material") {
    if (v == "value") r.white_material = false;
    else if (v == "white") r.white_material = true;
    else throw UsageError(choice_error(flag, v, "value, white"));
  } else if (flag == "--hit") {
    if (v == "voxel") r.subvoxel = false;
    else if (v == "subvoxel") r.subvoxel = true;
    else throw UsageError(choice_error(flag, v, "voxel, subvoxel"));
  } else if (flag == "--smooth") {
    const size_t c = v.find(',');
    if (c == std::string::npos) throw UsageError("--smooth: '" + v + "' is not K,THR_DEG");
    const long k = parse_int(flag, v.substr(0, c), 3, 5);
    if (k != 3 && k != 5) throw UsageError("--smooth: kernel " + v.substr(0, c) + " is not 3 or 5");
    r.smooth_k = int(k);
    r.smooth_thr = std::cos(parse_real(flag, v.substr(c + 1), 0, 180) * M_PI / 180.0);
  } else if (flag == "--light") {
    r.light = parse_vec(flag, v, true);
    r.light_set = true;
  } else if (flag == "--ka") {
    r.ka = parse_real(flag, v, 0, 1);
  } else if (flag == "--kd") {
    r.kd = parse_real(flag, v, 0, 1);
  } else if (flag == "--ks") {
    r.ks = parse_real(flag, v, 0, 1);
  } else if (flag == "--shininess") {
    r.shininess = parse_real(flag, v, 0, 1000);
  } else if (flag == "--max-jump") {
    r.max_jump = int(parse_int(flag, v, 1, 15));
  } else if (flag == "--warp") {
    if (v == "nearest") r.bilinear = false;
    else if (v == "bilinear") r.bilinear = true;
    else throw UsageError(choice_error(flag, v, "nearest, bilinear"));
  } else if (flag == "--preset") {
    if (v != "axial" && v != "sagittal" && v != "coronal") throw UsageError(choice_error(flag, v, "axial, sagittal, coronal"));
    o.slice.preset = v;
  } else if (flag == "--origin") {
    const auto p = parse_reals(flag, v, 3);
    o.slice.origin = std::array<double, 3>{p[0], p[1], p[2]};
  } else if (flag == "--axes") {
    const auto a = parse_reals(flag, v, 6);
    o.slice.axes = std::array<double, 6>{a[0], a[1], a[2], a[3], a[4], a[5]};
  } else if (flag == "--position") {
    o.slice.position = parse_real(flag, v, 0, 1);
  } else if (flag == "--trilinear") {
    o.slice.trilinear = true;
  } else if (flag == "--out") {
    o.out = v;
  } else if (flag == "--depth-out") {
    o.depth_out = v;
  } else if (flag == "--base-plane-out") {
    o.base_plane_out = v;
  } else if (flag == "--stats") {
    o.stats = true;
  } else if (flag == "--threads") {
    o.threads = int(parse_int(flag, v, 1, 256));
  } else if (flag == "--help") {
    o.help = true;
  }
}

bool is_surface(Mode m) { return m == Mode::FirstHit || m == Mode::Composite; }

}  // namespace

long parse_int(const std::string& flag, const std::string& text, long lo, long hi) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || std::isspace(static_cast<unsigned char>(text[0])))
    throw UsageError(flag + ": '" + text + "' is not an integer");
  if (v < lo || v > hi)
    throw UsageError(flag + ": " + text + " is out of range (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
  return v;
}

double parse_real(const std::string& flag, const std::string& text, double lo, double hi) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v) ||
      std::isspace(static_cast<unsigned char>(text[0])))
    throw UsageError(flag + ": '" + text + "' is not a number");
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << flag << ": " << text << " is out of range (" << lo << ".." << hi << ")";
    throw UsageError(s.str());
  }
  return v;
}

std::vector<double> parse_reals(const std::string& flag, const std::string& text, size_t count) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    const size_t c = text.find(',', start);
    out.push_back(parse_real(flag, text.substr(start, c == std::string::npos ? std::string::npos : c - start), -1e9, 1e9));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  if (out.size() != count)
    throw UsageError(flag + ": '" + text + "' has " + std::to_string(out.size()) + " numbers, expected " + std::to_string(count));
  return out;
}

CliParser::CliParser(std::string program) : program_(std::move(program)) {}

void CliParser::add_option(const std::string& flag, const std::string& metavar, const std::string& help,
                           std::function<void(const std::string&)> on_value) {
  extras_.push_back({flag, metavar, help, std::move(on_value), {}});
}

void CliParser::add_switch(const std::string& flag, const std::string& help, std::function<void()> on_set) {
  extras_.push_back({flag, "", help, {}, std::move(on_set)});
}

void CliParser::add_command(const std::string& name, const std::string& help) { commands_.emplace_back(name, help); }

CliOptions CliParser::parse(int argc, const char* const* argv) const {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parse(args);
}

CliOptions CliParser::parse(const std::vector<std::string>& args) const {
  CliOptions o;
  std::vector<std::string> positional;
  std::map<std::string, std::string> seen;  // flag -> value
  std::vector<std::pair<const Extra*, std::string>> extra_calls;

  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0) {
      if (arg.size() > 1 && arg[0] == '-') throw UsageError("unknown flag '" + arg + "'");
      positional.push_back(arg);
      continue;
    }
    std::string name = arg, value;
    bool inline_value = false;
    if (const size_t eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      inline_value = true;
    }
    const Flag* f = find_flag(name);
    const Extra* x = nullptr;
    for (const Extra& e : extras_)
      if (e.flag == name) x = &e;
    if (!f && !x) throw UsageError("unknown flag '" + name + "'");
    const bool takes_value = f ? f->metavar != nullptr : bool(x->on_value);
    if (takes_value && !inline_value) {
      if (i + 1 >= args.size()) throw UsageError(name + ": missing value " + (f ? f->metavar : x->metavar.c_str()));
      value = args[++i];
    }
    if (!takes_value && inline_value) throw UsageError(name + " takes no value");
    if (seen.count(name)) throw UsageError(name + " given twice");
    seen[name] = value;
    if (f) apply(name, value, o);
    else extra_calls.emplace_back(x, value);
  }
  if (o.help) return o;

  // Command and source.
  std::string command_names = "render or slice";
  for (const auto& c : commands_) command_names = c.first + ", " + command_names;
  if (positional.empty()) throw UsageError("missing command: " + command_names);
  o.command = positional[0];
  bool extra_command = false;
  for (const auto& c : commands_) extra_command |= o.command == c.first;
  if (o.command != "render" && o.command != "slice" && !extra_command)
    throw UsageError("unknown command '" + o.command + "' (" + command_names + ")");
  if (positional.size() > 2) throw UsageError("unexpected argument '" + positional[2] + "'");
  if (positional.size() == 2) {
    if (o.volume.phantom) throw UsageError("both a volume file '" + positional[1] + "' and --phantom given");
    o.source = positional[1];
  } else if (!o.volume.phantom) {
    throw UsageError("missing SOURCE: a volume file or --phantom NAME[:SIZE]");
  }
  if (o.volume.phantom)
    for (const char* g : {"--dims", "--type", "--endian"})
      if (seen.count(g)) throw UsageError(std::string(g) + " applies to raw files, not to --phantom");

  // Flags of the other command.
  const bool slice = o.command == "slice";
  for (const auto& [name, value] : seen) {
    const Flag* f = find_flag(name);
    if (!f) continue;
    if (extra_command) break;
    if (slice && f->scope == Scope::Render) throw UsageError(name + " is a render flag, not a slice flag");
    if (!slice && f->scope == Scope::Slice) throw UsageError(name + " is a slice flag, not a render flag");
  }

  // Conflicts.
  const bool angles = seen.count("--azimuth") || seen.count("--elevation");
  if (angles && seen.count("--vpn"))
    throw UsageError("--azimuth/--elevation and --vpn both give the view direction: use one");
  if (angles) {
    const double az = seen.count("--azimuth") ? parse_real("--azimuth", seen["--azimuth"], -1e6, 1e6) : 0;
    const double el = seen.count("--elevation") ? parse_real("--elevation", seen["--elevation"], -90, 90) : 0;
    o.angles = std::array<double, 2>{az, el};
    o.angles_axis = o.view.vup;
    view_from_angles(az, el, o.view, o.view.vup);  // --vup (default +y) is the axis they turn about
  }
  // A degenerate view or slice plane is a mistake in the command line (exit 2).
  try {
    if (!slice) check_view_directions(o.view.vpn, o.view.vup);
    if (slice && o.slice.axes) check_slice_axes(*o.slice.axes);
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError(std::string(slice ? "--axes: " : "--vpn/--vup: ") + e.what());
  }
  const Mode m = o.render.mode;
  if (o.render.shade && !is_surface(m))
    throw UsageError("--shading phong needs a surface: --mode firsthit or composite, not " + seen["--mode"]);
  if (!o.render.shade)
    for (const char* g : {"--normals", "--material", "--smooth", "--light", "--ka", "--kd", "--ks", "--shininess", "--max-jump"})
      if (seen.count(g)) throw UsageError(std::string(g) + " needs --shading phong");
  for (const char* g : {"--threshold", "--hit", "--material"})
    if (seen.count(g) && m != Mode::FirstHit) throw UsageError(std::string(g) + " applies to --mode firsthit only");
  for (const char* g : {"--opacity-limit", "--tf", "--no-opacity-correction"})
    if (seen.count(g) && m != Mode::Composite) throw UsageError(std::string(g) + " applies to --mode composite only");
  if (slice && o.slice.preset && o.slice.axes) throw UsageError("--preset and --axes both place the slice: use one");
  if (!extra_command && o.out.empty() && o.depth_out.empty() && o.base_plane_out.empty() && !o.stats)
    throw UsageError("nothing to do: give --out FILE (or --depth-out, --base-plane-out, --stats)");

  for (const auto& [x, value] : extra_calls) {
    try {
      if (x->on_value) x->on_value(value);
      else x->on_set();
    } catch (const UsageError&) {
      throw;
    } catch (const Error& e) {
      throw UsageError(x->flag + ": " + e.what());
    }
  }
  return o;
}

std::string CliParser::usage() const {
  std::ostringstream s;
  s << "Usage: ";
  for (const auto& c : commands_) s << program_ << " " << c.first << " SOURCE [flags]    " << c.second << "\n       ";
  s << program_ << " render SOURCE [flags]\n"
    << "       " << program_ << " slice SOURCE [flags]\n"
    << "SOURCE: a volume file (raw, .nrrd/.nhdr, .mhd/.mha, .den, .nii/.nii.gz/.hdr/.img), a DICOM series\n"
    << "        (its directory or one of its files) or --phantom NAME[:SIZE].\n"
    << "Flags (render: R, slice: S, both: no mark):\n";
  auto line = [&s](const std::string& flag, const std::string& metavar, const char* mark, const std::string& help) {
    std::string head = "  " + flag + (metavar.empty() ? "" : " " + metavar);
    if (head.size() < 34) head.resize(34, ' ');
    else head += "\n" + std::string(34, ' ');
    s << head << mark << help << "\n";
  };
  for (const Flag& f : kFlags)
    line(f.name, f.metavar ? f.metavar : "", f.scope == Scope::Render ? "R " : f.scope == Scope::Slice ? "S " : "  ", f.help);
  if (!extras_.empty()) {
    s << program_ << " flags:\n";
    for (const Extra& e : extras_) line(e.flag, e.metavar, "  ", e.help);
  }
  s << "Exit codes: 0 success, 1 the volume or the frame failed, 2 a bad command line.\n";
  return s.str();
}

Volume load_source(const CliOptions& o) {
  return load_volume(o.source, o.volume);
}

FrameConfig make_config(const CliOptions& o, const Volume& vol) {
  if (o.command == "slice") return make_slice_config(vol, o.slice, o.render.lanes);
  return make_frame_config(vol, o.view, o.render);
}

View turntable_view(const CliOptions& o, double step, int n) {
  View v = o.view;
  if (n == 0 || step == 0) return v;
  if (o.angles) {
    view_from_angles((*o.angles)[0] + step * n, (*o.angles)[1], v, o.angles_axis);
    return v;
  }
  const glm::dmat3 r = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(step * n), glm::normalize(o.view.vup)));
  v.vpn = r * v.vpn;
  v.vup = r * v.vup;
  return v;
}

}  // namespace tvr
