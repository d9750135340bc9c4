// Tests of tvr::warp_image and configure_warp (ref/README.md section 9).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "tvr/error.h"
#include "tvr/renderer.h"
#include "tvr/view.h"
#include "tvr/warp.h"

using namespace tvr;

namespace {

constexpr double kPi = 3.14159265358979323846;

BasePlaneImage random_bp(int w, int h, unsigned seed) {
  BasePlaneImage bp;
  bp.w = w;
  bp.h = h;
  bp.px.resize(size_t(w) * h);
  std::mt19937 rng(seed);
  for (auto& p : bp.px) {
    p.rgba = rng();
    p.depth = uint16_t(rng() % 300);
  }
  return bp;
}

// A world-space sphere (radius rad around the volume centre) sampled on voxel centres.
Volume world_sphere(std::array<int, 3> dims, std::array<double, 3> spacing, double rad) {
  Volume vol;
  vol.dims = dims;
  vol.spacing = spacing;
  vol.name = "world sphere";
  vol.data.resize(vol.size());
  for (int z = 0; z < dims[2]; ++z)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x) {
        const double dx = (x - (dims[0] - 1) / 2.0) * spacing[0], dy = (y - (dims[1] - 1) / 2.0) * spacing[1],
                     dz = (z - (dims[2] - 1) / 2.0) * spacing[2];
        vol.data[size_t(x) + size_t(dims[0]) * (y + size_t(dims[1]) * z)] = dx * dx + dy * dy + dz * dz <= rad * rad ? 200 : 0;
      }
  return vol;
}

struct Circle {
  double cx, cy, r, max_dev;
};

// Centre (mean of hit pixel centres), radius (from the area), and the radial deviation: the
// largest distance from the fitted circle of a pixel centre that lies on the wrong side of it.
Circle fit_circle(const Image& img) {
  double sx = 0, sy = 0;
  long count = 0;
  auto hit = [&](int x, int y) { return img.depth[size_t(y) * img.w + x] != kNoDepth; };
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x)
      if (hit(x, y)) sx += x + 0.5, sy += y + 0.5, ++count;
  Circle c{sx / count, sy / count, std::sqrt(count / kPi), 0};
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) {
      const double d = std::hypot(x + 0.5 - c.cx, y + 0.5 - c.cy);
      if (hit(x, y) != (d < c.r)) c.max_dev = std::max(c.max_dev, std::abs(d - c.r));
    }
  return c;
}

}  // namespace

TEST_CASE("warp: nearest with the identity map copies the base plane", "[ref]") {
  const BasePlaneImage bp = random_bp(7, 5, 1);
  FrameConfig cfg;
  cfg.out_w = 9, cfg.out_h = 6;
  const Image img = warp_image(cfg, bp);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 9; ++x) {
      const size_t o = size_t(y) * 9 + x;
      if (x < 7 && y < 5) {
        CHECK(img.rgba[o] == bp.at(x, y).rgba);
        CHECK(img.depth[o] == bp.at(x, y).depth);
      } else {
        CHECK(img.rgba[o] == 0u);
        CHECK(img.depth[o] == kNoDepth);
      }
    }
}

TEST_CASE("warp: bilinear weights and rounding", "[ref]") {
  BasePlaneImage bp = random_bp(2, 2, 2);
  bp.at(0, 0).rgba = pack_rgba(0, 10, 255, 1);
  bp.at(1, 0).rgba = pack_rgba(100, 11, 0, 2);
  bp.at(0, 1).rgba = pack_rgba(200, 12, 255, 3);
  bp.at(1, 1).rgba = pack_rgba(50, 13, 0, 4);
  FrameConfig cfg;
  cfg.bilinear = true;
  cfg.out_w = 1, cfg.out_h = 1;
  // At integer coordinates bilinear equals nearest.
  CHECK(warp_image(cfg, bp).rgba[0] == bp.at(0, 0).rgba);
  // u = 0.25, v = 0.75: weights (192*64, 64*64, 192*192, 64*192) / 2^16.
  cfg.warp_t = {1 << 14, 3 << 14};
  const Image img = warp_image(cfg, bp);
  auto expect = [&](int ch) {
    const int64_t p[4] = {(bp.at(0, 0).rgba >> (8 * ch)) & 255, (bp.at(1, 0).rgba >> (8 * ch)) & 255,
                          (bp.at(0, 1).rgba >> (8 * ch)) & 255, (bp.at(1, 1).rgba >> (8 * ch)) & 255};
    return uint32_t((192 * 64 * p[0] + 64 * 64 * p[1] + 192 * 192 * p[2] + 64 * 192 * p[3] + 32768) >> 16);
  };
  for (int ch = 0; ch < 4; ++ch) CHECK(((img.rgba[0] >> (8 * ch)) & 255) == expect(ch));
  CHECK(img.depth[0] == bp.at(0, 1).depth);  // nearest: (0.25, 0.75) -> (0, 1)
  // Half outside: taps beyond the base plane are background.
  cfg.warp_t = {-(1 << 15), 0};
  CHECK((warp_image(cfg, bp).rgba[0] & 255) == (128u * 256u * 0u + 32768u) >> 16);
  CHECK(((warp_image(cfg, bp).rgba[0] >> 8) & 255) == (128u * 256u * 10u + 32768u) >> 16);
}

TEST_CASE("configure_warp: an axis-aligned view maps pixel centres to ray centres", "[ref]") {
  Volume vol;
  vol.dims = {16, 16, 16};
  vol.data.assign(vol.size(), 0);
  View view;  // VPN +z, VUP +y
  view.viewport_w = 16, view.viewport_h = 16;
  view.window = std::array<double, 4>{-8, 8, -8, 8};
  const FrameConfig cfg = make_frame_config(vol, view, RenderOptions{});
  REQUIRE(cfg.k_axis == 2);
  // u = x, v = y: pixel (x, y) is ray (x, 15 - y).
  CHECK(cfg.warp_m == std::array<int32_t, 4>{65536, 0, 0, -65536});
  CHECK(cfg.warp_t == std::array<int32_t, 2>{0, 15 * 65536});
  // Twice the pixels: half steps, the first centre a quarter ray before ray 0.
  view.viewport_w = 32, view.viewport_h = 32;
  const FrameConfig c2 = make_frame_config(vol, view, RenderOptions{});
  CHECK(c2.warp_m == std::array<int32_t, 4>{32768, 0, 0, -32768});
  CHECK(c2.warp_t == std::array<int32_t, 2>{-16384, 15 * 65536 + 16384});
}

TEST_CASE("configure_warp: a window that does not fit Q15.16 is an error", "[ref]") {
  Volume vol;
  vol.dims = {8, 8, 8};
  vol.data.assign(vol.size(), 0);
  View view;
  view.viewport_w = 1024, view.viewport_h = 1024;
  view.window = std::array<double, 4>{-1e6, 1e6, -1e6, 1e6};
  CHECK_THROWS_WITH(make_frame_config(vol, view, RenderOptions{}), Catch::Contains("Q15.16"));
}

TEST_CASE("warp: a sphere renders as a centred circle at every angle", "[ref][image]") {
  // One pixel per (largest) voxel spacing: the voxel staircase stays under a pixel.
  struct Case {
    std::array<int, 3> dims;
    std::array<double, 3> spacing;
    double rad;
  };
  for (const Case& vc : {Case{{48, 48, 48}, {1, 1, 1}, 18}, Case{{64, 52, 32}, {1, 1.2, 2}, 28}}) {
    const Volume vol = world_sphere(vc.dims, vc.spacing, vc.rad);
    const double unit = vc.spacing[2], half = vc.rad + 8;  // world units per pixel, window half size
    const int size = int(std::lround(2 * half / unit));
    const double expected = vc.rad / unit, mid = size / 2.0;
    std::vector<std::pair<View, std::string>> views;
    for (double az : {0, 30, 45, 60, 90, 135, 210})
      for (double el : {0, 30, 45, 60, 90}) {
        View v;
        view_from_angles(az, el, v);
        views.push_back({v, "az " + std::to_string(int(az)) + " el " + std::to_string(int(el))});
      }
    View roll;
    view_from_angles(40, 20, roll);
    roll.vup = glm::normalize(glm::cross(roll.vpn, glm::dvec3(1, 0.3, 0)));
    views.push_back({roll, "roll"});
    double rmin = 1e9, rmax = 0, worst_dev = 0;
    for (auto& [view, name] : views) {
      view.viewport_w = size, view.viewport_h = size;
      view.window = std::array<double, 4>{-half, half, -half, half};
      RenderOptions opt;
      opt.threshold = 100;
      opt.bilinear = false;
      const FrameResult res = render_frame(make_frame_config(vol, view, opt), vol, 1);
      const Circle c = fit_circle(res.image);
      INFO(name << " spacing z " << vc.spacing[2] << ": centre " << c.cx << "," << c.cy << " r " << c.r << " dev " << c.max_dev);
      CHECK(std::abs(c.cx - mid) < 0.5);
      CHECK(std::abs(c.cy - mid) < 0.5);
      CHECK(c.max_dev < 1.0);
      CHECK(std::abs(c.r - expected) < 1.0);
      rmin = std::min(rmin, c.r), rmax = std::max(rmax, c.r), worst_dev = std::max(worst_dev, c.max_dev);
    }
    WARN("sphere silhouette over " << views.size() << " views, spacing z " << vc.spacing[2] << ": radius " << rmin << " .. "
                                   << rmax << " px (expected " << expected << "), worst radial deviation " << worst_dev << " px");
    CHECK(rmax - rmin < 1.0);
  }
  // The VRP moves the circle: VRP = centre + 5 u - 3 v puts the sphere 5 units left, 3 up.
  const Volume vol = world_sphere({48, 48, 48}, {1, 1, 1}, 18);
  View view;
  view_from_angles(30, 20, view);
  view.viewport_w = 96, view.viewport_h = 96;
  view.window = std::array<double, 4>{-30, 30, -30, 30};
  const ViewBasis b = view_basis(vol, view);
  view.vrp = b.vrp + 5.0 * b.u - 3.0 * b.v;
  RenderOptions opt;
  opt.threshold = 100;
  opt.bilinear = false;
  const Circle c = fit_circle(render_frame(make_frame_config(vol, view, opt), vol, 1).image);
  CHECK(std::abs(c.cx - (48 - 5 * 1.6)) < 0.5);
  CHECK(std::abs(c.cy - (48 - 3 * 1.6)) < 0.5);  // 3 units up in v: y is down
}
