// Shared by the fuzz targets: a private scratch folder and a file written from the input.
// Only tvr::Error is an expected outcome of bad input; any other exception, a crash, a
// sanitizer report, a leak or a hang is a finding.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace tvr_fuzz {

// A folder of this process, made once, in memory when /dev/shm exists (a file per input);
// removed at exit.
struct ScratchDir {
  std::filesystem::path path;
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
inline const std::filesystem::path& scratch() {
  static const ScratchDir dir{[] {
    std::error_code ec;
    const auto base = std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm")
                                                                     : std::filesystem::temp_directory_path();
    auto d = base / ("tvr-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }()};
  return dir.path;
}

// Writes bytes to scratch()/name and returns the path.
inline std::string write_file(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = (scratch() / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace tvr_fuzz
