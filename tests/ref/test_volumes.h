// Small procedural volumes for the reference tests: odd sizes (not multiples of B or P),
// empty space for leaping, and structure of every value range.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>

#include "tvr/view.h"
#include "tvr/volume.h"

namespace tvr_test {

// Two blobs of noisy values in an empty box, plus a plane of 255s near one corner.
inline tvr::Volume blob_volume(int nx, int ny, int nz, uint32_t seed = 1) {
  tvr::Volume v;
  v.dims = {nx, ny, nz};
  v.name = "blob " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
  v.data.resize(v.size());
  uint32_t r = seed * 2654435761u + 12345u;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        r = r * 1664525u + 1013904223u;
        const double dx = (x - 0.35 * nx) / nx, dy = (y - 0.5 * ny) / ny, dz = (z - 0.45 * nz) / nz;
        const double ex = (x - 0.7 * nx) / nx, ey = (y - 0.3 * ny) / ny, ez = (z - 0.7 * nz) / nz;
        uint8_t val = 0;
        if (dx * dx + dy * dy + dz * dz < 0.06) val = uint8_t(40 + (r >> 24) % 180);
        else if (ex * ex + ey * ey + ez * ez < 0.02) val = uint8_t(200 + (r >> 24) % 56);
        if (x == nx - 2 && y < ny / 3) val = 255;
        v.data[size_t(x) + size_t(nx) * (y + size_t(ny) * z)] = val;
      }
  return v;
}

// A view along the direction `dir` (rays travel along -dir), with an up vector not parallel.
inline tvr::View view_along(double x, double y, double z, int w = 64, int h = 64) {
  tvr::View view;
  view.vpn = {x, y, z};
  view.vup = std::fabs(y) > 0.9 * std::sqrt(x * x + y * y + z * z) ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  view.viewport_w = w;
  view.viewport_h = h;
  return view;
}

}  // namespace tvr_test
