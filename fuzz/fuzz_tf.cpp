// libFuzzer target for the transfer-function text parser, in memory and through load_tf().
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "tvr/error.h"
#include "tvr/tf.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bool parsed = false;
  tvr::TransferFunction a{}, b{};
  try {
    a = tvr::parse_tf(text, "fuzz.tf");
    parsed = true;
  } catch (const tvr::Error&) {
  }
  // The file reader must agree with the text parser.
  const std::string path = tvr_fuzz::write_file("in.tf", data, size);
  try {
    b = tvr::load_tf(path);
    if (!parsed || a != b) __builtin_trap();
  } catch (const tvr::Error&) {
    if (parsed) __builtin_trap();
  }
  return 0;
}
