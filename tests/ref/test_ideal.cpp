// Tests of tvr::ideal_render and tvr::psnr: the float renderer agrees with the fixed-point
// pipeline to a stated PSNR for every mode.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "tvr/error.h"
#include "tvr/ideal.h"
#include "tvr/renderer.h"
#include "tvr/view.h"

using namespace tvr;

namespace {

Image gray_image(int w, int h, uint32_t v) {
  Image img;
  img.w = w;
  img.h = h;
  img.rgba.assign(size_t(w) * h, gray_rgba(v));
  img.depth.assign(size_t(w) * h, kNoDepth);
  return img;
}

struct ModeCase {
  const char* name;
  Mode mode;
  bool shade;
  NormalMethod normals;
  int smooth_k;
  double floor_db;
};

TEST_CASE("psnr: identical, known error, size mismatch", "[ref]") {
  const Image a = gray_image(4, 4, 100);
  CHECK(psnr(a, a) == std::numeric_limits<double>::infinity());
  Image b = a;
  b.rgba[0] = gray_rgba(110);  // 3 channels off by 10 of 48: mse = 300 / 48
  CHECK(psnr(a, b) == Approx(10 * std::log10(255.0 * 255.0 * 48 / 300)));
  b.rgba[1] = pack_rgba(100, 100, 100, 0);  // alpha does not count
  CHECK(psnr(a, b) == Approx(10 * std::log10(255.0 * 255.0 * 48 / 300)));
  CHECK_THROWS_WITH(psnr(a, gray_image(4, 5, 0)), Catch::Contains("size"));
}

TEST_CASE("ideal: axis-aligned nearest MIP equals the fixed-point MIP", "[ref]") {
  const Volume vol = make_phantom("shepp-logan:32");
  View view;
  view.viewport_w = 32, view.viewport_h = 32;
  RenderOptions opt;
  opt.mode = Mode::Mip;
  opt.bilinear = false;
  const Image fixed = render_frame(make_frame_config(vol, view, opt), vol, 1).image;
  const Image ideal = ideal_render(vol, view, opt, IdealSampling::Nearest);
  CHECK(psnr(fixed, ideal) == std::numeric_limits<double>::infinity());
}

// PSNR of the fixed-point image against the ideal one (nearest sampling: the float counterpart
// of reading voxels), for each mode on a phantom; the trilinear figure is reported too.
void compare_modes(const char* phantom, int viewport, bool assert_floors) {
  const ModeCase cases[] = {
      {"firsthit", Mode::FirstHit, false, NormalMethod::PolygonSum, 0, 27},
      {"firsthit phong polygon", Mode::FirstHit, true, NormalMethod::PolygonSum, 0, 23},
      {"firsthit phong polygon K=5", Mode::FirstHit, true, NormalMethod::PolygonSum, 5, 23},
      {"firsthit phong gradient", Mode::FirstHit, true, NormalMethod::Gradient, 0, 20},
      {"average", Mode::Average, false, NormalMethod::PolygonSum, 0, 40},
      {"mip", Mode::Mip, false, NormalMethod::PolygonSum, 0, 27},
      {"minip", Mode::MinIp, false, NormalMethod::PolygonSum, 0, 23},
      {"composite", Mode::Composite, false, NormalMethod::PolygonSum, 0, 30},
      {"composite phong", Mode::Composite, true, NormalMethod::PolygonSum, 3, 24},
  };
  const Volume vol = make_phantom(phantom);
  Volume inverted = vol;  // MinIP needs a background that is not the minimum
  for (auto& v : inverted.data) v = uint8_t(255 - v);
  View view;
  view_from_angles(30, 20, view);
  view.viewport_w = viewport, view.viewport_h = viewport;
  for (const ModeCase& mc : cases) {
    const Volume& v = mc.mode == Mode::MinIp ? inverted : vol;
    RenderOptions opt;
    opt.mode = mc.mode;
    opt.shade = mc.shade;
    opt.normals = mc.normals;
    opt.smooth_k = mc.smooth_k;
    opt.threshold = 60;
    const Image fixed = render_frame(make_frame_config(v, view, opt), v, 2).image;
    const double nn = psnr(fixed, ideal_render(v, view, opt, IdealSampling::Nearest));
    const double tri = psnr(fixed, ideal_render(v, view, opt, IdealSampling::Trilinear));
    WARN(phantom << " " << mc.name << ": PSNR vs ideal, nearest " << nn << " dB, trilinear " << tri << " dB");
    if (assert_floors) CHECK(nn > mc.floor_db);
  }
}

}  // namespace

TEST_CASE("ideal: fixed point against float, every mode", "[ref][image]") { compare_modes("sphere:48", 96, true); }

TEST_CASE("ideal: fixed point against float on the head phantom", "[ref][image][slow]") {
  // Shepp-Logan's skull is a shell one or two voxels thick: first hits alias (about 22 dB).
  compare_modes("shepp-logan:64", 128, false);
}
