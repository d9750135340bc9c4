// libFuzzer target for the command line: the input, split at newlines, is the argument list
// of `tvr`. A line that parses and names a small phantom (at most 24^3) goes on through
// load_source(), make_config() and, for a viewport of at most 64x64, the reference render,
// so the host maths sees the fuzzed views, windows, light and slice planes too.
#include <cstdint>
#include <string>
#include <vector>

#include "tvr/cli_options.h"
#include "tvr/error.h"
#include "tvr/renderer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args(1);
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') args.emplace_back();
    else args.back() += char(data[i]);
  }
  try {
    const tvr::CliOptions o = tvr::CliParser("tvr").parse(args);
    if (o.help || !o.volume.phantom) return 0;  // files: the reader targets
    // NAME:SIZE with SIZE at most 24 (the default is 64^3).
    const size_t colon = o.source.find(':');
    if (colon == std::string::npos) return 0;
    int n = 0;
    for (size_t i = colon + 1; i < o.source.size() && n <= 24; ++i)
      n = o.source[i] >= '0' && o.source[i] <= '9' ? n * 10 + (o.source[i] - '0') : 99;
    if (n > 24) return 0;
    const tvr::Volume vol = tvr::load_source(o);
    const tvr::FrameConfig cfg = tvr::make_config(o, vol);
    if (cfg.out_w * cfg.out_h > 64 * 64) return 0;
    const tvr::FrameResult r = tvr::render_frame(cfg, vol, 1);
    if (r.image.w != int(cfg.out_w) || r.image.h != int(cfg.out_h)) __builtin_trap();
  } catch (const tvr::Error&) {
  }
  return 0;
}
