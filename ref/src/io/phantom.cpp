// make_phantom(): analytic test volumes sampled at the voxel centres: the 3-D Shepp-Logan head
// (Kak-Slaney's 10 ellipsoids), a sphere, a box, a torus and a slab; "NAME[:SIZE]", SIZE^3 voxels.
// Twin: none (host side; the testbench loads the same voxels into the core's memory).
#include <cmath>
#include <string>

#include "tvr/error.h"
#include "tvr/volume.h"

namespace tvr {
namespace {

// Kak & Slaney, Principles of Computerized Tomographic Imaging, the 3-D head phantom:
// half axes a, b, c; centre x0, y0, z0; rotation phi (degrees) about z; density in 0.01 units.
struct Ellipsoid {
  double a, b, c, x0, y0, z0, phi;
  int density;
};
constexpr Ellipsoid kSheppLogan[10] = {
    {0.6900, 0.920, 0.900, 0.00, 0.000, 0.000, 0, 200},    // skull
    {0.6624, 0.874, 0.880, 0.00, 0.000, 0.000, 0, -98},    // brain
    {0.4100, 0.160, 0.210, -0.22, 0.000, -0.250, 108, -2}, // ventricles
    {0.3100, 0.110, 0.220, 0.22, 0.000, -0.250, 72, -2},
    {0.2100, 0.250, 0.500, 0.00, 0.350, -0.250, 0, 2},
    {0.0460, 0.046, 0.046, 0.00, 0.100, -0.250, 0, 2},
    {0.0460, 0.023, 0.020, -0.08, -0.650, -0.250, 0, 1},
    {0.0460, 0.023, 0.020, 0.06, -0.650, -0.250, 90, 1},
    {0.0560, 0.040, 0.100, 0.06, -0.105, 0.625, 90, 2},
    {0.0560, 0.056, 0.100, 0.00, 0.100, 0.625, 0, -2},
};

// Density (0.01 units) -> 8 bits: outside 0; the skull (>= 1.5) 255; soft tissue
// 80 + 25 * (d - 100), so 1.00 -> 80, 1.02 (brain) -> 130, 1.04 -> 180, clamped to 40..230.
uint8_t shepp_logan_gray(int d) {
  if (d < 50) return 0;
  if (d >= 150) return 255;
  int v = 80 + 25 * (d - 100);
  return uint8_t(v < 40 ? 40 : v > 230 ? 230 : v);
}

int parse_size(const std::string& spec, const std::string& text) {
  if (text.empty() || text.size() > 4 || text.find_first_not_of("0123456789") != std::string::npos)
    throw Error("phantom '" + spec + "': size '" + text + "' is not a whole number");
  int n = std::stoi(text);
  if (n < 4 || n > kMaxDim)
    throw Error("phantom '" + spec + "': size " + text + " is out of range 4.." + std::to_string(kMaxDim));
  return n;
}

}  // namespace

Volume make_phantom(const std::string& spec) {
  size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  const int n = colon == std::string::npos ? 64 : parse_size(spec, spec.substr(colon + 1));
  Volume vol;
  vol.dims = {n, n, n};
  vol.name = spec;
  vol.data.assign(size_t(n) * n * n, 0);
  const double c = (n - 1) / 2.0;  // centre, index space
  auto set_each = [&](auto&& value_of) {
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) vol.data[size_t(x) + size_t(n) * (size_t(y) + size_t(n) * z)] = value_of(x, y, z);
  };
  if (name == "shepp-logan") {
    set_each([&](int x, int y, int z) -> uint8_t {
      // Voxel centre in the phantom's [-1, 1]^3.
      const double px = (2.0 * x + 1) / n - 1, py = (2.0 * y + 1) / n - 1, pz = (2.0 * z + 1) / n - 1;
      int d = 0;
      for (const Ellipsoid& e : kSheppLogan) {
        const double phi = e.phi * M_PI / 180.0, dx = px - e.x0, dy = py - e.y0, dz = pz - e.z0;
        const double u = dx * std::cos(phi) + dy * std::sin(phi), v = -dx * std::sin(phi) + dy * std::cos(phi);
        if ((u / e.a) * (u / e.a) + (v / e.b) * (v / e.b) + (dz / e.c) * (dz / e.c) <= 1.0) d += e.density;
      }
      return shepp_logan_gray(d);
    });
  } else if (name == "sphere") {
    const double r = 0.4 * n;
    set_each([&](int x, int y, int z) -> uint8_t {
      const double dx = x - c, dy = y - c, dz = z - c;
      return dx * dx + dy * dy + dz * dz <= r * r ? 200 : 0;
    });
  } else if (name == "box") {
    const int lo = (n - n / 2) / 2, hi = lo + n / 2;  // [lo, hi): n/2 voxels, centred
    set_each([&](int x, int y, int z) -> uint8_t {
      return x >= lo && x < hi && y >= lo && y < hi && z >= lo && z < hi ? 200 : 0;
    });
  } else if (name == "torus") {
    const double big_r = 0.3 * n, small_r = 0.1 * n;  // about the z axis through the centre
    set_each([&](int x, int y, int z) -> uint8_t {
      const double dx = x - c, dy = y - c, dz = z - c, q = std::sqrt(dx * dx + dy * dy) - big_r;
      return q * q + dz * dz <= small_r * small_r ? 200 : 0;
    });
  } else if (name == "slab") {
    const int lo = (n - n / 4) / 2, hi = lo + n / 4;  // z in [lo, hi): n/4 slices, centred
    set_each([&](int, int, int z) -> uint8_t { return z >= lo && z < hi ? 200 : 0; });
  } else {
    throw Error("phantom '" + spec + "': unknown name '" + name + "' (shepp-logan, sphere, box, torus, slab)");
  }
  return vol;
}

}  // namespace tvr
