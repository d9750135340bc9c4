// Image files: the output image (viewport or slice) as gray, RGB, RGBA or 16-bit depth, and
// 16-bit gray planes (the format follows the file's extension: .png written by tvr itself,
// .tif, .exr, .pgm, ... and every read through OpenImageIO). Writes go to a temporary file in the same directory that is renamed
// into place, so a half-written file is never left. Twin: none (host side; for the reference's
// and the testbench's images alike).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tvr/base_plane.h"

namespace tvr {

enum class ImageKind {
  Gray8,   // the r channel, 1 channel of 8 bits
  Rgb8,    // r, g, b
  Rgba8,   // r, g, b, a
  Depth16  // img.depth, 1 channel of 16 bits (kNoDepth = 65535 kept as it is)
};

// Throws tvr::Error naming the path on an unknown extension, an unwritable path, a format that
// cannot hold the image, or an image whose planes do not match its size.
void write_image(const std::string& path, const Image& img, ImageKind kind);
void write_gray16(const std::string& path, int w, int h, const std::vector<uint16_t>& px);

// Reads any image OpenImageIO reads as 8-bit RGBA: 1 channel -> gray (a = 255), 2 -> gray +
// alpha, 3 -> rgb (a = 255), 4 or more -> the first four. depth is all kNoDepth.
Image read_image(const std::string& path);

// A 16-bit single-channel image (e.g. from Depth16 or write_gray16), row-major.
struct Gray16Image {
  int w = 0, h = 0;
  std::vector<uint16_t> px;
};
Gray16Image read_gray16(const std::string& path);

}  // namespace tvr
