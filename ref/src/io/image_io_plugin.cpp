// The image I/O plugin's entry table (image_io_plugin.h): image_io.cpp's functions, their
// tvr::Error turned into a message.
#include "image_io_plugin.h"

#include <exception>

namespace {

template <class F>
bool guarded(std::string& err, F&& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    err = e.what();
    return false;
  }
}

const tvr::ImageIoPlugin kPlugin = {
    tvr::kImageIoPluginVersion,
    [](const std::string& path, const tvr::Image& img, tvr::ImageKind kind, std::string& err) {
      return guarded(err, [&] { tvr::write_image(path, img, kind); });
    },
    [](const std::string& path, int w, int h, const std::vector<uint16_t>& px, std::string& err) {
      return guarded(err, [&] { tvr::write_gray16(path, w, h, px); });
    },
    [](const std::string& path, tvr::Image& out, std::string& err) {
      return guarded(err, [&] { out = tvr::read_image(path); });
    },
    [](const std::string& path, tvr::Gray16Image& out, std::string& err) {
      return guarded(err, [&] { out = tvr::read_gray16(path); });
    },
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const tvr::ImageIoPlugin* tvr_image_io_plugin() { return &kPlugin; }
