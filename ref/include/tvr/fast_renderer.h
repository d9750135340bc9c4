// tvr::FastRenderer: the same frames as render_frame (renderer.h), bit for bit, made for the
// CPU rather than after the RTL's stages: the volume prepared once (brick map, one copy per
// principal axis in (a, b, k) order) and reused by every frame; per-mode templated ray loops
// with per-frame offset tables; the same bundle walk and leaping as LeapTraverser, so the
// counters agree too; base-plane rows, shading and warp as phases of one job on a thread pool
// (one wake-up per frame, no halo rows). `tvr --engine fast`
// (the default); tests/ref/test_fast.cpp checks it against the stage model.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "tvr/frame_config.h"
#include "tvr/leap_traverser.h"
#include "tvr/renderer.h"
#include "tvr/volume.h"

namespace tvr {

class ThreadPool;

// What does not depend on the view, kept across frames.
class PreparedVolume {
 public:
  explicit PreparedVolume(const Volume& vol) : vol_(vol) {}  // vol must outlive this object
  const Volume& volume() const { return vol_; }
  // The brick map (BrickScan), built on first use.
  const BrickMap& bricks();
  // The voxels in (a, b, k) order for principal axis k_axis: a fastest, rows of Na voxels,
  // slices `slice` bytes apart (Na Nb rounded up to an odd number of cache lines); built on
  // first use.
  struct Permuted {
    const uint8_t* vox;
    size_t slice;
  };
  Permuted permuted(uint32_t k_axis);
  // ms spent preparing so far (brick map, permuted copies).
  double prepare_ms() const { return prepare_ms_; }

 private:
  const Volume& vol_;
  BrickMap bricks_;
  bool have_bricks_ = false;
  std::array<std::vector<uint8_t>, 3> permuted_;
  double prepare_ms_ = 0;
};

class FastRenderer {
 public:
  // threads <= 0: all cores.
  FastRenderer(const Volume& vol, int threads);
  ~FastRenderer();
  // As render_frame(cfg, vol, threads); stats.ms includes any preparation this frame needed.
  FrameResult render(const FrameConfig& cfg);
  // ms spent preparing the volume so far, over every frame.
  double prepare_ms() const { return prepared_.prepare_ms(); }

 private:
  PreparedVolume prepared_;
  std::unique_ptr<ThreadPool> pool_;
};

}  // namespace tvr
