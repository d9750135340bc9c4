// Tests of tvr::Shade, normalize_q14 and configure_shading (ref/README.md section 8).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "tvr/error.h"
#include "tvr/shade.h"
#include "tvr/view.h"

using namespace tvr;

namespace {

constexpr double kPi = 3.14159265358979323846;

FrameConfig shade_cfg() {
  FrameConfig cfg;
  cfg.mode = Mode::FirstHit;
  cfg.shade = true;
  cfg.k_axis = 2;
  cfg.view = {0, 0, 16384};
  cfg.light = {0, 0, 16384};
  cfg.rsqrt = make_rsqrt_lut();
  cfg.spec = make_spec_lut(16);
  return cfg;
}

double angle_deg(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  const double d = p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  const double lp = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), lq = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  return std::acos(std::clamp(d / (lp * lq), -1.0, 1.0)) * 180.0 / kPi;
}

std::array<double, 3> dbl(const Normal& n) { return {double(n[0]), double(n[1]), double(n[2])}; }

// A base plane whose hit surface is k = f(c, r), every pixel hit, depth = k.
template <class F>
BasePlaneImage surface(int w, int h, F f) {
  BasePlaneImage bp;
  bp.w = w;
  bp.h = h;
  bp.px.resize(size_t(w) * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      BpPixel& p = bp.at(c, r);
      const int k = f(c, r);
      p.rgba = gray_rgba(200);
      p.depth = uint16_t(k);
      p.hit_a = uint16_t(c);
      p.hit_b = uint16_t(r);
      p.hit_k = uint16_t(k);
    }
  return bp;
}

// Analytic sphere of value 200 (radius rad, centre cen) in an n^3 volume; soft: the value
// falls linearly from 200 to 0 over two voxels around the radius (value 100 at rad).
Volume sphere_volume(int n, double rad, double cen, bool soft) {
  Volume vol;
  vol.dims = {n, n, n};
  vol.name = "test sphere";
  vol.data.resize(vol.size());
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double dx = x - cen, dy = y - cen, dz = z - cen;
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double v = soft ? std::clamp(100.0 * (rad + 1.0 - d), 0.0, 200.0) : (d <= rad ? 200.0 : 0.0);
        vol.data[size_t(x) + size_t(n) * (y + size_t(n) * z)] = uint8_t(std::lround(v));
      }
  return vol;
}

// First hit along +z from z = 0 (k_axis 2, k_dir 0, template 0): the axis-aligned base plane.
BasePlaneImage first_hit_z(const Volume& vol, int threshold) {
  BasePlaneImage bp;
  bp.w = vol.nx();
  bp.h = vol.ny();
  bp.px.resize(size_t(bp.w) * bp.h);
  for (int y = 0; y < vol.ny(); ++y)
    for (int x = 0; x < vol.nx(); ++x) {
      BpPixel& p = bp.at(x, y);
      p.rgba = gray_rgba(0);
      for (int z = 0; z < vol.nz(); ++z)
        if (vol.at(x, y, z) >= threshold) {
          p.rgba = gray_rgba(vol.at(x, y, z));
          p.depth = uint16_t(z);
          p.hit_a = uint16_t(x), p.hit_b = uint16_t(y), p.hit_k = uint16_t(z);
          break;
        }
    }
  return bp;
}

// Mean angle (degrees) between the shaded normals and the true sphere normals at the hits.
double mean_sphere_error(const BasePlaneImage& bp, const std::vector<Normal>& n, double cen) {
  double sum = 0;
  int count = 0;
  for (int r = 0; r < bp.h; ++r)
    for (int c = 0; c < bp.w; ++c) {
      const BpPixel& p = bp.at(c, r);
      if (!p.hit()) continue;
      const std::array<double, 3> truth{p.hit_a - cen, p.hit_b - cen, p.hit_k - cen};
      sum += angle_deg(dbl(n[size_t(r) * bp.w + c]), truth);
      ++count;
    }
  return sum / count;
}

}  // namespace

TEST_CASE("normalize: unit length and direction over all magnitudes", "[ref]") {
  const auto lut = make_rsqrt_lut();
  std::mt19937 rng(7);
  double worst_len = 0, worst_angle = 0;
  for (int i = 0; i < 200000; ++i) {
    const int bits = 1 + int(rng() % 28);
    std::uniform_int_distribution<int32_t> d(-(1 << bits), 1 << bits);
    Normal v{d(rng), d(rng), d(rng)};
    if (!(v[0] | v[1] | v[2])) continue;
    const Normal n = normalize_q14(v, lut);
    const double len = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
    worst_len = std::max(worst_len, std::abs(len / 16384.0 - 1.0));
    worst_angle = std::max(worst_angle, angle_deg(dbl(n), dbl(v)));
  }
  WARN("worst |n|/2^14 - 1 = " << worst_len << ", worst angle " << worst_angle << " deg");
  CHECK(worst_len < 0.003);
  CHECK(worst_angle < 0.1);
  // Exact cases.
  CHECK(normalize_q14({0, 0, 1}, lut)[2] > 16340);
  CHECK(normalize_q14({0, 0, -1}, lut)[2] < -16340);
  CHECK(normalize_q14({0, 0, 0}, lut) == Normal{0, 0, 0});
}

TEST_CASE("shade: phong on hand-computed values", "[ref]") {
  FrameConfig cfg = shade_cfg();
  const Shade sh(cfg);
  // n = L = V: full diffuse, spec_lut[255] = 255 -> highlight (77*255+128)>>8 = 77.
  CHECK(sh.phong(pack_rgba(200, 100, 50, 7), {0, 0, 16384}) == pack_rgba(255, 177, 127, 7));
  // n perpendicular to L = V: ambient only, (c*51*2^14) >> 22.
  CHECK(sh.phong(pack_rgba(200, 100, 50, 255), {16384, 0, 0}) == pack_rgba(39, 19, 9, 255));
  // n at 60 degrees: ndl = 8192, diff part kd*8192, rdv = 2*8192*8192/2^14 - 16384 = -8192 -> spec 0.
  cfg.ks = 0;
  const Shade sh2(cfg);
  const int32_t s60 = int32_t(std::lround(16384 * std::sin(kPi / 3)));
  const uint32_t lit = (51u << 14) + 205u * 8192u;
  CHECK(sh2.phong(gray_rgba(200), {s60, 0, 8192}) == gray_rgba((200u * lit) >> 22));
}

TEST_CASE("shade: flat surface faces the viewer", "[ref]") {
  for (int vk : {16384, -16384}) {
    FrameConfig cfg = shade_cfg();
    cfg.view = {0, 0, vk};
    cfg.light = {0, 0, vk};
    const BasePlaneImage bp = surface(8, 6, [](int, int) { return 5; });
    const Volume vol;
    const auto n = Shade(cfg).normals(bp, vol);
    for (const Normal& x : n) {
      CHECK(x[0] == 0);
      CHECK(x[1] == 0);
      CHECK(std::abs(x[2] - vk) <= 33);  // the normaliser's 0.2 %
    }
  }
}

TEST_CASE("shade: tilted and anisotropic planes", "[ref]") {
  FrameConfig cfg = shade_cfg();
  const BasePlaneImage bp = surface(8, 8, [](int c, int) { return c; });  // k = a
  const Volume vol;
  auto n = Shade(cfg).normals(bp, vol);
  // Interior pixels: the plane k = a has the normal (-1, 0, 1)/sqrt 2.
  CHECK(angle_deg(dbl(n[3 * 8 + 3]), {-1, 0, 1}) < 0.1);
  // Border pixels (fewer polygons) have the same normal on a plane.
  CHECK(angle_deg(dbl(n[0]), {-1, 0, 1}) < 0.1);

  // Spacing 2 along k (through configure_shading): world plane z = 2x, normal (-2, 0, 1).
  Volume aniso;
  aniso.dims = {8, 8, 8};
  aniso.spacing = {1, 1, 2};
  ViewBasis basis;
  basis.n = {0, 0, 1}, basis.u = {1, 0, 0}, basis.v = {0, 1, 0}, basis.vrp = {0, 0, 0};
  basis.window = {-1, 1, -1, 1};
  RenderOptions opt;
  opt.shade = true;
  configure_shading(cfg, aniso, basis, opt);
  CHECK(cfg.normal_scale == std::array<uint32_t, 3>{128, 128, 256});
  CHECK(cfg.gradient_scale == std::array<uint32_t, 3>{256, 256, 128});
  n = Shade(cfg).normals(bp, aniso);
  CHECK(angle_deg(dbl(n[3 * 8 + 3]), {-2, 0, 1}) < 0.1);
}

TEST_CASE("shade: missing neighbours and depth jumps drop polygons", "[ref]") {
  FrameConfig cfg = shade_cfg();
  cfg.max_jump = 2;
  // A step of 5 in k between columns 3 and 4: no polygon crosses it.
  BasePlaneImage bp = surface(8, 8, [](int c, int) { return c < 4 ? 2 : 7; });
  bp.at(6, 6).depth = kNoDepth;  // a hole
  const Volume vol;
  const auto n = Shade(cfg).normals(bp, vol);
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) {
      if (c == 6 && r == 6) {
        CHECK(n[size_t(r) * 8 + c] == Normal{0, 0, 0});
        continue;
      }
      CHECK(angle_deg(dbl(n[size_t(r) * 8 + c]), {0, 0, 1}) < 0.1);
    }
  // An isolated pixel: no valid polygon -> V exactly.
  BasePlaneImage one = surface(1, 1, [](int, int) { return 3; });
  cfg.view = {1000, 2000, 16000};
  CHECK(Shade(cfg).normals(one, vol)[0] == Normal{1000, 2000, 16000});
}

TEST_CASE("shade: smoothing keeps a crease sharp above the threshold", "[ref]") {
  FrameConfig cfg = shade_cfg();
  // Two planes at 90 degrees meeting at column 8: normals (-1,0,1) and (1,0,1).
  const BasePlaneImage bp = surface(17, 9, [](int c, int) { return c <= 8 ? c : 16 - c; });
  const Volume vol;
  const Shade raw(cfg);
  const auto n = raw.normals(bp, vol);
  cfg.smooth_k = 5;
  cfg.smooth_thr = int32_t(std::lround(16384 * std::cos(20 * kPi / 180)));
  const auto sharp = Shade(cfg).smooth(bp, n);
  cfg.smooth_thr = -16384;  // everything averages
  const auto blurred = Shade(cfg).smooth(bp, n);
  const int r = 4;
  for (int c : {3, 4, 5, 6, 7}) {
    CHECK(angle_deg(dbl(sharp[size_t(r) * 17 + c]), {-1, 0, 1}) < 0.2);
    CHECK(angle_deg(dbl(sharp[size_t(r) * 17 + 16 - c]), {1, 0, 1}) < 0.2);
  }
  CHECK(angle_deg(dbl(blurred[size_t(r) * 17 + 7]), {-1, 0, 1}) > 5.0);
  // Smoothing off returns the input.
  cfg.smooth_k = 0;
  CHECK(Shade(cfg).smooth(bp, n) == n);
}

TEST_CASE("shade: sphere normals, polygon and gradient, smoothing reduces the error", "[ref]") {
  const int size = 48;
  const double cen = 23.5, rad = 18.0;
  for (bool soft : {false, true}) {
    const Volume vol = sphere_volume(size, rad, cen, soft);
    const BasePlaneImage bp = first_hit_z(vol, 100);
    FrameConfig cfg = shade_cfg();
    cfg.view = {0, 0, -16384};  // rays along +z: the viewer is at -z
    cfg.light = cfg.view;
    cfg.max_jump = 4;
    const auto n = Shade(cfg).normals(bp, vol);
    const double e_poly = mean_sphere_error(bp, n, cen);
    cfg.smooth_thr = int32_t(std::lround(16384 * std::cos(60 * kPi / 180)));
    cfg.smooth_k = 3;
    const double e_k3 = mean_sphere_error(bp, Shade(cfg).smooth(bp, n), cen);
    cfg.smooth_k = 5;
    const double e_k5 = mean_sphere_error(bp, Shade(cfg).smooth(bp, n), cen);
    cfg.smooth_k = 0;
    cfg.normals = NormalMethod::Gradient;
    const double e_grad = mean_sphere_error(bp, Shade(cfg).normals(bp, vol), cen);
    WARN((soft ? "soft" : "binary") << " sphere r=" << rad << " mean normal error (deg): polygon " << e_poly
                                    << ", K=3 " << e_k3 << ", K=5 " << e_k5 << ", gradient " << e_grad);
    CHECK(e_poly < 10.0);
    CHECK(e_k3 < e_poly);
    CHECK(e_k5 < e_k3);
    CHECK(e_k5 < 4.0);
    // Central differences of a binary volume take 26 directions only; of a smooth one, any.
    CHECK(e_grad < (soft ? 5.0 : 25.0));
  }
}

TEST_CASE("shade: run shades only hit pixels, keeps alpha and depth", "[ref]") {
  FrameConfig cfg = shade_cfg();
  BasePlaneImage bp = surface(4, 4, [](int, int) { return 1; });
  bp.at(1, 1).depth = kNoDepth;
  bp.at(1, 1).rgba = pack_rgba(10, 20, 30, 40);
  bp.at(2, 2).rgba = pack_rgba(100, 100, 100, 99);
  const BasePlaneImage before = bp;
  const Volume vol;
  cfg.shade = false;
  Shade(cfg).run(bp, vol);
  CHECK(bp.px.size() == before.px.size());
  for (size_t i = 0; i < bp.px.size(); ++i) CHECK(bp.px[i].rgba == before.px[i].rgba);
  cfg.shade = true;
  Shade(cfg).run(bp, vol);
  CHECK(bp.at(1, 1).rgba == pack_rgba(10, 20, 30, 40));
  CHECK((bp.at(2, 2).rgba >> 24) == 99u);
  CHECK(bp.at(2, 2).rgba != before.at(2, 2).rgba);
  for (size_t i = 0; i < bp.px.size(); ++i) CHECK(bp.px[i].depth == before.px[i].depth);
  cfg.mode = Mode::Mip;
  CHECK_THROWS_AS(Shade(cfg).run(bp, vol), Error);
}

TEST_CASE("configure_shading: vectors, scales, coefficients and errors", "[ref]") {
  Volume vol;
  vol.dims = {4, 4, 4};
  ViewBasis basis;
  basis.n = glm::normalize(glm::dvec3(1, 2, 3));
  basis.u = {1, 0, 0}, basis.v = {0, 1, 0}, basis.vrp = {0, 0, 0};
  basis.window = {-1, 1, -1, 1};
  RenderOptions opt;
  opt.shade = true;
  FrameConfig cfg;
  cfg.k_axis = 0;  // (a, b, k) = (y, z, x)
  configure_shading(cfg, vol, basis, opt);
  CHECK(cfg.view[0] == std::lround(16384 * basis.n.y));
  CHECK(cfg.view[1] == std::lround(16384 * basis.n.z));
  CHECK(cfg.view[2] == std::lround(16384 * basis.n.x));
  CHECK(cfg.light == cfg.view);
  CHECK(cfg.ka == 51);
  CHECK(cfg.kd == 205);
  CHECK(cfg.ks == 77);
  CHECK(cfg.smooth_thr == std::lround(16384 * 0.8));
  CHECK(cfg.rsqrt == make_rsqrt_lut());
  CHECK(cfg.spec == make_spec_lut(16));
  opt.light = {0, 0, 5};
  opt.light_set = true;
  configure_shading(cfg, vol, basis, opt);
  CHECK(cfg.light == std::array<int32_t, 3>{0, 16384, 0});

  RenderOptions bad = opt;
  bad.light = {0, 0, 0};
  CHECK_THROWS_WITH(configure_shading(cfg, vol, basis, bad), Catch::Contains("light"));
  bad = opt;
  bad.ka = 1.5;
  CHECK_THROWS_WITH(configure_shading(cfg, vol, basis, bad), Catch::Contains("ka"));
  bad = opt;
  bad.smooth_k = 4;
  CHECK_THROWS_WITH(configure_shading(cfg, vol, basis, bad), Catch::Contains("smoothing"));
  bad = opt;
  bad.max_jump = 0;
  CHECK_THROWS_WITH(configure_shading(cfg, vol, basis, bad), Catch::Contains("max jump"));
  bad = opt;
  bad.mode = Mode::Mip;
  CHECK_THROWS_WITH(configure_shading(cfg, vol, basis, bad), Catch::Contains("surface"));
}

TEST_CASE("shade: the white material lights every hit as rgb 255", "[ref]") {
  FrameConfig cfg = shade_cfg();
  cfg.white_material = true;
  BasePlaneImage bp = surface(6, 5, [](int c, int) { return 10 + c / 3; });
  for (size_t i = 0; i < bp.px.size(); ++i) bp.px[i].rgba = gray_rgba(uint32_t(60 + 20 * i % 190));
  Volume vol;
  const Shade shade(cfg);
  const std::vector<Normal> n = shade.normals(bp, vol);
  BasePlaneImage lit = bp;
  shade.run(lit, vol);
  for (size_t i = 0; i < bp.px.size(); ++i) CHECK(lit.px[i].rgba == shade.phong(0xFFFFFFFFu, n[i]));
}
