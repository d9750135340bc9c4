// tvr::Warp: base-plane image -> viewport by the affine map in the frame configuration,
// nearest or bilinear (ref/README.md section 9). Twin of tvr_warp.
#pragma once
#include "tvr/base_plane.h"
#include "tvr/frame_config.h"

namespace tvr {
Image warp_image(const FrameConfig& cfg, const BasePlaneImage& bp);
}  // namespace tvr
