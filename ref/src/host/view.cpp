// Host maths of a render (ref/README.md sections 1-3): the view's frame, the axes and k_dir,
// the template lines by either method, the base plane, strides and mode fields; shading and
// warp set-up are delegated to configure_shading() and configure_warp().
// Twin: none (host side); the RTL is programmed with the resulting FrameConfig.
#include "tvr/view.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tvr/error.h"
#include "tvr/shade.h"
#include "tvr/template_gen.h"
#include "tvr/tf.h"
#include "tvr/warp.h"

namespace tvr {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_volume(const Volume& vol) {
  for (int i = 0; i < 3; ++i) {
    if (vol.dims[i] < 1 || vol.dims[i] > kMaxDim)
      throw Error("volume '" + vol.name + "': dimension " + std::to_string(vol.dims[i]) + " is outside 1.." + std::to_string(kMaxDim));
    if (!(vol.spacing[i] > 0) || !std::isfinite(vol.spacing[i]))
      throw Error("volume '" + vol.name + "': spacing " + num(vol.spacing[i]) + " must be positive");
  }
  if (vol.data.size() != vol.size()) throw Error("volume '" + vol.name + "': data size does not match its dims");
}

// One template line from its slope m = d_c / |d_k| (|m| <= 1).
LineParams line_params(double m, int nk, TemplateMethod method) {
  LineParams p;
  if (method == TemplateMethod::Calculus) {
    p.num = uint32_t(std::lround(std::min(1.0, std::fabs(m)) * 65536.0));
    p.den = 65536;
    p.init = 32768;
  } else {
    const long d = std::lround(m * (nk - 1));
    const long l = nk - 1;
    if (l == 0) {
      p.num = 0;
      p.den = 1;
      p.init = 0;
    } else {
      p.num = uint32_t(2 * std::labs(d));
      p.den = uint32_t(2 * l);
      p.init = uint32_t(l);
    }
  }
  p.neg = p.num > 0 && m < 0;
  return p;
}

}  // namespace

void view_from_angles(double azimuth_deg, double elevation_deg, View& view, glm::dvec3 up) {
  const double up_len = glm::length(up);
  if (!finite(up) || !(up_len > 0)) throw Error("view: the up axis of --azimuth/--elevation must be finite and non-zero");
  const glm::dvec3 u = up / up_len;
  int c = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(u[i]) > std::abs(u[c])) c = i;
  glm::dvec3 f(0);
  f[(c + 1) % 3] = 1;
  f = glm::normalize(f - glm::dot(f, u) * u);  // never parallel to u: |u_c| is the largest
  const glm::dvec3 r = glm::cross(u, f);
  const double az = glm::radians(azimuth_deg), el = glm::radians(elevation_deg);
  const glm::dvec3 around = std::cos(az) * f + std::sin(az) * r;
  view.vpn = std::cos(el) * around + std::sin(el) * u;
  // The derivative along elevation: perpendicular to VPN, towards U, defined at the poles too.
  view.vup = std::cos(el) * u - std::sin(el) * around;
}

void check_view_directions(const glm::dvec3& vpn, const glm::dvec3& vup) {
  if (!finite(vpn) || !finite(vup)) throw Error("view: VPN and VUP must be finite");
  const double len = glm::length(vpn);
  if (!(len > 0)) throw Error("view: VPN is the zero vector");
  const double vup_len = glm::length(vup);
  if (!(vup_len > 0) || glm::length(glm::cross(vup, vpn / len)) < 1e-9 * vup_len)
    throw Error("view: VUP is zero or parallel to VPN");
}

ViewBasis view_basis(const Volume& volume, const View& view) {
  check_volume(volume);
  if (view.viewport_w < 1 || view.viewport_w > 1024 || view.viewport_h < 1 || view.viewport_h > 1024)
    throw Error("view: viewport " + std::to_string(view.viewport_w) + "x" + std::to_string(view.viewport_h) +
                " is outside 1x1 .. 1024x1024");
  check_view_directions(view.vpn, view.vup);
  ViewBasis vb;
  vb.n = view.vpn / glm::length(view.vpn);
  const glm::dvec3 c = glm::cross(view.vup, vb.n);
  vb.u = c / glm::length(c);
  vb.v = glm::cross(vb.n, vb.u);

  const std::array<double, 3>& sp = volume.spacing;
  const glm::dvec3 centre{(volume.nx() - 1) * sp[0] / 2, (volume.ny() - 1) * sp[1] / 2, (volume.nz() - 1) * sp[2] / 2};
  vb.vrp = view.vrp.value_or(centre);
  if (!finite(vb.vrp)) throw Error("view: VRP must be finite");

  if (view.window) {
    const auto& w = *view.window;
    for (double x : w)
      if (!std::isfinite(x)) throw Error("view: window values must be finite");
    if (!(w[0] < w[1]) || !(w[2] < w[3]))
      throw Error("view: window " + num(w[0]) + "," + num(w[1]) + "," + num(w[2]) + "," + num(w[3]) +
                  " is empty (need umin < umax, vmin < vmax)");
    vb.window = w;
  } else {
    // The volume's box (voxel cells, centres at x*sx) projected on u and v, centred on the VRP.
    double hu = 0, hv = 0;
    for (int corner = 0; corner < 8; ++corner) {
      glm::dvec3 p;
      for (int i = 0; i < 3; ++i) p[i] = ((corner >> i & 1) ? volume.dims[i] - 0.5 : -0.5) * sp[i];
      hu = std::max(hu, std::fabs(glm::dot(p - vb.vrp, vb.u)));
      hv = std::max(hv, std::fabs(glm::dot(p - vb.vrp, vb.v)));
    }
    const double pixel = std::max(2 * hu / view.viewport_w, 2 * hv / view.viewport_h);
    hu = pixel * view.viewport_w / 2;
    hv = pixel * view.viewport_h / 2;
    vb.window = {-hu, hu, -hv, hv};
  }
  return vb;
}

FrameConfig make_frame_config(const Volume& volume, const View& view, const RenderOptions& o) {
  const ViewBasis basis = view_basis(volume, view);
  if (o.lanes != 1 && o.lanes != 2 && o.lanes != 4 && o.lanes != 8)
    throw Error("render options: lanes " + std::to_string(o.lanes) + " must be 1, 2, 4 or 8");
  if (o.threshold < 0 || o.threshold > 255) throw Error("render options: threshold " + std::to_string(o.threshold) + " is outside 0..255");
  if (!(o.opacity_limit >= 0 && o.opacity_limit <= 1)) throw Error("render options: opacity limit " + num(o.opacity_limit) + " is outside 0..1");
  if (o.smooth_k != 0 && o.smooth_k != 3 && o.smooth_k != 5) throw Error("render options: smoothing kernel " + std::to_string(o.smooth_k) + " must be 3 or 5");
  if (!(o.smooth_thr >= -1 && o.smooth_thr <= 1)) throw Error("render options: smoothing threshold " + num(o.smooth_thr) + " is outside -1..1");
  if (o.max_jump < 1 || o.max_jump > 15) throw Error("render options: max jump " + std::to_string(o.max_jump) + " is outside 1..15");
  for (double k : {o.ka, o.kd, o.ks})
    if (!(k >= 0 && k <= 1)) throw Error("render options: ka, kd, ks must be in 0..1 (got " + num(k) + ")");
  if (!(o.shininess >= 0 && o.shininess <= 1000)) throw Error("render options: shininess " + num(o.shininess) + " is outside 0..1000");
  if (o.shade && o.mode != Mode::FirstHit && o.mode != Mode::Composite)
    throw Error("render options: shading needs a surface: use mode firsthit or composite");

  FrameConfig cfg;
  cfg.op = Op::Render;
  for (int i = 0; i < 3; ++i) cfg.dims[size_t(i)] = uint32_t(volume.dims[size_t(i)]);
  cfg.lanes = o.lanes;
  cfg.stride_y = (cfg.dims[0] + o.lanes - 1) / o.lanes;
  cfg.stride_z = cfg.stride_y * cfg.dims[1];

  // Section 1: index-space direction, principal axis, slopes.
  const std::array<double, 3> d{-basis.n.x / volume.spacing[0], -basis.n.y / volume.spacing[1], -basis.n.z / volume.spacing[2]};
  uint32_t k = 0;
  for (uint32_t i = 1; i < 3; ++i)
    if (std::fabs(d[i]) > std::fabs(d[k])) k = i;
  const uint32_t a = (k + 1) % 3, b = (k + 2) % 3;
  cfg.k_axis = k;
  cfg.k_dir = !(d[k] > 0);
  const double m_a = d[a] / std::fabs(d[k]), m_b = d[b] / std::fabs(d[k]);

  // Section 2: the template lines.
  const int nk = int(cfg.dims[k]);
  cfg.line_a = line_params(m_a, nk, o.template_method);
  cfg.line_b = line_params(m_b, nk, o.template_method);

  // Section 3: the base plane.
  const TemplateGen tpl(cfg);
  const auto [amin, amax] = std::minmax_element(tpl.tpl_a().begin(), tpl.tpl_a().end());
  const auto [bmin, bmax] = std::minmax_element(tpl.tpl_b().begin(), tpl.tpl_b().end());
  cfg.i0 = -*amax;
  cfg.j0 = -*bmax;
  cfg.bp_w = uint32_t(int(cfg.dims[a]) + *amax - *amin);
  cfg.bp_h = uint32_t(int(cfg.dims[b]) + *bmax - *bmin);

  // Ray operator.
  cfg.mode = o.mode;
  cfg.leap = o.leap;
  cfg.threshold = uint32_t(o.threshold);
  if (o.subvoxel && o.mode != Mode::FirstHit) throw Error("render options: the sub-voxel hit position needs mode firsthit");
  cfg.subvoxel = o.subvoxel;
  cfg.slope = {int32_t(std::lround(m_a * 65536.0)), int32_t(std::lround(m_b * 65536.0))};
  cfg.opacity_limit = uint32_t(std::lround(o.opacity_limit * 65536.0));
  cfg.tf = o.tf_set ? o.tf : default_tf();
  // A step moves one voxel along k: world length s_k / |n_k|, in units of the smallest
  // spacing (the length the TF's opacities are for; head-on along an isotropic axis: 1).
  if (o.mode == Mode::Composite && o.opacity_correction) {
    const double smin = std::min({volume.spacing[0], volume.spacing[1], volume.spacing[2]});
    cfg.tf = correct_opacity(cfg.tf, std::max(1.0, volume.spacing[k] / (std::fabs(basis.n[int(k)]) * smin)));
  }

  // Shading: the switches here, the vectors, scales and LUTs in configure_shading().
  cfg.shade = o.shade;
  if (o.white_material && !(o.shade && o.mode == Mode::FirstHit))
    throw Error("render options: the white material needs mode firsthit with shading");
  cfg.white_material = o.white_material;
  cfg.normals = o.normals;
  cfg.smooth_k = uint32_t(o.smooth_k);
  cfg.smooth_thr = int32_t(std::lround(o.smooth_thr * 16384.0));
  cfg.max_jump = uint32_t(o.max_jump);
  cfg.ka = uint32_t(std::lround(o.ka * 256));
  cfg.kd = uint32_t(std::lround(o.kd * 256));
  cfg.ks = uint32_t(std::lround(o.ks * 256));
  cfg.rsqrt = make_rsqrt_lut();
  cfg.spec = make_spec_lut(o.shininess);
  configure_shading(cfg, volume, basis, o);

  cfg.bilinear = o.bilinear;
  cfg.out_w = uint32_t(view.viewport_w);
  cfg.out_h = uint32_t(view.viewport_h);
  configure_warp(cfg, volume, view, basis);

  if (const std::string e = cfg.validate(); !e.empty()) throw Error(e);
  return cfg;
}

}  // namespace tvr
