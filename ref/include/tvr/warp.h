// tvr::Warp: base-plane image -> viewport by the affine map in the frame configuration,
// nearest or bilinear (ref/README.md section 9). Twin of tvr_warp.
#pragma once
#include "tvr/base_plane.h"
#include "tvr/frame_config.h"

namespace tvr {
struct ViewBasis;
struct View;
struct Volume;
// Host maths: fills cfg.warp_m, cfg.warp_t (and out_w, out_h) from the view, once the axes,
// template lines and base plane (i0, j0, bp_w, bp_h) of cfg are set. Throws tvr::Error if the
// map does not fit Q15.16.
void configure_warp(FrameConfig& cfg, const Volume& vol, const View& view, const ViewBasis& basis);
Image warp_image(const FrameConfig& cfg, const BasePlaneImage& bp);
}  // namespace tvr
