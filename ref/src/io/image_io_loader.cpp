// write_image / write_gray16 / read_image / read_gray16 of tvr_ref: each loads the image I/O
// plugin (image_io_plugin.h) on first use and calls it. The plugin is $TVR_IMAGE_IO_PLUGIN
// when that is set (and nothing else), else the first that loads of: where the build put it,
// beside the executable, the dynamic linker's search path (an installed library).
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "image_io_plugin.h"
#include "tvr/error.h"

namespace tvr {
namespace {

const ImageIoPlugin& plugin() {
  static const ImageIoPlugin* table = nullptr;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    std::vector<std::string> tried;
    if (const char* env = std::getenv("TVR_IMAGE_IO_PLUGIN"); env && *env) {
      tried.push_back(env);
    } else {
      tried.push_back(TVR_IMAGE_IO_PLUGIN_PATH);
      std::error_code ec;
      const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
      if (!ec) tried.push_back((exe.parent_path() / TVR_IMAGE_IO_PLUGIN_NAME).string());
      tried.push_back(TVR_IMAGE_IO_PLUGIN_NAME);
    }
    std::string errors;
    for (const std::string& path : tried) {
      void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!lib) {
        errors += std::string("\n  ") + dlerror();
        continue;
      }
      using Entry = const ImageIoPlugin* (*)();
      const auto entry = reinterpret_cast<Entry>(dlsym(lib, "tvr_image_io_plugin"));
      const ImageIoPlugin* t = entry ? entry() : nullptr;
      if (t && t->version == kImageIoPluginVersion) {
        table = t;
        return;
      }
      errors += "\n  " + path + ": not a tvr image I/O plugin of version " + std::to_string(kImageIoPluginVersion);
    }
    failure = "image I/O: cannot load the OpenImageIO plugin " TVR_IMAGE_IO_PLUGIN_NAME ":" + errors;
  });
  if (!table) throw Error(failure);
  return *table;
}

void check(bool ok, const std::string& err) {
  if (!ok) throw Error(err);
}

}  // namespace

void write_image(const std::string& path, const Image& img, ImageKind kind) {
  std::string err;
  check(plugin().write_image(path, img, kind, err), err);
}

void write_gray16(const std::string& path, int w, int h, const std::vector<uint16_t>& px) {
  std::string err;
  check(plugin().write_gray16(path, w, h, px, err), err);
}

Image read_image(const std::string& path) {
  std::string err;
  Image out;
  check(plugin().read_image(path, out, err), err);
  return out;
}

Gray16Image read_gray16(const std::string& path) {
  std::string err;
  Gray16Image out;
  check(plugin().read_gray16(path, out, err), err);
  return out;
}

}  // namespace tvr
