// Orientation on load (ref/README.md, "Orientation"): the file's index axes permuted and
// flipped onto RAS+, the axis nearest each; no resampling.
// Twin: none (host side; the core sees the reordered voxel memory).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "tvr/error.h"
#include "tvr/volume.h"
#include "volume_formats.h"

namespace tvr {

AxisMap ras_axis_map(const std::array<std::array<double, 3>, 3>& directions, const std::string& file) {
  std::array<std::array<double, 3>, 3> unit{};
  for (int c = 0; c < 3; ++c) {
    const auto& d = directions[c];
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!std::isfinite(len) || !(len > 0))
      throw Error(file + ": the direction of index axis " + "ijk"[c] + " is zero or not finite");
    for (int w = 0; w < 3; ++w) unit[c][w] = d[w] / len;
  }
  // Coplanar directions have no orientation to honour.
  const auto& a = unit[0];
  const auto& b = unit[1];
  const auto& e = unit[2];
  const double det = a[0] * (b[1] * e[2] - b[2] * e[1]) - a[1] * (b[0] * e[2] - b[2] * e[0]) + a[2] * (b[0] * e[1] - b[1] * e[0]);
  if (!(std::abs(det) > 1e-6)) throw Error(file + ": the three index axes' directions are coplanar (no orientation)");

  // Greedy: the largest |component| of all picks first, each file axis and RAS axis once.
  AxisMap m;
  std::array<bool, 3> file_used{}, ras_used{};
  for (int round = 0; round < 3; ++round) {
    int bc = -1, bw = -1;
    double best = -1;
    for (int c = 0; c < 3; ++c)
      for (int w = 0; w < 3; ++w)
        if (!file_used[c] && !ras_used[w] && std::abs(unit[c][w]) > best) {
          best = std::abs(unit[c][w]);
          bc = c;
          bw = w;
        }
    file_used[bc] = ras_used[bw] = true;
    m.file_axis[bw] = bc;
    m.flip[bw] = unit[bc][bw] < 0;
    const double angle = std::acos(std::min(1.0, best)) * 180.0 / M_PI;
    m.obliquity_deg = std::max(m.obliquity_deg, angle);
  }
  return m;
}

std::string describe(const AxisMap& map) {
  std::ostringstream os;
  os << "RAS+ = file (";
  for (int w = 0; w < 3; ++w) os << (w ? ", " : "") << (map.flip[w] ? '-' : '+') << "ijk"[map.file_axis[w]];
  os.setf(std::ios::fixed);
  os.precision(1);
  os << "), oblique " << map.obliquity_deg << " deg";
  return os.str();
}

namespace detail {

std::vector<uint8_t> reorient(const std::vector<uint8_t>& data, const std::array<int, 3>& dims, const AxisMap& m,
                              std::array<int, 3>& out_dims) {
  for (int w = 0; w < 3; ++w) out_dims[w] = dims[m.file_axis[w]];
  const std::array<size_t, 3> stride{1, size_t(dims[0]), size_t(dims[0]) * size_t(dims[1])};
  // For each output axis: the file stride it walks and where it starts.
  std::array<long long, 3> step{};
  long long base = 0;
  for (int w = 0; w < 3; ++w) {
    const int c = m.file_axis[w];
    step[w] = m.flip[w] ? -(long long)stride[c] : (long long)stride[c];
    if (m.flip[w]) base += (long long)(dims[c] - 1) * (long long)stride[c];
  }
  std::vector<uint8_t> out(data.size());
  size_t i = 0;
  for (int z = 0; z < out_dims[2]; ++z)
    for (int y = 0; y < out_dims[1]; ++y) {
      long long src = base + z * step[2] + y * step[1];
      for (int x = 0; x < out_dims[0]; ++x, src += step[0]) out[i++] = data[size_t(src)];
    }
  return out;
}

}  // namespace detail
}  // namespace tvr
