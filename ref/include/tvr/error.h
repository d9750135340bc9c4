// tvr::Error: every user-facing failure (bad file, bad view, bad option) is thrown as one,
// with a message that names the input and the problem; the CLIs print it and exit non-zero.
#pragma once
#include <stdexcept>
#include <string>

namespace tvr {
struct Error : std::runtime_error {
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};
}  // namespace tvr
