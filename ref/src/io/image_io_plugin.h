// The interface between tvr_ref and the image I/O plugin (libtvr_image_io.so,
// image_io_oiio.cpp on OpenImageIO). OpenImageIO brings some 250 shared libraries whose symbol
// binding costs a process more than a render, so tvr_ref loads the plugin (dlopen) only when
// an image other than a PNG is written, or any image is read (image_io_loader.cpp): `tvr
// --help`, runs without image files and PNG output never pay for it. A build that links
// image_io_oiio.cpp itself (the FuseSoC simulation) uses it without loading anything.
// Each entry returns false with the message in `err` instead of throwing across the boundary.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tvr/image_io.h"

namespace tvr {

struct ImageIoPlugin {
  int version;  // kImageIoPluginVersion
  // nch interleaved channels of `bits` (8 or 16) per sample to `file`, in the format of its
  // extension, channels as they are (no premultiplying); err without the file's name.
  bool (*write_pixels)(const std::string& file, int w, int h, int nch, int bits, const void* px, std::string& err);
  bool (*read_image)(const std::string& path, Image& out, std::string& err);
  bool (*read_gray16)(const std::string& path, Gray16Image& out, std::string& err);
};

constexpr int kImageIoPluginVersion = 2;

// The plugin's table: the linked one, else loaded on first use; throws tvr::Error naming
// every file tried when none loads.
const ImageIoPlugin& image_io_plugin();

}  // namespace tvr

// The plugin's one exported symbol.
extern "C" const tvr::ImageIoPlugin* tvr_image_io_plugin();
