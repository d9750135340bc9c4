// VolPack .den reader. A 62-byte header of 16-bit words: map_version (the magic, 1; 0x0100 when
// the file's byte order is the other one), orig_min/max/len[3], extr_min/max/len[3],
// map_min/max/len[3], map_warps, then map_length (32-bit) = map_len product; then map_length
// 8-bit voxels, x fastest. The dims are map_len. Twin: none (host side).
#include <cstdio>

#include "tvr/error.h"
#include "volume_formats.h"

namespace tvr::detail {

RawSamples read_den(const std::string& path) {
  constexpr int kHeaderBytes = 62;
  const uint64_t size = file_size(path, path);
  std::ifstream in = open_binary(path, path);
  if (size < kHeaderBytes)
    throw Error(path + ": truncated header: a .den header has " + std::to_string(kHeaderBytes) + " bytes, the file has " +
                std::to_string(size));
  uint8_t h[kHeaderBytes];
  in.read(reinterpret_cast<char*>(h), kHeaderBytes);
  if (in.gcount() != kHeaderBytes) throw Error(path + ": cannot read the .den header");

  const uint16_t magic_le = uint16_t(h[0] | (h[1] << 8));
  bool big;
  if (magic_le == 0x0001) big = false;
  else if (magic_le == 0x0100) big = true;
  else {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%02x %02x", h[0], h[1]);
    throw Error(path + ": not a VolPack .den file (magic bytes " + buf + ", expected map_version 1)");
  }
  auto word = [&](int i) -> int {  // i-th 16-bit word, signed
    uint16_t u = big ? uint16_t((h[2 * i] << 8) | h[2 * i + 1]) : uint16_t(h[2 * i] | (h[2 * i + 1] << 8));
    return int16_t(u);
  };
  // Words: 0 version, 1..9 orig, 10..18 extr, 19..27 map (min 19..21, max 22..24, len 25..27), 28 warps.
  std::array<long long, 3> len{word(25), word(26), word(27)};
  const uint32_t map_length = big ? (uint32_t(h[58]) << 24 | uint32_t(h[59]) << 16 | uint32_t(h[60]) << 8 | h[61])
                                  : (uint32_t(h[61]) << 24 | uint32_t(h[60]) << 16 | uint32_t(h[59]) << 8 | h[58]);
  RawSamples rs;
  rs.dims = checked_dims(path, len);
  const uint64_t expected = uint64_t(rs.dims[0]) * rs.dims[1] * rs.dims[2];
  if (map_length != expected)
    throw Error(path + ": inconsistent .den header: map_length " + std::to_string(map_length) + " is not " +
                std::to_string(rs.dims[0]) + "*" + std::to_string(rs.dims[1]) + "*" + std::to_string(rs.dims[2]) +
                " = " + std::to_string(expected));
  rs.type = SampleType::UInt8;
  rs.bytes = read_payload(in, kHeaderBytes, size, expected, false, path);
  return rs;
}

}  // namespace tvr::detail
