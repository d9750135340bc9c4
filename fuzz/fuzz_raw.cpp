// libFuzzer target for the raw reader and the 16-bit window/level mapping: the first 4 bytes
// choose dims (1..16 each), sample type, byte order and the window (none, W,L, a preset); the
// rest is the file.
#include <cstdint>

#include "fuzz_common.h"
#include "tvr/error.h"
#include "tvr/volume.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  tvr::VolumeOptions o;
  o.dims = std::array<int, 3>{1 + (data[0] & 15), 1 + (data[0] >> 4), 1 + (data[1] & 15)};
  const tvr::SampleType types[] = {tvr::SampleType::UInt8, tvr::SampleType::Int8, tvr::SampleType::UInt16,
                                   tvr::SampleType::Int16};
  o.type = types[(data[1] >> 4) & 3];
  o.big_endian = data[1] >> 6 & 1;
  const char* presets[] = {"ct-bone", "ct-soft", "ct-lung", "mr", "auto"};
  switch (data[2] % 8) {
    case 0: break;
    case 1: o.window_level = std::array<double, 2>{1.0 + data[3] * 16.0, double(int8_t(data[3])) * 64.0}; break;
    case 2: o.spacing = std::array<double, 3>{0.5 + data[3] / 64.0, 1.0, 2.0}; break;
    case 3: o.downsample = 1 + data[3] % 16; break;
    default: o.preset = presets[data[2] % 8 - 3]; break;
  }
  const std::string path = tvr_fuzz::write_file("in.bin", data + 4, size - 4);
  try {
    const tvr::Volume v = tvr::load_volume(path, o);
    if (v.data.size() != size_t(v.nx()) * v.ny() * v.nz()) __builtin_trap();
  } catch (const tvr::Error&) {
  }
  return 0;
}
