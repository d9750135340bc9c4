// write_image / write_gray16 / read_image / read_gray16 (tvr/image_io.h): the checks, the
// planes as interleaved channels, and atomic writes by a temporary file in the same directory
// renamed into place. PNG files are written here (png_writer.h); every other format, and every
// read, goes through OpenImageIO in the image I/O plugin (image_io_plugin.h). Twin: none.
#include "tvr/image_io.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "image_io_plugin.h"
#include "png_writer.h"
#include "tvr/error.h"

namespace tvr {
namespace {

namespace fs = std::filesystem;

// Writes `nch` channels of `bits`-bit pixels (row-major, interleaved) to `path` via a temp file.
void write_pixels(const std::string& path, int w, int h, int nch, int bits, const void* pixels) {
  if (w < 1 || h < 1) throw Error(path + ": cannot write an empty image (" + std::to_string(w) + "x" + std::to_string(h) + ")");
  const fs::path target(path);
  const std::string ext = target.extension().string();
  if (ext.empty()) throw Error(path + ": no file extension, so no image format (use .png, .tif, .exr, ...)");
  std::string lower = ext;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const fs::path tmp = dir / ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + ext);
  std::string err;
  if (lower == ".png") {
    try {
      write_png(tmp.string(), w, h, nch, bits, pixels);
    } catch (const Error& e) {
      err = e.what();
    }
  } else if (!image_io_plugin().write_pixels(tmp.string(), w, h, nch, bits, pixels, err) && err.empty()) {
    err = "cannot write";
  }
  std::error_code ec;
  if (!err.empty()) {
    fs::remove(tmp, ec);
    throw Error(path + ": " + err);
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw Error(path + ": cannot move the written image into place (" + ec.message() + ")");
  }
}

void check_planes(const std::string& path, const Image& img, bool depth) {
  const size_t n = size_t(std::max(img.w, 0)) * size_t(std::max(img.h, 0));
  if (img.w < 1 || img.h < 1) throw Error(path + ": cannot write an empty image (" + std::to_string(img.w) + "x" + std::to_string(img.h) + ")");
  if (depth ? img.depth.size() != n : img.rgba.size() != n)
    throw Error(path + ": the image is " + std::to_string(img.w) + "x" + std::to_string(img.h) + " but its " +
                (depth ? "depth" : "rgba") + " plane has " + std::to_string(depth ? img.depth.size() : img.rgba.size()) +
                " pixels");
}

}  // namespace

void write_image(const std::string& path, const Image& img, ImageKind kind) {
  const bool depth = kind == ImageKind::Depth16;
  check_planes(path, img, depth);
  const size_t n = img.rgba.size();
  switch (kind) {
    case ImageKind::Gray8: {
      std::vector<uint8_t> px(n);
      for (size_t i = 0; i < n; ++i) px[i] = uint8_t(img.rgba[i] & 0xFF);
      write_pixels(path, img.w, img.h, 1, 8, px.data());
      break;
    }
    case ImageKind::Rgb8:
    case ImageKind::Rgba8: {
      const int nch = kind == ImageKind::Rgb8 ? 3 : 4;
      std::vector<uint8_t> px(n * nch);
      for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < nch; ++c) px[i * nch + c] = uint8_t((img.rgba[i] >> (8 * c)) & 0xFF);
      write_pixels(path, img.w, img.h, nch, 8, px.data());
      break;
    }
    case ImageKind::Depth16:
      write_pixels(path, img.w, img.h, 1, 16, img.depth.data());
      break;
  }
}

void write_gray16(const std::string& path, int w, int h, const std::vector<uint16_t>& px) {
  if (w < 1 || h < 1 || px.size() != size_t(w) * size_t(h))
    throw Error(path + ": a " + std::to_string(w) + "x" + std::to_string(h) + " image needs " +
                std::to_string(size_t(std::max(w, 0)) * size_t(std::max(h, 0))) + " pixels, got " + std::to_string(px.size()));
  write_pixels(path, w, h, 1, 16, px.data());
}

Image read_image(const std::string& path) {
  std::string err;
  Image out;
  if (!image_io_plugin().read_image(path, out, err)) throw Error(err);
  return out;
}

Gray16Image read_gray16(const std::string& path) {
  std::string err;
  Gray16Image out;
  if (!image_io_plugin().read_gray16(path, out, err)) throw Error(err);
  return out;
}

}  // namespace tvr
