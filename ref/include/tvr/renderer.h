// tvr::render_frame: runs the stages of one frame as the core does (tvr_top): for a render,
// brick scan, template generator, ray dispatch, leaping traverser, address unit (reading the
// P-bank memory image), compositor -> base-plane image, then shading and warp; for a slice,
// the slice unit. Multithreaded over base-plane rows, identical bytes for any thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "tvr/base_plane.h"
#include "tvr/frame_config.h"
#include "tvr/volume.h"

namespace tvr {

struct FrameStats {
  uint64_t samples = 0;         // lane samples (voxel reads)
  uint64_t leaps = 0;           // LEAP beats (brick runs skipped)
  uint64_t leap_steps = 0;      // steps skipped by leaps, per bundle
  uint64_t bundles = 0;
  uint64_t early_term = 0;      // bundles ended before s_end (all lanes done)
  uint64_t voxels_visited = 0;  // samples + P * leap_steps: voxels the rays passed
  double ms = 0;                // wall time of render_frame
};

struct FrameResult {
  BasePlaneImage bp;  // empty for a slice
  Image image;
  FrameStats stats;
};

// Debug hooks of a render. visits: when non-null, resized to the volume and incremented for
// every sampled voxel (x + nx*(y + ny*z)); forces one thread.
struct FrameDebug {
  std::vector<uint32_t>* visits = nullptr;
};

// threads <= 0: all cores. Throws tvr::Error when cfg.validate() fails or the volume's dims
// differ from cfg.dims.
FrameResult render_frame(const FrameConfig& cfg, const Volume& vol, int threads);
FrameResult render_frame(const FrameConfig& cfg, const Volume& vol, int threads, const FrameDebug& debug);

// Only the stages up to the base-plane image (no shading, no warp).
BasePlaneImage render_base_plane(const FrameConfig& cfg, const Volume& vol, int threads, FrameStats& stats,
                                 const FrameDebug& debug = {});

}  // namespace tvr
