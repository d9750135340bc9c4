// tvr::Shade: the shading pipeline on the base-plane image (ref/README.md section 8):
// five-polygon or gradient normals, optional smoothing, Phong. Twin of tvr_shade.
#pragma once
#include <array>
#include <cstdint>

#include "tvr/base_plane.h"
#include "tvr/frame_config.h"
#include "tvr/volume.h"

namespace tvr {

struct View;
struct ViewBasis;
struct RenderOptions;
// Host maths: light and view vectors in the (a,b,k) frame, normal scales from the spacing,
// ka/kd/ks, smoothing threshold, spec and rsqrt LUTs; cfg's axes must be set.
void configure_shading(FrameConfig& cfg, const Volume& vol, const ViewBasis& basis, const RenderOptions& options);

using Normal = std::array<int32_t, 3>;  // (a, b, k) frame

// The shared normaliser: a non-zero integer vector -> unit Q1.14.
Normal normalize_q14(const Normal& n, const std::array<uint32_t, kRsqrtLutSize>& rsqrt);

class Shade {
 public:
  explicit Shade(const FrameConfig& cfg) : cfg_(cfg) {}
  // Unit normals of every pixel (zero where there is no hit), before smoothing.
  std::vector<Normal> normals(const BasePlaneImage& bp, const Volume& vol) const;
  // Smoothed normals (cfg.smooth_k 3 or 5); the input when smoothing is off.
  std::vector<Normal> smooth(const BasePlaneImage& bp, const std::vector<Normal>& n) const;
  // Phong on one pixel with unit normal n.
  uint32_t phong(uint32_t rgba, const Normal& n) const;
  // The whole stage, in place; a no-op when cfg.shade is false.
  void run(BasePlaneImage& bp, const Volume& vol) const;

 private:
  const FrameConfig& cfg_;
};

}  // namespace tvr
