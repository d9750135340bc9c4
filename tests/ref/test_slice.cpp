// Tests of tvr::make_slice_config and tvr::slice_image (ref/README.md section 10).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <glm/glm.hpp>

#include "tvr/error.h"
#include "tvr/slice.h"

using namespace tvr;

namespace {

Volume random_volume(int nx, int ny, int nz, unsigned seed) {
  Volume vol;
  vol.dims = {nx, ny, nz};
  vol.name = "random";
  vol.data.resize(vol.size());
  std::mt19937 rng(seed);
  for (auto& v : vol.data) v = uint8_t(rng() & 255);
  return vol;
}

uint32_t gray(const Image& img, int x, int y) { return img.rgba[size_t(y) * img.w + x] & 255; }

}  // namespace

TEST_CASE("slice: axis-aligned presets equal the raw volume slices", "[ref]") {
  const Volume vol = random_volume(13, 11, 9, 1);
  for (bool tri : {false, true}) {
    SliceOptions opt;
    opt.trilinear = tri;
    for (int z = 0; z < 9; ++z) {
      opt.preset = "axial";
      opt.position = z / 8.0;
      opt.viewport_w = 13, opt.viewport_h = 11;
      const Image img = slice_image(make_slice_config(vol, opt, 4), vol);
      for (int y = 0; y < 11; ++y)
        for (int x = 0; x < 13; ++x) REQUIRE(gray(img, x, y) == vol.at(x, y, z));
      CHECK(img.rgba[0] >> 24 == 255u);
      CHECK(img.depth[0] == kNoDepth);
    }
    for (int y = 0; y < 11; ++y) {
      opt.preset = "coronal";
      opt.position = y / 10.0;
      opt.viewport_w = 13, opt.viewport_h = 9;
      const Image img = slice_image(make_slice_config(vol, opt, 2), vol);
      for (int z = 0; z < 9; ++z)
        for (int x = 0; x < 13; ++x) REQUIRE(gray(img, x, z) == vol.at(x, y, z));
    }
    for (int x = 0; x < 13; ++x) {
      opt.preset = "sagittal";
      opt.position = x / 12.0;
      opt.viewport_w = 11, opt.viewport_h = 9;
      const Image img = slice_image(make_slice_config(vol, opt, 1), vol);
      for (int z = 0; z < 9; ++z)
        for (int y = 0; y < 11; ++y) REQUIRE(gray(img, y, z) == vol.at(x, y, z));
    }
  }
}

TEST_CASE("slice: trilinear equals nearest at integer positions, interpolates between", "[ref]") {
  const Volume vol = random_volume(8, 8, 8, 2);
  FrameConfig cfg = make_slice_config(vol, SliceOptions{}, 4);
  cfg.out_w = 4, cfg.out_h = 4;
  cfg.slice_o = {1 << 16, 2 << 16, 3 << 16};
  cfg.slice_s = {1 << 16, 0, 1 << 16};  // integer steps along a diagonal
  cfg.slice_t = {0, 1 << 16, 0};
  cfg.trilinear = false;
  const Image nn = slice_image(cfg, vol);
  cfg.trilinear = true;
  const Image tri = slice_image(cfg, vol);
  CHECK(nn.rgba == tri.rgba);
  // Half way between (1,2,3) and (2,2,3): (v0 + v1 + 1) / 2 by the spec's rounding.
  cfg.out_w = 1, cfg.out_h = 1;
  cfg.slice_o = {(1 << 16) + (1 << 15), 2 << 16, 3 << 16};
  const uint32_t v0 = vol.at(1, 2, 3), v1 = vol.at(2, 2, 3);
  CHECK(gray(slice_image(cfg, vol), 0, 0) == (uint64_t(v0 + v1) * 128 * 65536 + (1u << 23)) >> 24);
  // Outside the volume: 0 (nearest) and taps reading 0 (trilinear).
  cfg.slice_o = {-(1 << 16) - (1 << 15), 2 << 16, 3 << 16};  // x = -1.5: all taps outside
  CHECK(gray(slice_image(cfg, vol), 0, 0) == 0);
  cfg.slice_o = {-(1 << 15), 2 << 16, 3 << 16};  // x = -0.5: half of voxel 0
  CHECK(gray(slice_image(cfg, vol), 0, 0) == (vol.at(0, 2, 3) * 128u * 65536u + (1u << 23)) >> 24);
}

TEST_CASE("slice: an oblique cut through a sphere is a disc of the expected radius", "[ref]") {
  const int n = 64;
  const double cen = 31.5, rad = 25.0;
  Volume vol;
  vol.dims = {n, n, n};
  vol.data.resize(vol.size());
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double dx = x - cen, dy = y - cen, dz = z - cen;
        vol.data[size_t(x) + size_t(n) * (y + size_t(n) * z)] = dx * dx + dy * dy + dz * dz <= rad * rad ? 200 : 0;
      }
  for (double offset : {0.0, 12.0}) {
    SliceOptions opt;
    opt.axes = std::array<double, 6>{1, 1, 0, 0.3, 0, 1};  // not orthogonal: Gram-Schmidt
    const glm::dvec3 nrm = glm::normalize(glm::cross(glm::dvec3(1, 1, 0), glm::dvec3(0.3, 0, 1)));
    const glm::dvec3 c = glm::dvec3(cen) + offset * nrm;
    opt.origin = std::array<double, 3>{c.x, c.y, c.z};
    opt.viewport_w = 200, opt.viewport_h = 160;
    opt.trilinear = true;
    const FrameConfig cfg = make_slice_config(vol, opt, 4);
    // Square, orthogonal pixels.
    const glm::dvec3 s(cfg.slice_s[0], cfg.slice_s[1], cfg.slice_s[2]), t(cfg.slice_t[0], cfg.slice_t[1], cfg.slice_t[2]);
    CHECK(std::abs(glm::length(s) - glm::length(t)) < 2.0);
    CHECK(std::abs(glm::dot(s, t)) / glm::dot(s, s) < 1e-4);
    const double px = glm::length(s) / 65536.0;  // voxels per pixel
    const Image img = slice_image(cfg, vol);
    long inside = 0;
    for (int y = 0; y < img.h; ++y)
      for (int x = 0; x < img.w; ++x) inside += gray(img, x, y) >= 100;
    const double measured = std::sqrt(inside / 3.14159265358979) * px;
    const double expected = std::sqrt(rad * rad - offset * offset);
    INFO("offset " << offset << ": disc radius " << measured << " vs " << expected);
    CHECK(std::abs(measured - expected) < 0.5);
  }
}

TEST_CASE("slice: anisotropic spacing keeps pixels square in world units", "[ref]") {
  Volume vol = random_volume(32, 32, 16, 3);
  vol.spacing = {0.5, 0.5, 2.0};
  SliceOptions opt;
  opt.preset = "coronal";  // x across (16 mm), z down (32 mm)
  opt.viewport_w = 64, opt.viewport_h = 64;
  const FrameConfig cfg = make_slice_config(vol, opt, 4);
  const double sx_mm = cfg.slice_s[0] / 65536.0 * 0.5, tz_mm = cfg.slice_t[2] / 65536.0 * 2.0;
  CHECK(sx_mm == Approx(tz_mm).epsilon(1e-4));
  CHECK(tz_mm == Approx(32.0 / 64).epsilon(1e-4));  // the 32 mm extent fills the height
}

TEST_CASE("slice: bad planes and options are errors", "[ref]") {
  const Volume vol = random_volume(8, 8, 8, 4);
  SliceOptions opt;
  opt.axes = std::array<double, 6>{0, 0, 0, 0, 1, 0};
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 4), Catch::Contains("first direction is zero"));
  opt.axes = std::array<double, 6>{1, 0, 0, 0, 0, 0};
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 4), Catch::Contains("second direction is zero"));
  opt.axes = std::array<double, 6>{1, 2, 3, -2, -4, -6};
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 4), Catch::Contains("parallel"));
  opt.axes.reset();
  opt.preset = "frontal";
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 4), Catch::Contains("unknown preset"));
  opt.preset = "axial";
  opt.axes = std::array<double, 6>{1, 0, 0, 0, 1, 0};
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 4), Catch::Contains("choose one"));
  opt.axes.reset();
  opt.viewport_w = 0;
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 4), Catch::Contains("viewport"));
  opt.viewport_w = 16;
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 3), Catch::Contains("lanes"));
  opt.origin = std::array<double, 3>{3, 3, 40};
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 4), Catch::Contains("does not cut"));
  opt.origin.reset();
  opt.position = 1.5;
  CHECK_THROWS_WITH(make_slice_config(vol, opt, 4), Catch::Contains("position"));
  opt.position = 0.5;
  const FrameConfig cfg = make_slice_config(vol, opt, 4);
  const Volume other = random_volume(8, 8, 9, 5);
  CHECK_THROWS_WITH(slice_image(cfg, other), Catch::Contains("dims"));
}
