// One frame of the viewer: the state's command line rendered by the reference's fast path
// (tvr::FastRenderer, the volume prepared once for every frame; the same bytes as the stage
// model) or, with --rtl, by the Verilated tvr_top (tvr_tb::sim_frame) and checked against it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tvr/base_plane.h"
#include "tvr/fast_renderer.h"
#include "tvr/volume.h"
#include "viewer_state.h"

namespace tvr_view {

struct Session {
  tvr::Volume volume;
  std::string source;
  FlagList flags;  // the user's
  bool rtl = false;
  std::unique_ptr<tvr::FastRenderer> renderer;  // made for `volume` once it is loaded; one user at a time
};

struct Frame {
  tvr::Image image;              // RGBA8 for display: gray expanded, alpha 255
  std::vector<std::string> args;  // the `tvr` arguments of the frame
  std::string error;             // the frame failed (the image is empty)
  std::string info;              // base plane, samples, leaps; cycles with --rtl
  double ms = 0;                 // wall time of the render (RTL: the simulation)
  uint64_t cycles = 0;           // --rtl: CNT_CYCLES
  int exact = -1;                // --rtl: 1 the RTL image equals the reference, 0 it differs
};

// Never throws: a bad state gives Frame::error.
Frame render_state(const Session& session, const ViewerState& state);

// The image as RGBA8 bytes for a texture or a screenshot: gray modes in all three channels,
// alpha 255 (composite: its premultiplied colour over black).
tvr::Image display_image(const tvr::Image& img, bool gray);

}  // namespace tvr_view
