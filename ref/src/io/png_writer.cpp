// write_png (png_writer.h): signature, IHDR, one IDAT of the zlib stream of the filtered rows
// (filter 0, none, on every row), IEND; each chunk with its CRC-32 (zlib's crc32).
#include "png_writer.h"

#include <zlib.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "tvr/error.h"

namespace tvr {
namespace {

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int sh = 24; sh >= 0; sh -= 8) out.push_back(uint8_t(v >> sh));
}

// One chunk: length, type, data, CRC of type and data.
void chunk(std::vector<uint8_t>& out, const char* type, const uint8_t* data, size_t n) {
  put32(out, uint32_t(n));
  const size_t at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + n);
  put32(out, uint32_t(crc32(0, &out[at], uInt(n + 4))));
}

}  // namespace

void write_png(const std::string& file, int w, int h, int nch, int bits, const void* px) {
  if (w < 1 || h < 1 || (nch != 1 && nch != 3 && nch != 4) || (bits != 8 && bits != 16))
    throw Error("cannot write a PNG of " + std::to_string(w) + "x" + std::to_string(h) + ", " + std::to_string(nch) +
                " channels of " + std::to_string(bits) + " bits");
  // The rows with their filter byte; 16-bit samples big-endian.
  const size_t row = size_t(w) * size_t(nch) * size_t(bits / 8);
  std::vector<uint8_t> raw((row + 1) * size_t(h));
  for (size_t y = 0; y < size_t(h); ++y) {
    uint8_t* out = &raw[y * (row + 1)];
    out[0] = 0;
    if (bits == 8) {
      std::memcpy(out + 1, static_cast<const uint8_t*>(px) + y * row, row);
    } else {
      const uint16_t* in = static_cast<const uint16_t*>(px) + y * (row / 2);
      for (size_t i = 0; i < row / 2; ++i) {
        out[1 + 2 * i] = uint8_t(in[i] >> 8);
        out[2 + 2 * i] = uint8_t(in[i] & 0xFF);
      }
    }
  }
  uLongf packed_n = compressBound(uLong(raw.size()));
  std::vector<uint8_t> packed(packed_n);
  if (compress2(packed.data(), &packed_n, raw.data(), uLong(raw.size()), 6) != Z_OK)
    throw Error("cannot write (zlib could not compress the pixels)");

  static const uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  static const uint8_t kColourType[5] = {0, 0, 0, 2, 6};  // by channels: gray, -, -, rgb, rgba
  std::vector<uint8_t> png(kSignature, kSignature + 8);
  std::vector<uint8_t> ihdr;
  put32(ihdr, uint32_t(w));
  put32(ihdr, uint32_t(h));
  ihdr.insert(ihdr.end(), {uint8_t(bits), kColourType[nch], 0, 0, 0});  // deflate, filter 0, no interlace
  chunk(png, "IHDR", ihdr.data(), ihdr.size());
  chunk(png, "IDAT", packed.data(), packed_n);
  chunk(png, "IEND", nullptr, 0);

  const std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(file.c_str(), "wb"), &std::fclose);
  if (!f) throw Error(std::string("cannot write (") + std::strerror(errno) + ")");
  if (std::fwrite(png.data(), 1, png.size(), f.get()) != png.size() || std::fflush(f.get()) != 0)
    throw Error(std::string("cannot write (") + std::strerror(errno) + ")");
}

}  // namespace tvr
