// tvr::Slice: an oblique slice of the volume (ref/README.md section 10), and the host maths
// that places it. Twin of tvr_slice.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "tvr/base_plane.h"
#include "tvr/frame_config.h"
#include "tvr/volume.h"

namespace tvr {

struct SliceOptions {
  std::optional<std::string> preset;              // axial | sagittal | coronal
  std::optional<std::array<double, 3>> origin;    // --origin x,y,z: the slice centre, index space
  std::optional<std::array<double, 6>> axes;      // --axes sx,sy,sz,tx,ty,tz: in-plane directions
  double position = 0.5;                          // --position f: preset plane at f of the axis
  int viewport_w = 256, viewport_h = 256;
  bool trilinear = false;
};

// Throws tvr::Error when --axes (s then t) has a zero direction or two parallel ones.
void check_slice_axes(const std::array<double, 6>& axes);

// Throws tvr::Error on a degenerate plane (zero or parallel axes) or a bad viewport.
FrameConfig make_slice_config(const Volume& vol, const SliceOptions& options, uint32_t lanes);
Image slice_image(const FrameConfig& cfg, const Volume& vol);

}  // namespace tvr
