// write_png: 8- or 16-bit gray, RGB or RGBA pixels as a PNG file, with zlib alone (no
// OpenImageIO: a process that writes a PNG does not load the image I/O plugin).
#pragma once
#include <string>

namespace tvr {

// nch interleaved channels (1 gray, 3 rgb, 4 rgba, straight alpha) of `bits` (8 or 16, host
// order) per sample, row-major, w x h >= 1. Writes `file` (not atomically); throws tvr::Error
// with the reason.
void write_png(const std::string& file, int w, int h, int nch, int bits, const void* px);

}  // namespace tvr
