// The command line shared by `tvr` and the testbench's `tvr-sim`:
//     PROGRAM render SOURCE [flags]      PROGRAM slice SOURCE [flags]
// SOURCE is a volume file or --phantom NAME[:SIZE]. A program may register extra flags with a
// callback and help text (tvr-sim: --mem-latency N, --trace FILE, ...). Every mistake in the
// command line is a UsageError (the programs exit with code 2); the flags: ref/README.md, "Usage".
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tvr/error.h"
#include "tvr/frame_config.h"
#include "tvr/slice.h"
#include "tvr/view.h"
#include "tvr/volume.h"

namespace tvr {

struct UsageError : Error {
  using Error::Error;
};

struct CliOptions {
  std::string command;  // "render", "slice", or a command added with add_command ("view")
  std::string source;   // file name, or phantom spec when volume.phantom
  VolumeOptions volume;
  View view;
  std::optional<std::array<double, 2>> angles;  // --azimuth, --elevation when given (degrees)
  glm::dvec3 angles_axis{0, 1, 0};              // the axis they turn about (--vup)
  RenderOptions render;
  SliceOptions slice;
  std::string out, depth_out, base_plane_out;
  bool stats = false;
  int threads = 0;  // 0: all cores
  bool help = false;
};

class CliParser {
 public:
  explicit CliParser(std::string program);

  // An extra flag with a value ("--mem-latency", "N", help); `on_value` may throw UsageError
  // (or tvr::Error, reported as a usage error naming the flag).
  void add_option(const std::string& flag, const std::string& metavar, const std::string& help,
                  std::function<void(const std::string&)> on_value);
  // An extra flag without a value.
  void add_switch(const std::string& flag, const std::string& help, std::function<void()> on_set);

  // A further command that takes every render and slice flag and needs no output flag
  // (tvr-view's "view"); shown first in the usage text.
  void add_command(const std::string& name, const std::string& help);

  // argv[0] is the program name. Throws UsageError.
  CliOptions parse(int argc, const char* const* argv) const;
  // The arguments after the program name.
  CliOptions parse(const std::vector<std::string>& args) const;
  std::string usage() const;

 private:
  struct Extra {
    std::string flag, metavar, help;
    std::function<void(const std::string&)> on_value;  // empty for a switch
    std::function<void()> on_set;
  };
  std::string program_;
  std::vector<Extra> extras_;
  std::vector<std::pair<std::string, std::string>> commands_;  // add_command: name, help
};

// Parsers of flag values, shared with the extra flags' callbacks; all throw UsageError naming
// the flag and the value.
long parse_int(const std::string& flag, const std::string& text, long lo, long hi);
double parse_real(const std::string& flag, const std::string& text, double lo, double hi);
std::vector<double> parse_reals(const std::string& flag, const std::string& text, size_t count);

// The volume of SOURCE (load_volume / make_phantom). Throws tvr::Error.
Volume load_source(const CliOptions& options);
// The frame configuration of the command (make_frame_config or make_slice_config).
FrameConfig make_config(const CliOptions& options, const Volume& volume);
// The view of frame n of a turntable (tvr --frames, --azimuth-step): the azimuth advanced by
// n steps of step_deg, about the --vup axis (or in the --angles' azimuth).
View turntable_view(const CliOptions& options, double step_deg, int n);

}  // namespace tvr
