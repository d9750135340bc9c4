// Tests of tvr::FastRenderer (ref/src/fast/) against the stage model (render_frame): every
// output, the base-plane image (rgba, depth, hit position, mean), the viewport image (rgba,
// depth) and the counters, over random volumes, views, modes, shading options, lanes, leaping,
// warps and thread counts, and on the engine CT; one prepared volume serves many frames.
#include <catch2/catch.hpp>
#include <filesystem>
#include <random>

#include "test_volumes.h"
#include "tvr/error.h"
#include "tvr/fast_renderer.h"
#include "tvr/renderer.h"
#include "tvr/tf.h"
#include "tvr/view.h"

namespace {

using tvr::FrameResult;

// Equal on every output; on a mismatch, names the first differing pixel.
void require_same(const FrameResult& model, const FrameResult& fast) {
  REQUIRE(fast.bp.w == model.bp.w);
  REQUIRE(fast.bp.h == model.bp.h);
  for (size_t i = 0; i < model.bp.px.size(); ++i) {
    const tvr::BpPixel &m = model.bp.px[i], &f = fast.bp.px[i];
    INFO("base-plane pixel " << i % size_t(model.bp.w) << "," << i / size_t(model.bp.w));
    REQUIRE(f.rgba == m.rgba);
    REQUIRE(f.depth == m.depth);
    REQUIRE(f.hit_a == m.hit_a);
    REQUIRE(f.hit_b == m.hit_b);
    REQUIRE(f.hit_k == m.hit_k);
    REQUIRE(f.mean88 == m.mean88);
    REQUIRE(f.step_a == m.step_a);
    REQUIRE(f.step_b == m.step_b);
  }
  REQUIRE(fast.image.w == model.image.w);
  REQUIRE(fast.image.h == model.image.h);
  REQUIRE(fast.image.rgba == model.image.rgba);
  REQUIRE(fast.image.depth == model.image.depth);
  CHECK(fast.stats.samples == model.stats.samples);
  CHECK(fast.stats.leaps == model.stats.leaps);
  CHECK(fast.stats.leap_steps == model.stats.leap_steps);
  CHECK(fast.stats.bundles == model.stats.bundles);
  CHECK(fast.stats.early_term == model.stats.early_term);
  CHECK(fast.stats.voxels_visited == model.stats.voxels_visited);
}

// Sparse random voxels (runs of empty bricks and noise), or dense noise.
tvr::Volume random_volume(std::mt19937& rng, int nx, int ny, int nz, bool dense) {
  tvr::Volume v;
  v.dims = {nx, ny, nz};
  v.name = "random";
  v.data.resize(v.size());
  std::uniform_int_distribution<int> val(0, 255), pick(0, 99);
  for (uint8_t& x : v.data) x = uint8_t(dense || pick(rng) < 8 ? val(rng) : 0);
  return v;
}

}  // namespace

TEST_CASE("fast: equals the stage model on random volumes, views, modes and options", "[ref][image]") {
  std::mt19937 rng(20261218);
  const tvr::Mode modes[] = {tvr::Mode::FirstHit, tvr::Mode::Average, tvr::Mode::Mip, tvr::Mode::MinIp, tvr::Mode::Composite};
  const uint32_t lanes[] = {1, 2, 4, 8};
  const char* tfs[] = {"gray", "ct-bone", "mri"};
  std::uniform_real_distribution<double> dir(-1.0, 1.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> dim(1, 37), any(0, 1 << 30);
  for (int volume_no = 0; volume_no < 12; ++volume_no) {
    const int nx = dim(rng), ny = dim(rng), nz = dim(rng);
    const tvr::Volume vol = volume_no % 3 == 0 ? tvr_test::blob_volume(nx, ny, nz, uint32_t(volume_no + 1))
                                               : random_volume(rng, nx, ny, nz, volume_no % 3 == 2);
    tvr::Volume aniso = vol;
    aniso.spacing = {0.5 + unit(rng), 0.5 + unit(rng), 0.5 + 2 * unit(rng)};
    const tvr::Volume& v = volume_no % 2 ? aniso : vol;
    const int threads = 1 + any(rng) % 4;
    tvr::FastRenderer fast(v, threads);
    for (int frame = 0; frame < 10; ++frame) {
      tvr::View view = tvr_test::view_along(dir(rng), dir(rng), dir(rng), 8 + any(rng) % 70, 8 + any(rng) % 70);
      if (glm::length(view.vpn) < 1e-3) view.vpn = {0, 0, 1};
      tvr::RenderOptions o;
      o.mode = modes[any(rng) % 5];
      o.lanes = lanes[any(rng) % 4];
      o.leap = any(rng) % 4 != 0;
      o.template_method = any(rng) % 2 ? tvr::TemplateMethod::Calculus : tvr::TemplateMethod::Projections;
      o.threshold = 1 + any(rng) % 255;
      o.opacity_limit = any(rng) % 2 ? 1.0 : 0.3 + 0.7 * unit(rng);
      o.tf = tvr::tf_preset(tfs[any(rng) % 3]);
      o.tf_set = true;
      o.bilinear = any(rng) % 2 != 0;
      o.opacity_correction = any(rng) % 4 != 0;
      o.subvoxel = o.mode == tvr::Mode::FirstHit && any(rng) % 2 == 0;
      if ((o.mode == tvr::Mode::FirstHit || o.mode == tvr::Mode::Composite) && any(rng) % 3 != 0) {
        o.shade = true;
        const tvr::NormalMethod methods[] = {tvr::NormalMethod::PolygonSum, tvr::NormalMethod::PolygonMean,
                                             tvr::NormalMethod::Gradient, tvr::NormalMethod::Sobel};
        o.normals = methods[any(rng) % 4];
        o.white_material = o.mode == tvr::Mode::FirstHit && any(rng) % 3 == 0;
        o.smooth_k = (any(rng) % 3) * 2 + 1;  // 1 -> off below
        if (o.smooth_k == 1) o.smooth_k = 0;
        o.smooth_thr = 2 * unit(rng) - 1;
        o.max_jump = 1 + any(rng) % 15;
      }
      const tvr::FrameConfig cfg = tvr::make_frame_config(v, view, o);
      INFO("volume " << volume_no << " (" << nx << "x" << ny << "x" << nz << "), frame " << frame << ", mode "
                     << int(o.mode) << ", P " << o.lanes << ", leap " << o.leap << ", shade " << o.shade << ", smooth "
                     << o.smooth_k << ", threads " << threads << ", k axis " << cfg.k_axis << (cfg.k_dir ? "-" : "+"));
      require_same(tvr::render_frame(cfg, v, 1), fast.render(cfg));
    }
  }
}

TEST_CASE("fast: equals the stage model on the engine CT, the benchmark frames and a turntable", "[ref][image]") {
  const std::string path = std::string(TVR_DATA_DIR) + "/engine.256x256x110";
  if (!std::filesystem::exists(path)) FAIL(path << " is missing: run scripts/fetch-data.sh to fetch the real volumes");
  const tvr::Volume vol = tvr::load_volume(path, {});
  tvr::FastRenderer fast(vol, 2);
  for (int az = 40; az < 400; az += 90) {
    tvr::View view;
    tvr::view_from_angles(az, 25, view);
    view.viewport_w = view.viewport_h = 160;
    tvr::RenderOptions composite, firsthit, subvoxel, mip;
    composite.mode = tvr::Mode::Composite;
    composite.tf = tvr::tf_preset("ct-bone");
    composite.tf_set = true;
    composite.shade = true;
    firsthit.threshold = 80;
    firsthit.shade = true;
    firsthit.smooth_k = 3;
    // The sub-voxel hit: leaps into non-empty bricks re-read their last step.
    subvoxel = firsthit;
    subvoxel.subvoxel = true;
    subvoxel.normals = az % 180 == 40 ? tvr::NormalMethod::PolygonMean : tvr::NormalMethod::Sobel;
    mip.mode = tvr::Mode::Mip;
    for (const tvr::RenderOptions* o : {&composite, &firsthit, &subvoxel, &mip}) {
      const tvr::FrameConfig cfg = tvr::make_frame_config(vol, view, *o);
      INFO("azimuth " << az << ", mode " << int(o->mode) << ", sub-voxel " << o->subvoxel);
      require_same(tvr::render_frame(cfg, vol, 2), fast.render(cfg));
    }
  }
}

TEST_CASE("fast: the sub-voxel hit after a leap reads the sample before the hit", "[ref][image]") {
  // A slab of 200 over z in [16, 48) (brick boundaries) in a background of noise below the
  // threshold: rays leap the empty background bricks and hit the slab at a brick's first step,
  // where the sample before the hit (a leaped step) decides the crossing.
  std::mt19937 rng(16);
  std::uniform_int_distribution<int> noise(0, 90);
  tvr::Volume vol;
  vol.dims = {40, 40, 64};
  vol.name = "slab in noise";
  vol.data.resize(vol.size());
  for (int z = 0; z < 64; ++z)
    for (int i = 0; i < 40 * 40; ++i) vol.data[size_t(z) * 1600 + size_t(i)] = uint8_t(z >= 16 && z < 48 ? 200 : noise(rng));
  tvr::FastRenderer fast(vol, 2);
  size_t leaps = 0;
  for (const auto& d : {std::array<double, 3>{0.3, 0.2, 1}, {-0.5, 0.4, -1}, {0.1, -0.7, 1}}) {
    for (uint32_t lanes : {1u, 4u, 8u}) {
      tvr::RenderOptions o;
      o.threshold = 100;
      o.subvoxel = true;
      o.lanes = lanes;
      o.shade = true;
      o.normals = lanes == 4 ? tvr::NormalMethod::Gradient : tvr::NormalMethod::PolygonMean;
      const tvr::FrameConfig cfg = tvr::make_frame_config(vol, tvr_test::view_along(d[0], d[1], d[2]), o);
      INFO("view " << d[0] << "," << d[1] << "," << d[2] << ", P " << lanes);
      const FrameResult model = tvr::render_frame(cfg, vol, 1);
      require_same(model, fast.render(cfg));
      leaps += model.stats.leaps;
    }
  }
  CHECK(leaps > 0);
}

TEST_CASE("fast: errors as the stage model", "[ref]") {
  const tvr::Volume vol = tvr_test::blob_volume(9, 10, 11);
  tvr::FastRenderer fast(vol, 2);
  tvr::FrameConfig cfg = tvr::make_frame_config(vol, tvr_test::view_along(0.2, 0.3, 1), tvr::RenderOptions{});
  tvr::FrameConfig bad = cfg;
  bad.dims[0] = 10;
  CHECK_THROWS_AS(fast.render(bad), tvr::Error);
  bad = cfg;
  bad.bp_w = 0;
  CHECK_THROWS_AS(fast.render(bad), tvr::Error);
  CHECK_NOTHROW(fast.render(cfg));
}
