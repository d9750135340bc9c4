// The float "ideal" renderer, only for measuring quality (--stats): the same view and mode with
// continuous rays, real-valued operators, normals and shading, straight into the viewport.
#pragma once
#include "tvr/base_plane.h"
#include "tvr/view.h"
#include "tvr/volume.h"

namespace tvr {
// How the ideal rays sample the volume (nearest: the float counterpart of reading voxels).
enum class IdealSampling { Trilinear, Nearest };
Image ideal_render(const Volume& vol, const View& view, const RenderOptions& options,
                   IdealSampling sampling = IdealSampling::Nearest);
// PSNR in dB of a against b over the rgb channels (inf when identical).
double psnr(const Image& a, const Image& b);
}  // namespace tvr
