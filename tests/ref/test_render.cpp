// Whole-frame tests of tvr::render_frame: leaping, lanes and threads never change a pixel;
// axis-aligned projections equal the plain reductions; the file formats give the same image.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "test_volumes.h"
#include "tvr/renderer.h"
#include "tvr/slice.h"
#include "tvr/tf.h"

using namespace tvr;

namespace {

// Every mode, and first hit with the sub-voxel hit position and each normal method.
struct Variant {
  Mode mode;
  bool subvoxel = false;
  NormalMethod normals = NormalMethod::PolygonSum;
};
const Variant kVariants[] = {{Mode::FirstHit},
                             {Mode::Average},
                             {Mode::Mip},
                             {Mode::MinIp},
                             {Mode::Composite},
                             {Mode::FirstHit, true, NormalMethod::PolygonSum},
                             {Mode::FirstHit, true, NormalMethod::PolygonMean},
                             {Mode::FirstHit, true, NormalMethod::Gradient},
                             {Mode::FirstHit, false, NormalMethod::Sobel}};
const Mode kModes[] = {Mode::FirstHit, Mode::Average, Mode::Mip, Mode::MinIp, Mode::Composite};

bool same_bp(const BasePlaneImage& x, const BasePlaneImage& y) {
  if (x.w != y.w || x.h != y.h) return false;
  for (size_t i = 0; i < x.px.size(); ++i) {
    const BpPixel &p = x.px[i], &q = y.px[i];
    if (p.rgba != q.rgba || p.depth != q.depth || p.hit_a != q.hit_a || p.hit_b != q.hit_b || p.hit_k != q.hit_k ||
        p.mean88 != q.mean88 || p.step_a != q.step_a || p.step_b != q.step_b)
      return false;
  }
  return true;
}

bool same_image(const Image& x, const Image& y) { return x.w == y.w && x.h == y.h && x.rgba == y.rgba && x.depth == y.depth; }

RenderOptions options(const Variant& variant, uint32_t lanes, bool leap) {
  const Mode mode = variant.mode;
  RenderOptions o;
  o.mode = mode;
  o.subvoxel = variant.subvoxel;
  o.normals = variant.normals;
  o.lanes = lanes;
  o.leap = leap;
  o.threshold = 90;
  if (mode == Mode::Composite) {
    o.tf = tf_preset("ct-bone");
    o.tf_set = true;
    o.opacity_limit = 0.9;
  }
  o.shade = mode == Mode::FirstHit || mode == Mode::Composite;
  return o;
}

void check_invariance(const Volume& vol, const glm::dvec3& d) {
  for (const Variant& variant : kVariants) {
    const Mode mode = variant.mode;
    const View view = tvr_test::view_along(d.x, d.y, d.z, 48, 40);
    const FrameConfig ref_cfg = make_frame_config(vol, view, options(variant, 1, false));
    const FrameResult ref = render_frame(ref_cfg, vol, 1);
    uint64_t leaps = 0;
    for (uint32_t lanes : {1u, 2u, 4u, 8u}) {
      for (bool leap : {false, true}) {
        const FrameConfig cfg = make_frame_config(vol, view, options(variant, lanes, leap));
        for (int threads : {1, 2, 3}) {
          if (threads > 1 && !(lanes == 4 && leap)) continue;
          const FrameResult r = render_frame(cfg, vol, threads);
          INFO("mode " << int(mode) << " subvoxel " << variant.subvoxel << " normals " << int(variant.normals) << " P " << lanes << " leap " << leap << " threads " << threads << " view " << d.x
                       << "," << d.y << "," << d.z);
          REQUIRE(same_bp(r.bp, ref.bp));
          REQUIRE(same_image(r.image, ref.image));
          leaps += r.stats.leaps;
        }
      }
    }
    CHECK(leaps > 0);
  }
}

}  // namespace

TEST_CASE("render: leaping, lanes and threads give identical images in every mode", "[ref][image]") {
  const Volume vol = tvr_test::blob_volume(29, 26, 31, 7);
  for (const glm::dvec3& d : {glm::dvec3(0, 0, 1), glm::dvec3(-0.4, 0.3, 1), glm::dvec3(1, 0.8, -0.3), glm::dvec3(0.1, -1, 0.5)})
    check_invariance(vol, d);
}

TEST_CASE("render: leaping, lanes and threads give identical images on a larger volume", "[ref][image][slow]") {
  Volume vol = tvr_test::blob_volume(97, 110, 84, 3);
  vol.spacing = {1.0, 0.8, 1.5};
  for (const glm::dvec3& d : {glm::dvec3(0.3, 0.2, 1), glm::dvec3(-1, 0.6, -0.2), glm::dvec3(0.5, -1, -0.7)})
    check_invariance(vol, d);
}

TEST_CASE("render: MIP and MinIP leaping changes no pixel on phantoms at steep views", "[ref][image]") {
  // Views where a lane moves into the other brick of its bundle during a leap (section 5:
  // every lane against both bricks).
  struct PhantomView {
    const char* phantom;
    double azimuth, elevation;
  };
  const PhantomView cases[] = {{"torus:40", 10, 75}, {"torus:40", 200, -60}, {"shepp-logan:48", 35, 20},
                               {"shepp-logan:48", -120, -30}};
  for (const PhantomView& c : cases) {
    const Volume vol = make_phantom(c.phantom);
    View view;
    view_from_angles(c.azimuth, c.elevation, view);
    view.viewport_w = view.viewport_h = 32;
    for (Mode mode : kModes) {
      for (uint32_t lanes : {1u, 2u, 4u, 8u}) {
        const FrameConfig off = make_frame_config(vol, view, options({mode}, lanes, false));
        const FrameConfig on = make_frame_config(vol, view, options({mode}, lanes, true));
        FrameStats st_off, st_on;
        INFO(c.phantom << " az " << c.azimuth << " el " << c.elevation << " mode " << int(mode) << " P " << lanes);
        CHECK(same_bp(render_base_plane(on, vol, 1, st_on), render_base_plane(off, vol, 1, st_off)));
        CHECK(st_on.leaps > 0);
      }
    }
  }
}

TEST_CASE("render: axis-aligned MIP, MinIP and average equal the plain reductions", "[ref][image]") {
  const Volume vol = tvr_test::blob_volume(13, 17, 11, 5);
  const int n[3] = {13, 17, 11};
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      glm::dvec3 d(0);
      d[axis] = sign;
      for (Mode mode : {Mode::Mip, Mode::MinIp, Mode::Average}) {
        RenderOptions o = options({mode}, 4, true);
        const FrameConfig cfg = make_frame_config(vol, tvr_test::view_along(d.x, d.y, d.z), o);
        REQUIRE(cfg.k_axis == uint32_t(axis));
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        FrameStats st;
        const BasePlaneImage bp = render_base_plane(cfg, vol, 2, st);
        REQUIRE(bp.w == n[a]);
        REQUIRE(bp.h == n[b]);
        for (int j = 0; j < n[b]; ++j)
          for (int i = 0; i < n[a]; ++i) {
            uint32_t mx = 0, mn = 255, sum = 0;
            for (int k = 0; k < n[axis]; ++k) {
              int p[3];
              p[a] = i;
              p[b] = j;
              p[axis] = k;
              const uint32_t v = vol.at(p[0], p[1], p[2]);
              mx = std::max(mx, v);
              mn = std::min(mn, v);
              sum += v;
            }
            const BpPixel& px = bp.at(i, j);
            INFO("axis " << axis << " sign " << sign << " mode " << int(mode) << " ray " << i << "," << j);
            if (mode == Mode::Mip) REQUIRE(px.rgba == gray_rgba(mx));
            if (mode == Mode::MinIp) REQUIRE(px.rgba == gray_rgba(mn));
            if (mode == Mode::Average) {
              const uint32_t cnt = uint32_t(n[axis]);
              REQUIRE(px.mean88 == (sum * 256 + cnt / 2) / cnt);
              REQUIRE(px.rgba == gray_rgba(std::min<uint32_t>(255, (px.mean88 + 128u) >> 8)));
            }
          }
      }
    }
  }
}

TEST_CASE("render: raw, NRRD and MetaImage give identical images", "[ref][image]") {
  const Volume vol = tvr_test::blob_volume(23, 19, 15, 9);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("tvr_test_formats_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string raw = (dir / "blob.raw").string();
  {
    std::ofstream f(raw, std::ios::binary);
    f.write(reinterpret_cast<const char*>(vol.data.data()), std::streamsize(vol.data.size()));
  }
  {
    std::ofstream f(dir / "blob.nrrd", std::ios::binary);
    f << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 23 19 15\nspacings: 1 1 1\nencoding: raw\n\n";
    f.write(reinterpret_cast<const char*>(vol.data.data()), std::streamsize(vol.data.size()));
  }
  {
    std::ofstream f(dir / "blob.mhd");
    f << "ObjectType = Image\nNDims = 3\nDimSize = 23 19 15\nElementType = MET_UCHAR\nElementSpacing = 1 1 1\n"
         "ElementDataFile = blob.raw\n";
  }
  VolumeOptions raw_opts;
  raw_opts.dims = std::array<int, 3>{23, 19, 15};
  raw_opts.type = SampleType::UInt8;
  const Volume v_raw = load_volume(raw, raw_opts);
  const Volume v_nrrd = load_volume((dir / "blob.nrrd").string(), VolumeOptions{});
  const Volume v_mhd = load_volume((dir / "blob.mhd").string(), VolumeOptions{});
  REQUIRE(v_raw.data == vol.data);
  REQUIRE(v_nrrd.data == vol.data);
  REQUIRE(v_mhd.data == vol.data);
  for (Mode mode : kModes) {
    const View view = tvr_test::view_along(0.4, -0.3, 1);
    const RenderOptions o = options({mode}, 4, true);
    const FrameResult a = render_frame(make_frame_config(v_raw, view, o), v_raw, 2);
    const FrameResult b = render_frame(make_frame_config(v_nrrd, view, o), v_nrrd, 2);
    const FrameResult c = render_frame(make_frame_config(v_mhd, view, o), v_mhd, 2);
    CHECK(same_image(a.image, b.image));
    CHECK(same_image(a.image, c.image));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("render: counters and errors", "[ref]") {
  const Volume vol = tvr_test::blob_volume(16, 16, 16);
  RenderOptions o = options({Mode::FirstHit}, 4, true);
  o.shade = false;
  FrameConfig cfg = make_frame_config(vol, tvr_test::view_along(0, 0, 1), o);
  const FrameResult r = render_frame(cfg, vol, 0);
  CHECK(r.stats.bundles == 4 * 16);
  CHECK(r.stats.early_term > 0);
  CHECK(r.stats.voxels_visited == r.stats.samples + 4 * r.stats.leap_steps);
  CHECK(r.image.w == 64);
  // A volume that does not match the configuration, and a bad configuration.
  const Volume other = tvr_test::blob_volume(16, 16, 15);
  CHECK_THROWS_WITH(render_frame(cfg, other, 1), Catch::Contains("dims"));
  cfg.line_b.init = cfg.line_b.den;
  CHECK_THROWS_WITH(render_frame(cfg, vol, 1), Catch::Contains("line_b.init"));
  // Slices go through the slice unit.
  SliceOptions so;
  so.preset = "axial";
  so.viewport_w = 16;
  so.viewport_h = 16;
  const FrameResult s = render_frame(make_slice_config(vol, so, 4), vol, 1);
  CHECK(s.image.w == 16);
  CHECK(s.bp.px.empty());
}
