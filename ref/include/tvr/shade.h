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
  // The unit normal of pixel (c, r) before smoothing; zero where there is no hit.
  Normal normal_at(const BasePlaneImage& bp, const Volume& vol, int c, int r) const;
  // Unit normals of every pixel (normal_at).
  std::vector<Normal> normals(const BasePlaneImage& bp, const Volume& vol) const;
  bool smoothing() const { return cfg_.smooth_k == 3 || cfg_.smooth_k == 5; }
  // The smoothed normal of pixel (c, r) (cfg.smooth_k 3 or 5) from every pixel's normal n
  // (row-major, bp's size); n's own when smoothing is off.
  Normal smooth_at(const BasePlaneImage& bp, const Normal* n, int c, int r) const;
  // Smoothed normals of every pixel (smooth_at).
  std::vector<Normal> smooth(const BasePlaneImage& bp, const std::vector<Normal>& n) const;
  // Phong on one pixel with unit normal n.
  uint32_t phong(uint32_t rgba, const Normal& n) const;
  // A hit pixel's shaded rgba: phong with the material (white: rgb 255, alpha kept, so the hit
  // value's steps from voxel layer to voxel layer do not show).
  uint32_t lit(uint32_t rgba, const Normal& n) const { return phong(cfg_.white_material ? rgba | 0x00FFFFFFu : rgba, n); }
  // Throws when bp and vol cannot be shaded (mode, size, gradient normals without voxels).
  void check(const BasePlaneImage& bp, const Volume& vol) const;
  // The whole stage, in place; a no-op when cfg.shade is false.
  void run(BasePlaneImage& bp, const Volume& vol) const;

 private:
  // The (scaled, unnormalised) central-difference or Sobel gradient at voxel (a, b, k).
  Normal gradient(const Volume& vol, int a, int b, int k) const;

  const FrameConfig& cfg_;
};

}  // namespace tvr
