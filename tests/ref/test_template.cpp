// Tests of tvr::TemplateGen and of the template lines make_frame_config() chooses
// (ref/README.md sections 1 and 2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "test_volumes.h"
#include "tvr/template_gen.h"
#include "tvr/error.h"
#include "tvr/view.h"

using namespace tvr;

namespace {
// The line make_frame_config() builds for slope m, through a volume whose k axis has nk voxels.
LineParams line_for(double m, int nk, TemplateMethod method) {
  Volume vol;
  vol.dims = {4, 4, nk};
  vol.data.assign(vol.size(), 0);
  View view = tvr_test::view_along(-m, 0, 1);  // rays along -vpn: d = (m, 0, -1)
  RenderOptions o;
  o.template_method = method;
  const FrameConfig cfg = make_frame_config(vol, view, o);
  REQUIRE(cfg.k_axis == 2);
  // k = z, a = x.
  return cfg.line_a;
}
}  // namespace

TEST_CASE("template: calculus is the rounded fixed-point line", "[ref]") {
  for (double m : {0.0, 0.1, -0.25, 0.333, -0.5, 0.7071, -0.9, 0.999}) {
    for (int nk : {1, 2, 17, 64, 256}) {
      const LineParams p = line_for(m, nk, TemplateMethod::Calculus);
      const std::vector<int> t = TemplateGen::line(p, nk);
      REQUIRE(int(t.size()) == nk);
      CHECK(p.num == uint32_t(std::lround(std::fabs(m) * 65536)));
      for (int s = 0; s < nk; ++s) {
        const int mag = int((int64_t(s) * p.num + 32768) >> 16);
        REQUIRE(t[size_t(s)] == (m < 0 ? -mag : mag));
      }
    }
  }
}

TEST_CASE("template: projections end exactly at the integer endpoint", "[ref]") {
  for (double m : {0.0, 0.1, -0.25, 0.333, -0.5, 0.7071, -0.9, 0.999, -0.999}) {
    for (int nk : {1, 2, 17, 64, 256}) {
      const LineParams p = line_for(m, nk, TemplateMethod::Projections);
      const std::vector<int> t = TemplateGen::line(p, nk);
      const long d = std::lround(m * (nk - 1));
      CHECK(t.back() == d);
      const long l = nk - 1;
      for (int s = 0; s < nk && l > 0; ++s) {
        const long mag = (2 * s * std::labs(d) + l) / (2 * l);
        REQUIRE(t[size_t(s)] == (d < 0 ? -mag : mag));
      }
    }
  }
}

TEST_CASE("template: 26-connected for both methods", "[ref]") {
  for (int i = -49; i <= 49; ++i) {
    const double m = i / 50.0;
    for (auto method : {TemplateMethod::Calculus, TemplateMethod::Projections}) {
      const std::vector<int> t = TemplateGen::line(line_for(m, 200, method), 200);
      CHECK(t[0] == 0);
      for (size_t s = 1; s < t.size(); ++s) REQUIRE(std::abs(t[s] - t[s - 1]) <= 1);
    }
  }
}

TEST_CASE("template: both methods", "[ref]") {
  // The largest per-step difference between calculus and projections over many slopes and
  // lengths: at most one voxel (ref/README.md section 2), and that bound is reached.
  int max_diff = 0;
  for (int nk : {2, 3, 10, 33, 100, 256}) {
    for (int i = -200; i <= 200; ++i) {
      const double m = i / 200.0 + 0.00123;
      if (std::fabs(m) > 1) continue;
      const auto c = TemplateGen::line(line_for(m, nk, TemplateMethod::Calculus), nk);
      const auto p = TemplateGen::line(line_for(m, nk, TemplateMethod::Projections), nk);
      for (int s = 0; s < nk; ++s) max_diff = std::max(max_diff, std::abs(c[size_t(s)] - p[size_t(s)]));
    }
  }
  CHECK(max_diff == 1);
}

TEST_CASE("template: crossing tables give the first step at each offset", "[ref]") {
  for (double m : {0.0, 0.3, -0.6, 0.999}) {
    const std::vector<int> t = TemplateGen::line(line_for(m, 100, TemplateMethod::Calculus), 100);
    const CrossTable c = TemplateGen::crossing(t);
    for (int th = 0; th < kCrossSize; ++th) {
      int expect = int(t.size());
      for (size_t s = 0; s < t.size(); ++s)
        if (std::abs(t[s]) >= th) {
          expect = int(s);
          break;
        }
      REQUIRE(c[size_t(th)] == expect);
    }
  }
}

TEST_CASE("view: principal axis, direction and base plane", "[ref]") {
  Volume vol = tvr_test::blob_volume(20, 30, 40);
  RenderOptions o;
  struct Case {
    glm::dvec3 vpn;
    uint32_t k_axis;
    bool k_dir;
  } cases[] = {{{0, 0, 1}, 2, true}, {{0, 0, -1}, 2, false}, {{1, 0, 0}, 0, true},  {{-1, 0, 0}, 0, false},
               {{0, 1, 0}, 1, true}, {{0, -1, 0}, 1, false}, {{1, 1, 0}, 0, true}, {{0.2, -0.9, 0.3}, 1, false}};
  for (const Case& c : cases) {
    const FrameConfig cfg = make_frame_config(vol, tvr_test::view_along(c.vpn.x, c.vpn.y, c.vpn.z), o);
    CHECK(cfg.k_axis == c.k_axis);
    CHECK(cfg.k_dir == c.k_dir);
    const uint32_t a = (cfg.k_axis + 1) % 3, b = (cfg.k_axis + 2) % 3;
    const TemplateGen tg(cfg);
    const auto [amin, amax] = std::minmax_element(tg.tpl_a().begin(), tg.tpl_a().end());
    CHECK(cfg.i0 == -*amax);
    CHECK(cfg.bp_w == cfg.dims[a] + uint32_t(*amax - *amin));
    CHECK(cfg.bp_h >= cfg.dims[b]);
    CHECK(cfg.stride_y == (20 + cfg.lanes - 1) / cfg.lanes);
    CHECK(cfg.stride_z == cfg.stride_y * 30);
  }
  // Anisotropic spacing: the index-space direction decides. Along world (1,0,1) with sx = 4,
  // d = (-1/4, 0, -1)/sqrt2 -> k = z.
  vol.spacing = {4, 1, 1};
  CHECK(make_frame_config(vol, tvr_test::view_along(1, 0, 1), o).k_axis == 2);
  // Degenerate views are errors.
  CHECK_THROWS_AS(make_frame_config(vol, tvr_test::view_along(0, 0, 0), o), Error);
  View bad = tvr_test::view_along(0, 0, 1);
  bad.vup = {0, 0, 2};
  CHECK_THROWS_WITH(make_frame_config(vol, bad, o), Catch::Contains("VUP"));
  bad = tvr_test::view_along(0, 0, 1, 2000, 10);
  CHECK_THROWS_WITH(make_frame_config(vol, bad, o), Catch::Contains("viewport"));
}

TEST_CASE("frame config: validate names the bad field", "[ref]") {
  FrameConfig cfg;
  CHECK(cfg.validate().empty());
  cfg.line_a.num = 5;
  cfg.line_a.den = 4;
  CHECK_THAT(cfg.validate(), Catch::Contains("line_a.num"));
  cfg = FrameConfig{};
  cfg.lanes = 3;
  CHECK_THAT(cfg.validate(), Catch::Contains("lanes"));
  cfg = FrameConfig{};
  cfg.shade = true;
  cfg.mode = Mode::Mip;
  CHECK_THAT(cfg.validate(), Catch::Contains("shading"));
  const auto lut = make_rsqrt_lut();
  CHECK(lut[0] == uint32_t(std::lround(std::ldexp(1.0, 30) / std::sqrt(128.5 * 32768))));
  CHECK(lut[383] < (1u << 20));
  const auto spec = make_spec_lut(16);
  CHECK(spec[255] == 255);
  CHECK(spec[0] == 0);
  CHECK(spec[128] == uint32_t(std::lround(255 * std::pow(128 / 255.0, 16))));
}
