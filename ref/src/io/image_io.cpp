// write_image / write_gray16 / read_image / read_gray16 through OpenImageIO; atomic writes by a
// temporary file and rename. Twin: none (host side).
#include "tvr/image_io.h"

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>

#include "tvr/error.h"

namespace tvr {
namespace {

namespace fs = std::filesystem;

// Writes `nch` channels of `type` pixels (row-major, interleaved) to `path` via a temp file.
void write_pixels(const std::string& path, int w, int h, int nch, OIIO::TypeDesc type, const void* pixels) {
  if (w < 1 || h < 1) throw Error(path + ": cannot write an empty image (" + std::to_string(w) + "x" + std::to_string(h) + ")");
  const fs::path target(path);
  const std::string ext = target.extension().string();
  if (ext.empty()) throw Error(path + ": no file extension, so no image format (use .png, .tif, .exr, ...)");
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    OIIO::geterror();  // clear the global error
    throw Error(path + ": unknown image format '" + ext + "'");
  }
  if (nch == 4 && !out->supports("alpha"))
    throw Error(path + ": the '" + ext + "' format cannot hold an alpha channel");
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const fs::path tmp = dir / ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + ext);
  OIIO::ImageSpec spec(w, h, nch, type);
  // The channels are written as they are: no (un)premultiplying by alpha.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!out->open(tmp.string(), spec)) {
    std::string msg = out->geterror();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw Error(path + ": cannot write (" + (msg.empty() ? "open failed" : msg) + ")");
  }
  bool ok = out->write_image(type, pixels);
  std::string msg = ok ? "" : out->geterror();
  ok = out->close() && ok;
  if (msg.empty() && !ok) msg = out->geterror();
  out.reset();
  std::error_code ec;
  if (!ok) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot write (" + (msg.empty() ? "write failed" : msg) + ")");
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

std::unique_ptr<OIIO::ImageInput> open_input(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": no such file");
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the stored channels, not premultiplied
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    std::string msg = OIIO::geterror();
    throw Error(path + ": cannot read as an image (" + (msg.empty() ? "unknown format" : msg) + ")");
  }
  return in;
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
      write_pixels(path, img.w, img.h, 1, OIIO::TypeDesc::UINT8, px.data());
      break;
    }
    case ImageKind::Rgb8:
    case ImageKind::Rgba8: {
      const int nch = kind == ImageKind::Rgb8 ? 3 : 4;
      std::vector<uint8_t> px(n * nch);
      for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < nch; ++c) px[i * nch + c] = uint8_t((img.rgba[i] >> (8 * c)) & 0xFF);
      write_pixels(path, img.w, img.h, nch, OIIO::TypeDesc::UINT8, px.data());
      break;
    }
    case ImageKind::Depth16:
      write_pixels(path, img.w, img.h, 1, OIIO::TypeDesc::UINT16, img.depth.data());
      break;
  }
}

void write_gray16(const std::string& path, int w, int h, const std::vector<uint16_t>& px) {
  if (w < 1 || h < 1 || px.size() != size_t(w) * size_t(h))
    throw Error(path + ": a " + std::to_string(w) + "x" + std::to_string(h) + " image needs " +
                std::to_string(size_t(std::max(w, 0)) * size_t(std::max(h, 0))) + " pixels, got " + std::to_string(px.size()));
  write_pixels(path, w, h, 1, OIIO::TypeDesc::UINT16, px.data());
}

Image read_image(const std::string& path) {
  auto in = open_input(path);
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, nch = spec.nchannels;
  if (w < 1 || h < 1 || nch < 1) throw Error(path + ": image has no pixels");
  std::vector<uint8_t> buf(size_t(w) * h * nch);
  if (!in->read_image(0, 0, 0, nch, OIIO::TypeDesc::UINT8, buf.data()))
    throw Error(path + ": cannot read the pixels (" + in->geterror() + ")");
  in->close();
  Image img;
  img.w = w;
  img.h = h;
  img.rgba.resize(size_t(w) * h);
  img.depth.assign(size_t(w) * h, kNoDepth);
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    const uint8_t* p = &buf[i * nch];
    if (nch == 1) img.rgba[i] = pack_rgba(p[0], p[0], p[0], 255);
    else if (nch == 2) img.rgba[i] = pack_rgba(p[0], p[0], p[0], p[1]);
    else if (nch == 3) img.rgba[i] = pack_rgba(p[0], p[1], p[2], 255);
    else img.rgba[i] = pack_rgba(p[0], p[1], p[2], p[3]);
  }
  return img;
}

Gray16Image read_gray16(const std::string& path) {
  auto in = open_input(path);
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1) throw Error(path + ": image has no pixels");
  if (spec.nchannels != 1)
    throw Error(path + ": expected a 1-channel image, it has " + std::to_string(spec.nchannels) + " channels");
  Gray16Image g;
  g.w = spec.width;
  g.h = spec.height;
  g.px.resize(size_t(g.w) * g.h);
  if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT16, g.px.data()))
    throw Error(path + ": cannot read the pixels (" + in->geterror() + ")");
  in->close();
  return g;
}

}  // namespace tvr
