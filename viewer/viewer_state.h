// What the viewer shows, as a `tvr` command line: the user's flags plus the settings the window
// changes (view angles, zoom, mode, threshold, transfer function, shading, smoothing, slice
// plane). Every frame is rendered from the arguments of `command_args()`, parsed by the same
// CliParser as `tvr render`, so the window shows exactly what that command writes.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "tvr/cli_options.h"
#include "tvr/volume.h"

namespace tvr_view {

// The modes the window cycles through: the five ray operators and the slice.
extern const std::vector<std::string> kModes;            // firsthit .. composite, slice
extern const std::vector<std::string> kSlicePresets;     // axial, sagittal, coronal
constexpr double kSmoothDeg = 30;                        // --smooth K,30 when smoothing is on

struct ViewerState {
  double azimuth = 0, elevation = 0;  // degrees (--azimuth, --elevation)
  double zoom = 1;                    // the default window divided by zoom
  std::string mode = "firsthit";      // one of kModes
  int threshold = 60;                 // firsthit
  std::string tf = "gray";            // composite: a preset or a file
  bool shade = false;                 // Phong (firsthit, composite)
  int smooth_k = 0;                   // 0, 3, 5
  std::string preset = "axial";       // slice
  double position = 0.5;              // slice, 0..1
  bool operator==(const ViewerState& o) const;
  bool operator!=(const ViewerState& o) const { return !(*this == o); }
};

// The user's command line split into flags (name, value; value empty for a switch), without
// the program and command. Throws tvr::UsageError on a value missing after a flag.
using FlagList = std::vector<std::pair<std::string, std::string>>;
FlagList split_flags(const std::vector<std::string>& args, std::string& source);

// The initial state from the user's flags (--azimuth, --mode, --preset starts in slice mode...).
ViewerState initial_state(const tvr::CliOptions& parsed, const FlagList& flags);

// The `tvr` arguments (after the program name) for the state: "render SOURCE ..." or
// "slice SOURCE ...". `window`: --window for a zoomed render (empty: none).
std::vector<std::string> command_args(const std::string& source, const FlagList& user, const ViewerState& s,
                                      const std::string& window);

// The parsed options of the state, with --window set from the zoom (view_basis of the
// unzoomed view, scaled about its centre). Also returns the argument list used.
tvr::CliOptions state_options(const tvr::Volume& vol, const std::string& source, const FlagList& user,
                              const ViewerState& s, std::vector<std::string>* args_out);

// A shell-quoted command line ("tvr render data/x --azimuth 30 ...").
std::string shell_line(const std::vector<std::string>& args);

// Turns the view: azimuth wraps to [-180, 180), elevation clamps to [-90, 90].
void turn(ViewerState& s, double d_azimuth, double d_elevation);

}  // namespace tvr_view
