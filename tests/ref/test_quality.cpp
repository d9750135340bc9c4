// Image-quality checks of whole frames against analytic answers: surface normals recovered
// from shaded renders of a sphere (photometric stereo with three diffuse lights), compared
// with the sphere's true normal. Only the view's definition (ref/README.md section 1 and the
// viewport mapping of section 9) is taken from the code's spec; the geometry is computed here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tvr/regmap.h"
#include "tvr/renderer.h"
#include "tvr/volume.h"
#include "tvr/view.h"

using namespace tvr;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct V3 {
  double x, y, z;
};
V3 operator+(V3 p, V3 q) { return {p.x + q.x, p.y + q.y, p.z + q.z}; }
V3 operator*(double s, V3 p) { return {s * p.x, s * p.y, s * p.z}; }
double dot(V3 p, V3 q) { return p.x * q.x + p.y * q.y + p.z * q.z; }
V3 cross(V3 p, V3 q) { return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x}; }
V3 unit(V3 p) { return (1.0 / std::sqrt(dot(p, p))) * p; }

// The test sphere: radius 50 voxels about the centre of a 112^3 volume, value 200 inside.
// Binary: 200 where |p - c| <= R. Partial volume: 200 falling linearly to 0 over the two
// voxels around R (100 at R), as a scanner's point-spread blurs an edge.
constexpr int kSize = 112;
constexpr double kRadius = 50.0, kCentre = (kSize - 1) / 2.0;

Volume sphere(bool partial_volume) {
  Volume vol;
  vol.dims = {kSize, kSize, kSize};
  vol.name = partial_volume ? "partial-volume sphere" : "binary sphere";
  vol.data.resize(vol.size());
  for (int z = 0; z < kSize; ++z)
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const double d = std::sqrt(dot(V3{x - kCentre, y - kCentre, z - kCentre}, V3{x - kCentre, y - kCentre, z - kCentre}));
        const double v = partial_volume ? std::clamp(100.0 * (kRadius + 1.0 - d), 0.0, 200.0) : (d <= kRadius ? 200.0 : 0.0);
        vol.data[size_t(x) + size_t(kSize) * (y + size_t(kSize) * z)] = uint8_t(std::lround(v));
      }
  return vol;
}

struct Errors {
  double mean = 0, p95 = 0;
  size_t pixels = 0;
};

// An oblique view (azimuth 30, elevation 20 degrees), 2 pixels per voxel, three diffuse
// lights 26.6 degrees off the view direction; normals recovered per pixel by solving the 3x3
// system I_i = albedo * (n . L_i) and compared with the analytic normal over the inner 80 %
// of the sphere's disc (there n . L_i > 0 for every light).
Errors sphere_normal_error(const Volume& vol, RenderOptions options) {
  const double az = 30 * kPi / 180, el = 20 * kPi / 180;
  const V3 n{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
  const V3 vup{0, 1, 0};
  const V3 u = unit(cross(vup, n)), v = cross(n, u);
  const int px = 240;
  const double half = 60.0;  // window +-60 voxels over 240 pixels: 2 pixels per voxel

  View view;
  view.vrp = glm::dvec3(kCentre, kCentre, kCentre);
  view.vpn = {n.x, n.y, n.z};
  view.vup = {vup.x, vup.y, vup.z};
  view.window = std::array<double, 4>{-half, half, -half, half};
  view.viewport_w = view.viewport_h = px;

  options.mode = Mode::FirstHit;
  options.threshold = 100;
  options.shade = true;
  options.ka = 0;
  options.kd = 1;
  options.ks = 0;
  options.light_set = true;

  V3 lights[3];
  std::vector<uint32_t> shots[3];
  for (int i = 0; i < 3; ++i) {
    const double phi = (90 + 120 * i) * kPi / 180;
    lights[i] = unit(n + 0.5 * (std::cos(phi) * u + std::sin(phi) * v));
    options.light = {lights[i].x, lights[i].y, lights[i].z};
    const FrameConfig cfg = make_frame_config(vol, view, options);
    shots[i] = render_frame(cfg, vol, 0).image.rgba;
  }

  // Inverse of the light matrix (rows L_i), by the adjugate.
  const V3 c0 = cross(lights[1], lights[2]), c1 = cross(lights[2], lights[0]), c2 = cross(lights[0], lights[1]);
  const double det = dot(lights[0], c0);

  std::vector<double> err;
  for (int y = 0; y < px; ++y)
    for (int x = 0; x < px; ++x) {
      const double pu = -half + (x + 0.5) * (2 * half) / px, pv = half - (y + 0.5) * (2 * half) / px;
      const double r2 = pu * pu + pv * pv;
      if (r2 > 0.8 * 0.8 * kRadius * kRadius) continue;
      const V3 truth = (1.0 / kRadius) * (pu * u + pv * v + std::sqrt(kRadius * kRadius - r2) * n);
      double in[3];
      for (int i = 0; i < 3; ++i) in[i] = double(shots[i][size_t(y) * px + x] & 255);
      const V3 g = (1.0 / det) * (in[0] * c0 + in[1] * c1 + in[2] * c2);
      if (dot(g, g) == 0) {
        err.push_back(90.0);
        continue;
      }
      err.push_back(std::acos(std::clamp(dot(unit(g), truth), -1.0, 1.0)) * 180 / kPi);
    }
  Errors e;
  e.pixels = err.size();
  double sum = 0;
  for (double a : err) sum += a;
  e.mean = sum / double(err.size());
  std::sort(err.begin(), err.end());
  e.p95 = err[std::min(err.size() - 1, size_t(0.95 * double(err.size())))];
  return e;
}

struct Case {
  NormalMethod normals;
  bool subvoxel;
  int smooth_k;
  double smooth_deg;
  double max_binary, max_partial;  // bounds on the mean error (degrees)
};

std::string case_name(const Case& c) {
  std::ostringstream s;
  if (c.subvoxel) s << "--hit subvoxel, ";
  s << (c.normals == NormalMethod::PolygonSum    ? "polygon-sum"
        : c.normals == NormalMethod::PolygonMean ? "polygon"
        : c.normals == NormalMethod::Gradient    ? "gradient"
                                                 : "sobel");
  if (c.smooth_k) s << ", --smooth " << c.smooth_k << "," << c.smooth_deg;
  return s.str();
}

}  // namespace

TEST_CASE("quality: sphere normals recovered from renders against the analytic normal", "[ref][image]") {
  const Volume binary = sphere(false), partial = sphere(true);
  // Every normal method, on the hit voxel and at the sub-voxel crossing, without smoothing and
  // with smoothing at 30 and 60 degrees. Bounds on the mean error: the figures measured at this
  // commit with a margin of about 10 % (a regression shows), and below, the targets.
  const NormalMethod sum = NormalMethod::PolygonSum, mean = NormalMethod::PolygonMean, grad = NormalMethod::Gradient,
                     sobel = NormalMethod::Sobel;
  const std::vector<Case> cases = {
      {sum, false, 0, 0, 13.5, 13.5},   {sum, false, 5, 30, 9.5, 9.5},     {sum, false, 5, 60, 2.9, 2.9},
      {mean, false, 0, 0, 14.0, 14.0},  {mean, false, 5, 30, 10.0, 10.0},  {mean, false, 5, 60, 3.9, 3.9},
      {grad, false, 0, 0, 17.5, 3.4},   {grad, false, 3, 30, 17.0, 2.2},   {grad, false, 3, 60, 10.2, 2.2},
      {sobel, false, 0, 0, 7.0, 1.3},   {sobel, false, 3, 30, 3.5, 1.1},   {sobel, false, 3, 60, 3.4, 1.1},
      {sum, true, 0, 0, 13.0, 4.5},     {sum, true, 5, 30, 9.5, 1.7},      {sum, true, 5, 60, 2.9, 1.6},
      {mean, true, 0, 0, 13.0, 4.5},    {mean, true, 5, 30, 10.0, 1.8},    {mean, true, 5, 60, 4.7, 1.8},
      {grad, true, 0, 0, 13.5, 2.4},    {grad, true, 3, 30, 12.0, 2.2},    {grad, true, 3, 60, 5.2, 2.2},
      {sobel, true, 0, 0, 5.8, 1.3},    {sobel, true, 3, 30, 3.0, 1.2},    {sobel, true, 3, 60, 2.9, 1.2},
  };
  std::ostringstream table;
  table << std::fixed << std::setprecision(1);
  table << "| normals | binary sphere (mean, p95) | partial-volume sphere (mean, p95) |\n|---|---|---|\n";
  std::vector<Errors> binary_err, partial_err;
  for (const Case& c : cases) {
    RenderOptions options;
    options.normals = c.normals;
    options.subvoxel = c.subvoxel;
    options.smooth_k = c.smooth_k;
    options.smooth_thr = std::cos(c.smooth_deg * kPi / 180);
    const Errors eb = sphere_normal_error(binary, options), ep = sphere_normal_error(partial, options);
    table << "| " << case_name(c) << " | " << eb.mean << " deg, " << eb.p95 << " deg | " << ep.mean << " deg, " << ep.p95
          << " deg |\n";
    CHECK(eb.pixels > 20000);  // the inner 80 % of a 200-pixel disc
    CHECK(eb.mean < c.max_binary);
    CHECK(ep.mean < c.max_partial);
    binary_err.push_back(eb);
    partial_err.push_back(ep);
  }
  // The table on stdout, unwrapped (ctest keeps it in its log).
  std::cout << "sphere normal error, radius 50 voxels, 2 pixels per voxel, azimuth 30, elevation 20:\n" << table.str();
  auto at = [&](NormalMethod m, bool subvoxel, int k, double deg) {
    for (size_t i = 0; i < cases.size(); ++i)
      if (cases[i].normals == m && cases[i].subvoxel == subvoxel && cases[i].smooth_k == k && cases[i].smooth_deg == deg) return i;
    FAIL("no such case");
    return size_t(0);
  };
  // The targets: the partial-volume sphere within 3 degrees with the seed's polygon normals,
  // the sub-voxel hit and smoothing, and within 1.5 degrees with a gradient (the 3x3x3 Sobel;
  // central differences at the crossing give 2.1); the binary sphere within 5 degrees with
  // polygon normals and smoothing (at 60 degrees: at 30 the smoothing leaves out the
  // terraces' normals, 9 degrees).
  CHECK(partial_err[at(mean, true, 5, 30)].mean <= 3.0);
  CHECK(partial_err[at(mean, true, 5, 60)].mean <= 3.0);
  CHECK(partial_err[at(sobel, true, 0, 0)].mean <= 1.5);
  CHECK(binary_err[at(mean, true, 5, 60)].mean <= 5.0);
  CHECK(binary_err[at(sum, true, 5, 60)].mean <= 5.0);
  // The sub-voxel hit is what the partial-volume sphere's polygon normals gain from.
  CHECK(partial_err[at(mean, true, 5, 30)].mean < 0.5 * partial_err[at(mean, false, 5, 30)].mean);
}

namespace {

// Opacity (output alpha, 0..1) at the centre of a render of the slab phantom (value 200 for
// z in [24, 40) of a 64^3 volume: 16 voxels thick) seen at `tilt_deg` from its normal, with a
// TF of opacity alpha8/255 for the slab and 0 elsewhere; every pixel of the central 9x9 patch.
std::vector<double> slab_opacity(double tilt_deg, uint32_t alpha8, bool correct) {
  const Volume vol = make_phantom("slab:64");
  View view;
  const double t = tilt_deg * kPi / 180;
  view.vpn = {std::sin(t), 0, std::cos(t)};
  view.vup = {0, 1, 0};
  view.window = std::array<double, 4>{-8, 8, -8, 8};
  view.viewport_w = view.viewport_h = 32;
  RenderOptions options;
  options.mode = Mode::Composite;
  options.opacity_limit = 1;
  options.opacity_correction = correct;
  for (uint32_t v = 0; v < 256; ++v) options.tf[v] = v >= 100 ? pack_rgba(255, 255, 255, alpha8) : 0;
  options.tf_set = true;
  const Image img = render_frame(make_frame_config(vol, view, options), vol, 0).image;
  std::vector<double> out;
  for (int y = 12; y < 21; ++y)
    for (int x = 12; x < 21; ++x) out.push_back(double(img.rgba[size_t(y) * img.w + x] >> 24) / 255.0);
  return out;
}

}  // namespace

TEST_CASE("quality: a uniform slab's opacity follows its path length at 0, 20 and 40 degrees", "[ref][image]") {
  std::ostringstream table;
  table << std::fixed << std::setprecision(3) << "| alpha | tilt | path (voxels) | analytic | corrected | tolerance | uncorrected |\n|---|---|---|---|---|---|---|\n";
  for (uint32_t alpha8 : {10u, 20u, 40u}) {
    const double head_on = slab_opacity(0, alpha8, false)[0];
    for (double tilt : {0.0, 20.0, 40.0}) {
      // Beer-Lambert through the slab: 16 / cos(tilt) voxels of opacity alpha per voxel.
      const double path = 16.0 / std::cos(tilt * kPi / 180);
      const double analytic = 1.0 - std::pow(1.0 - alpha8 / 255.0, path);
      // The TF holds the per-step opacity in 8 bits (error <= 0.5/255), so over the 16 steps
      // the opacity may be off by 16 (1 - a)^15 0.5/255, a the per-step opacity; 2/255 more
      // for the compositor's rounding and the 8-bit output.
      const double step_alpha = 1.0 - std::pow(1.0 - alpha8 / 255.0, path / 16);
      const double tol = 16 * std::pow(1 - step_alpha + 0.5 / 255, 15) * 0.5 / 255 + 2.0 / 255;
      const std::vector<double> corrected = slab_opacity(tilt, alpha8, true), uncorrected = slab_opacity(tilt, alpha8, false);
      for (double a : corrected) CHECK(std::fabs(a - analytic) <= tol);
      if (tilt == 40.0) CHECK(analytic - head_on > 2 * tol);  // the test tells the two apart
      // The old behaviour: the same opacity at every angle.
      for (double a : uncorrected) CHECK(std::fabs(a - head_on) <= 1.0 / 255);
      table << "| " << alpha8 << "/255 | " << tilt << " | " << path << " | " << analytic << " | " << corrected[40] << " | "
            << tol << " | " << uncorrected[40] << " |\n";
    }
  }
  std::cout << "slab opacity against its path length:\n" << table.str();
}

TEST_CASE("quality: the register map refuses the options the core does not have", "[ref]") {
  const Volume vol = make_phantom("sphere:32");
  View view;
  view.vpn = {0.3, 0.2, 1};
  view.vup = {0, 1, 0};
  RenderOptions base;
  base.mode = Mode::FirstHit;
  base.shade = true;
  base.light_set = true;
  // What the core has: every normal method on the hit voxel, the value as material; MODE
  // bits 6 and 9 name the method (rtl/README.md).
  const std::pair<NormalMethod, uint32_t> methods[] = {{NormalMethod::PolygonSum, 0},
                                                       {NormalMethod::Gradient, 1u << 6},
                                                       {NormalMethod::PolygonMean, 1u << 9},
                                                       {NormalMethod::Sobel, (1u << 6) | (1u << 9)}};
  for (const auto& [m, bits] : methods) {
    RenderOptions o = base;
    o.normals = m;
    std::vector<RegWrite> w;
    CHECK_NOTHROW(w = register_writes(make_frame_config(vol, view, o)));
    for (const RegWrite& r : w)
      if (r.addr == reg::kMode) CHECK((r.data & ((1u << 6) | (1u << 9))) == bits);
  }
  // Opacity correction is in the TF table the host writes: the core has it.
  RenderOptions composite = base;
  composite.mode = Mode::Composite;
  composite.opacity_correction = true;
  CHECK_NOTHROW(register_writes(make_frame_config(vol, view, composite)));
  // Each option the core lacks is an error that names its flag, never a frame without it.
  struct Refused {
    const char* flag;
    void (*set)(RenderOptions&);
  };
  const Refused refused[] = {
      {"--hit subvoxel", [](RenderOptions& o) { o.subvoxel = true; }},
      {"--material white", [](RenderOptions& o) { o.white_material = true; }},
  };
  for (const Refused& r : refused) {
    RenderOptions o = base;
    r.set(o);
    const FrameConfig cfg = make_frame_config(vol, view, o);
    CHECK_THROWS_WITH(register_writes(cfg), Catch::Contains("register map: the core has no") && Catch::Contains(r.flag));
  }
}
