// image_io_plugin() (image_io_plugin.h): the table of image_io_oiio.cpp when it is linked
// into the program, else the plugin loaded on first use: $TVR_IMAGE_IO_PLUGIN when that is set
// (and nothing else), else the first that loads of: where the build put it, beside the
// executable, the dynamic linker's search path (an installed library).
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "image_io_plugin.h"
#include "tvr/error.h"

#ifndef TVR_IMAGE_IO_PLUGIN_NAME
#define TVR_IMAGE_IO_PLUGIN_NAME "libtvr_image_io.so"
#endif
#ifndef TVR_IMAGE_IO_PLUGIN_PATH
#define TVR_IMAGE_IO_PLUGIN_PATH TVR_IMAGE_IO_PLUGIN_NAME
#endif

// Defined when image_io_oiio.cpp is linked in.
extern "C" const tvr::ImageIoPlugin* tvr_image_io_plugin() __attribute__((weak));

namespace tvr {

const ImageIoPlugin& image_io_plugin() {
  if (tvr_image_io_plugin) return *tvr_image_io_plugin();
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

}  // namespace tvr
