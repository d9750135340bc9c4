// The image I/O plugin (image_io_plugin.h): pixels written and images read through
// OpenImageIO, the format from the file's extension. Twin: none (host side).
#include <OpenImageIO/imageio.h>

#include <exception>
#include <filesystem>
#include <memory>

#include "image_io_plugin.h"
#include "tvr/error.h"

namespace tvr {
namespace {

namespace fs = std::filesystem;

// Writes `nch` channels of `bits`-bit pixels (row-major, interleaved) to `file`.
void oiio_write_pixels(const std::string& file, int w, int h, int nch, int bits, const void* pixels) {
  const OIIO::TypeDesc type = bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  const std::string ext = fs::path(file).extension().string();
  auto out = OIIO::ImageOutput::create(file);
  if (!out) {
    OIIO::geterror();  // clear the global error
    throw Error("unknown image format '" + ext + "'");
  }
  if (nch == 4 && !out->supports("alpha")) throw Error("the '" + ext + "' format cannot hold an alpha channel");
  OIIO::ImageSpec spec(w, h, nch, type);
  // The channels are written as they are: no (un)premultiplying by alpha.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!out->open(file, spec)) {
    const std::string msg = out->geterror();
    throw Error("cannot write (" + (msg.empty() ? std::string("open failed") : msg) + ")");
  }
  bool ok = out->write_image(type, pixels);
  std::string msg = ok ? "" : out->geterror();
  ok = out->close() && ok;
  if (msg.empty() && !ok) msg = out->geterror();
  if (!ok) throw Error("cannot write (" + (msg.empty() ? std::string("write failed") : msg) + ")");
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

Image oiio_read_image(const std::string& path) {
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

Gray16Image oiio_read_gray16(const std::string& path) {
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

const ImageIoPlugin kPlugin = {
    kImageIoPluginVersion,
    [](const std::string& file, int w, int h, int nch, int bits, const void* px, std::string& err) {
      return guarded(err, [&] { oiio_write_pixels(file, w, h, nch, bits, px); });
    },
    [](const std::string& path, Image& out, std::string& err) { return guarded(err, [&] { out = oiio_read_image(path); }); },
    [](const std::string& path, Gray16Image& out, std::string& err) {
      return guarded(err, [&] { out = oiio_read_gray16(path); });
    },
};

}  // namespace
}  // namespace tvr

extern "C" __attribute__((visibility("default"))) const tvr::ImageIoPlugin* tvr_image_io_plugin() { return &tvr::kPlugin; }
