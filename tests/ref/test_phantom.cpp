// Tests of make_phantom() (ref/src/io/phantom.cpp): known voxel counts and values of the analytic
// phantoms, the Shepp-Logan structures, names and sizes, and loading through load_volume().
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "tvr/error.h"
#include "tvr/volume.h"

namespace {

size_t count_value(const tvr::Volume& v, uint8_t value) {
  return size_t(std::count(v.data.begin(), v.data.end(), value));
}

std::string error_of(const std::string& spec) {
  try {
    tvr::make_phantom(spec);
  } catch (const tvr::Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Index of the voxel whose centre is nearest to phantom coordinate p in [-1, 1].
int index_of(double p, int n) { return int(std::lround(((p + 1) * n - 1) / 2)); }

}  // namespace

TEST_CASE("phantom: sphere, box, torus and slab have their known voxel counts", "[ref]") {
  for (int n : {16, 64, 65}) {
    INFO("size " << n);
    const double r = 0.4 * n, c = (n - 1) / 2.0;
    tvr::Volume s = tvr::make_phantom("sphere:" + std::to_string(n));
    CHECK(s.dims == std::array<int, 3>{n, n, n});
    CHECK(s.spacing == std::array<double, 3>{1, 1, 1});
    CHECK(count_value(s, 200) + count_value(s, 0) == s.size());
    CHECK(double(count_value(s, 200)) == Approx(4.0 / 3.0 * M_PI * r * r * r).epsilon(n >= 64 ? 0.01 : 0.05));
    CHECK(s.at(int(c), int(c), int(c)) == 200);
    CHECK(s.at(0, 0, 0) == 0);

    tvr::Volume b = tvr::make_phantom("box:" + std::to_string(n));
    const int lo = (n - n / 2) / 2, hi = lo + n / 2;
    CHECK(count_value(b, 200) == size_t(n / 2) * (n / 2) * (n / 2));
    CHECK(b.at(lo, lo, lo) == 200);
    CHECK(b.at(hi - 1, hi - 1, hi - 1) == 200);
    CHECK(b.at(lo - 1, lo, lo) == 0);
    CHECK(b.at(hi, lo, lo) == 0);
    CHECK(lo == n - hi - (n % 2));  // centred (to a voxel for odd sizes)

    tvr::Volume sl = tvr::make_phantom("slab:" + std::to_string(n));
    const int zlo = (n - n / 4) / 2;
    CHECK(count_value(sl, 200) == size_t(n) * n * (n / 4));
    CHECK(sl.at(0, n - 1, zlo) == 200);
    CHECK(sl.at(n - 1, 0, zlo + n / 4 - 1) == 200);
    CHECK(sl.at(0, 0, zlo - 1) == 0);
    CHECK(sl.at(0, 0, zlo + n / 4) == 0);

    tvr::Volume t = tvr::make_phantom("torus:" + std::to_string(n));
    const double big_r = 0.3 * n, small_r = 0.1 * n;
    CHECK(double(count_value(t, 200)) == Approx(2 * M_PI * M_PI * big_r * small_r * small_r).epsilon(n >= 64 ? 0.02 : 0.1));
    CHECK(t.at(int(c), int(c), int(c)) == 0);  // the hole
    CHECK(t.at(int(std::lround(c + big_r)), int(c), int(c)) == 200);
  }
}

TEST_CASE("phantom: shepp-logan has the Kak-Slaney structures in 8 bits", "[ref]") {
  const int n = 128;
  tvr::Volume v = tvr::make_phantom("shepp-logan:128");
  CHECK(v.dims == std::array<int, 3>{n, n, n});
  auto at = [&](double x, double y, double z) { return v.at(index_of(x, n), index_of(y, n), index_of(z, n)); };
  CHECK(at(-0.98, -0.98, -0.98) == 0);  // outside the head
  CHECK(at(0.0, 0.9, 0.0) == 255);      // skull (density 2.0) between the two outer ellipsoids
  CHECK(at(0.0, -0.3, 0.0) == 130);     // brain 1.02
  CHECK(at(-0.22, 0.0, -0.25) == 80);   // left ventricle 1.00
  CHECK(at(0.22, 0.0, -0.25) == 80);    // right ventricle
  CHECK(at(0.0, 0.35, -0.25) == 180);   // ellipsoid 5: 1.04
  CHECK(at(0.0, 0.08, -0.25) == 180);   // ellipsoid 6, just outside 5: 1.04
  CHECK(at(0.0, 0.13, -0.25) == 230);   // ellipsoids 5 and 6 overlap: 1.06, clamped to 230
  CHECK(at(-0.08, -0.65, -0.25) == 155);  // small ellipsoid 7: 1.03
  CHECK(at(0.0, 0.1, 0.625) == 80);     // ellipsoid 10: 1.00
  std::set<uint8_t> values(v.data.begin(), v.data.end());
  CHECK(values.size() >= 6);
  // The skull is closed: the line along y through the centre crosses it twice.
  int skull_runs = 0;
  for (int y = 1; y < n; ++y)
    if (v.at(n / 2, y, n / 2) == 255 && v.at(n / 2, y - 1, n / 2) != 255) ++skull_runs;
  CHECK(skull_runs == 2);
}

TEST_CASE("phantom: names, sizes and load_volume", "[ref]") {
  CHECK(tvr::make_phantom("sphere").dims == std::array<int, 3>{64, 64, 64});
  CHECK(tvr::make_phantom("box:4").dims == std::array<int, 3>{4, 4, 4});
  CHECK(tvr::make_phantom("box:256").dims == std::array<int, 3>{256, 256, 256});
  using Catch::Matchers::Contains;
  CHECK_THAT(error_of("cube:32"), Contains("phantom 'cube:32'") && Contains("unknown name 'cube'"));
  CHECK_THAT(error_of("sphere:3"), Contains("size 3 is out of range 4..256"));
  CHECK_THAT(error_of("sphere:257"), Contains("size 257 is out of range 4..256"));
  CHECK_THAT(error_of("sphere:abc"), Contains("size 'abc' is not a whole number"));
  CHECK_THAT(error_of("sphere:"), Contains("is not a whole number"));
  CHECK_THAT(error_of("sphere:-5"), Contains("is not a whole number"));

  tvr::VolumeOptions o;
  o.phantom = true;
  o.spacing = std::array<double, 3>{1, 1, 2};
  tvr::Volume v = tvr::load_volume("torus:32", o);
  CHECK(v.data == tvr::make_phantom("torus:32").data);
  CHECK(v.spacing == std::array<double, 3>{1, 1, 2});
  CHECK(v.name == "torus:32");
}
