// The interface between tvr_ref and the image I/O plugin (libtvr_image_io.so, image_io.cpp
// on OpenImageIO). OpenImageIO brings some 250 shared libraries whose symbol binding costs
// a process more than a render, so tvr_ref loads the plugin (dlopen) only when an image is
// read or written: `tvr --help` and runs without image files never pay for it.
// Each entry returns false with the message in `err` instead of throwing across the boundary.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tvr/image_io.h"

namespace tvr {

struct ImageIoPlugin {
  int version;  // kImageIoPluginVersion
  bool (*write_image)(const std::string& path, const Image& img, ImageKind kind, std::string& err);
  bool (*write_gray16)(const std::string& path, int w, int h, const std::vector<uint16_t>& px, std::string& err);
  bool (*read_image)(const std::string& path, Image& out, std::string& err);
  bool (*read_gray16)(const std::string& path, Gray16Image& out, std::string& err);
};

constexpr int kImageIoPluginVersion = 1;

}  // namespace tvr

// The plugin's one exported symbol.
extern "C" const tvr::ImageIoPlugin* tvr_image_io_plugin();
