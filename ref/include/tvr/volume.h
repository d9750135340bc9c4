// tvr::Volume: an 8-bit voxel grid with its spacing, and the readers that make one.
// Voxel (x, y, z) is data[x + nx*(y + ny*z)]; its centre is at world (x*sx, y*sy, z*sz).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tvr {

constexpr int kMaxDim = 256;  // per axis, what the core addresses

struct Volume {
  std::array<int, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1.0, 1.0, 1.0};
  std::vector<uint8_t> data;
  std::string name;  // file name or phantom spec, for messages

  int nx() const { return dims[0]; }
  int ny() const { return dims[1]; }
  int nz() const { return dims[2]; }
  size_t size() const { return size_t(dims[0]) * dims[1] * dims[2]; }
  uint8_t at(int x, int y, int z) const { return data[size_t(x) + size_t(dims[0]) * (size_t(y) + size_t(dims[1]) * z)]; }
  // 0 outside the volume.
  uint8_t at_or_zero(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) return 0;
    return at(x, y, z);
  }
};

enum class SampleType { UInt8, UInt16, Int16 };

// How to read a volume; the fields a format's header gives are taken from the header.
struct VolumeOptions {
  std::optional<std::array<int, 3>> dims;        // --dims XxYxZ (raw)
  std::optional<SampleType> type;                // --type (raw)
  std::optional<std::array<double, 3>> spacing;  // --spacing sx,sy,sz (overrides the header)
  std::optional<std::array<double, 2>> window_level;  // --window-level W,L (16-bit data)
  std::optional<std::string> preset;             // --window-level preset name, e.g. ct-bone
  bool big_endian = false;                       // raw 16-bit byte order (--endian big)
};

// Loads `source`: a file (raw with options or NAME.XxYxZ naming, .nrrd/.nhdr, .mhd/.mha, .den)
// or a phantom "shepp-logan|sphere|box|torus|slab[:SIZE]" when `phantom` is true.
// Throws tvr::Error naming the file and the problem. Dims above kMaxDim are an error.
Volume load_volume(const std::string& source, const VolumeOptions& options);

// The built-in phantoms (phantom.cpp): "shepp-logan", "sphere", "box", "torus", "slab",
// optionally ":SIZE" (default 64); throws tvr::Error on an unknown name or size.
Volume make_phantom(const std::string& spec);

// 16-bit -> 8-bit: out = clamp(round((v - (L - W/2)) * 255 / W), 0, 255).
uint8_t window_level_map(double value, double window, double level);

}  // namespace tvr
