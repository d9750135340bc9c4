// The orthographic view and the render options, and make_frame_config(): the host-side maths
// (axes, template lines, base plane, warp, light and view vectors, LUTs) that turns them into
// the FrameConfig both the reference and the RTL render from.
#pragma once
#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "tvr/frame_config.h"
#include "tvr/volume.h"

namespace tvr {

// World coordinates: voxel (x,y,z) centre at (x*sx, y*sy, z*sz).
struct View {
  std::optional<glm::dvec3> vrp;               // default: the volume's centre
  glm::dvec3 vpn{0, 0, 1};                     // towards the viewer
  glm::dvec3 vup{0, 1, 0};
  std::optional<std::array<double, 4>> window;  // umin, umax, vmin, vmax; default: fits the volume
  int viewport_w = 256, viewport_h = 256;
};

// --azimuth/--elevation (degrees) as VPN and VUP, turning about the up axis U = up/|up|
// (--vup, default +y). The angle frame: c = the index of U's largest |component| (ties: the
// lower), F = e_((c+1) mod 3) made perpendicular to U and normalised (the view at azimuth 0),
// R = U x F. Then VPN = cos(el)(cos(az) F + sin(az) R) + sin(el) U, and VUP = the derivative
// along elevation, cos(el) U - sin(el)(cos(az) F + sin(az) R). For U = +y: F = +z, R = +x
// (azimuth about +y from +z, towards +x; elevation towards +y); for U = +z: F = +x, R = +y.
// Throws tvr::Error if `up` is zero or not finite.
void view_from_angles(double azimuth_deg, double elevation_deg, View& view, glm::dvec3 up = {0, 1, 0});

enum class TemplateMethod { Calculus, Projections };

struct RenderOptions {
  Mode mode = Mode::FirstHit;
  uint32_t lanes = 4;                 // P
  bool leap = true;
  TemplateMethod template_method = TemplateMethod::Calculus;
  int threshold = 60;                 // firsthit
  bool subvoxel = false;              // firsthit: sub-voxel hit position (--hit subvoxel)
  bool white_material = false;        // firsthit + Phong: --material white
  double opacity_limit = 0.95;        // composite early termination; 1 = off
  std::array<uint32_t, 256> tf{};     // RGBA8 transfer function (composite, shading colour)
  bool tf_set = false;
  bool opacity_correction = true;     // composite: alpha corrected for the step length
  bool shade = false;
  NormalMethod normals = NormalMethod::PolygonSum;
  int smooth_k = 0;                   // 0, 3, 5
  double smooth_thr = 0.8;            // cos of the largest angle between averaged normals
  int max_jump = 4;
  glm::dvec3 light{0, 0, 1};          // towards the light, world; default: from the viewer
  bool light_set = false;
  double ka = 0.2, kd = 0.8, ks = 0.3, shininess = 16;
  bool bilinear = true;
};

// Throws tvr::Error unless VPN and VUP are finite and non-zero and VUP is not parallel to VPN
// (the command line reports it as a usage error, make_frame_config as a view error).
void check_view_directions(const glm::dvec3& vpn, const glm::dvec3& vup);

// The view's frame: n = VPN/|VPN|, u = (VUP x n)/|VUP x n|, v = n x u; the VRP (default the
// volume centre) and the window (default: the volume's projected bounding box, centred, widened
// to the viewport's aspect ratio so pixels are square). Throws tvr::Error when degenerate.
struct ViewBasis {
  glm::dvec3 n, u, v, vrp;
  std::array<double, 4> window;  // umin, umax, vmin, vmax
};
ViewBasis view_basis(const Volume& volume, const View& view);

// Throws tvr::Error on a degenerate view (zero VPN, VUP parallel to VPN, empty window, zero or
// too large viewport) or options out of range.
FrameConfig make_frame_config(const Volume& volume, const View& view, const RenderOptions& options);

}  // namespace tvr
