// tvr::ideal_render and tvr::psnr: the float "ideal" renderer that the fixed-point pipeline is
// measured against. Continuous rays along -n, 3x3 per viewport pixel (averaged: a box-filtered
// image), one sample per slice of the principal axis, trilinear or nearest sampling, the five
// ray operators in float (same opacity limit), float Phong with the normal of the continuous
// surface (where the trilinear interpolant first reaches the threshold, or the lowest value the
// TF shows): five polygons of neighbouring rays' surface points, or the interpolant's gradient.
// No smoothing: the float normals of a continuous surface need none. No twin in the RTL.
#include "tvr/ideal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tvr/error.h"

namespace tvr {

namespace {

struct Sampler {
  const Volume& vol;
  IdealSampling mode;

  double voxel(int x, int y, int z) const { return vol.at_or_zero(x, y, z); }
  // Value at index point p (taps outside the volume read 0).
  double at(const glm::dvec3& p) const {
    if (mode == IdealSampling::Nearest)
      return voxel(int(std::floor(p.x + 0.5)), int(std::floor(p.y + 0.5)), int(std::floor(p.z + 0.5)));
    const glm::dvec3 f0 = glm::floor(p), f = p - f0;
    const int x = int(f0.x), y = int(f0.y), z = int(f0.z);
    double s = 0;
    for (int t = 0; t < 8; ++t) {
      const int dx = t & 1, dy = (t >> 1) & 1, dz = (t >> 2) & 1;
      const double w = (dx ? f.x : 1 - f.x) * (dy ? f.y : 1 - f.y) * (dz ? f.z : 1 - f.z);
      if (w != 0.0) s += w * voxel(x + dx, y + dy, z + dz);
    }
    return s;
  }
  // World-space gradient of the trilinear interpolant (central differences, one voxel).
  glm::dvec3 gradient(const glm::dvec3& p) const {
    const Sampler lin{vol, IdealSampling::Trilinear};
    glm::dvec3 g;
    for (int c = 0; c < 3; ++c) {
      glm::dvec3 lo = p, hi = p;
      lo[c] -= 1.0;
      hi[c] += 1.0;
      g[c] = (lin.at(hi) - lin.at(lo)) / (2.0 * vol.spacing[size_t(c)]);
    }
    return g;
  }
};

// One ray's float result.
struct RayResult {
  bool inside = false;         // met the volume
  bool hit = false;            // has a surface point (firsthit, composite, mip/minip sample)
  double depth = 0;            // steps from the base plane
  glm::dvec3 hit_idx{0.0};     // the operator's sample point, index space
  bool surf = false;           // the continuous surface: trilinear crossing of surf_thr
  double surf_depth = 0;
  glm::dvec3 surf_idx{0.0};
  glm::dvec3 rgb{0.0};         // 0..255
  double alpha = 1.0;          // 0..1
};

glm::dvec4 tf_at(const FrameConfig& cfg, double v) {
  v = std::clamp(v, 0.0, 255.0);
  const int i0 = int(std::floor(v)), i1 = std::min(i0 + 1, 255);
  const double f = v - i0;
  glm::dvec4 out;
  for (int ch = 0; ch < 4; ++ch) {
    const double a = (cfg.tf[size_t(i0)] >> (8 * ch)) & 255, b = (cfg.tf[size_t(i1)] >> (8 * ch)) & 255;
    out[ch] = a + f * (b - a);
  }
  return out;
}

uint8_t to8(double x) { return uint8_t(std::clamp(std::lround(x), 0L, 255L)); }

}  // namespace

namespace {

// The ideal image at `ss` times the viewport's resolution (same window).
Image render_rays(const Volume& vol, const View& view, const RenderOptions& options, IdealSampling sampling, int ss) {
  const FrameConfig cfg = make_frame_config(vol, view, options);  // axes, TF; checks the options
  const ViewBasis basis = view_basis(vol, view);
  const Sampler smp{vol, sampling};
  const int W = view.viewport_w * ss, H = view.viewport_h * ss;
  const int ka = int(cfg.k_axis), aa = (ka + 1) % 3, ba = (ka + 2) % 3;
  const int nk = vol.dims[size_t(ka)];
  const glm::dvec3 sp(vol.spacing[0], vol.spacing[1], vol.spacing[2]);
  const glm::dvec3 dir = -basis.n / sp;  // index space
  const auto& win = basis.window;
  const double du = (win[1] - win[0]) / W, dv = (win[3] - win[2]) / H;
  const double thr = double(options.threshold), limit = std::min(1.0, options.opacity_limit);

  // The surface the shading normals are taken from: where the trilinear interpolant first
  // reaches the threshold (firsthit) or the lowest value the TF makes visible (composite).
  double surf_thr = thr;
  if (options.mode == Mode::Composite) {
    surf_thr = 256;
    for (int v = 255; v >= 0; --v)
      if ((cfg.tf[size_t(v)] >> 24) > 0) surf_thr = v;
  }
  const Sampler lin{vol, IdealSampling::Trilinear};
  const bool shading = options.shade && (options.mode == Mode::FirstHit || options.mode == Mode::Composite);
  std::vector<RayResult> rays(size_t(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const glm::dvec3 q = basis.vrp + (win[0] + (x + 0.5) * du) * basis.u + (win[3] - (y + 0.5) * dv) * basis.v;
      const glm::dvec3 qi = q / sp;
      RayResult& res = rays[size_t(y) * W + x];
      double sum = 0, vmax = 0, vmin = 255;
      int count = 0;
      bool have_prev = false, done = false;
      double prev_v = 0, prev_t = 0;
      glm::dvec3 prev_p(0.0), acc(0.0);
      double acc_a = 0;
      for (int s = 0; s < nk && !(done && (res.surf || !shading)); ++s) {
        const int kk = cfg.k_dir ? nk - 1 - s : s;
        const glm::dvec3 p = qi + ((kk - qi[ka]) / dir[ka]) * dir;
        const bool in = p[aa] >= -0.5 && p[aa] < vol.dims[size_t(aa)] - 0.5 && p[ba] >= -0.5 && p[ba] < vol.dims[size_t(ba)] - 0.5;
        if (!in) {
          have_prev = false;
          continue;
        }
        res.inside = true;
        const double v = smp.at(p), vt = sampling == IdealSampling::Trilinear ? v : lin.at(p);
        if (!res.surf && vt >= surf_thr) {
          const double f = have_prev && vt > prev_t ? std::clamp((surf_thr - prev_t) / (vt - prev_t), 0.0, 1.0) : 1.0;
          res.surf = true;
          res.surf_idx = have_prev ? prev_p + f * (p - prev_p) : p;
          res.surf_depth = have_prev ? s - 1 + f : s;
        }
        switch (done ? Mode(255) : options.mode) {
          default: break;
          case Mode::FirstHit:
            if (v >= thr) {
              // Trilinear: the iso-surface crossing between the previous sample and this one.
              double f = 1.0;
              if (sampling == IdealSampling::Trilinear && have_prev && v > prev_v) f = std::clamp((thr - prev_v) / (v - prev_v), 0.0, 1.0);
              res.hit = true;
              res.hit_idx = have_prev ? prev_p + f * (p - prev_p) : p;
              res.depth = have_prev ? s - 1 + f : s;
              res.rgb = glm::dvec3(v);
              done = true;
            }
            break;
          case Mode::Average:
            sum += v;
            ++count;
            break;
          case Mode::Mip:
            if (v > vmax) vmax = v, res.hit = true, res.depth = s, res.hit_idx = p;
            break;
          case Mode::MinIp:
            if (v < vmin) vmin = v, res.hit = true, res.depth = s, res.hit_idx = p;
            break;
          case Mode::Composite: {
            const glm::dvec4 e = tf_at(cfg, v);
            const double a = e[3] / 255.0;
            if (a > 0.0) {
              if (!res.hit) res.hit = true, res.depth = s, res.hit_idx = p;
              const double w = (1.0 - acc_a) * a;
              acc += w * glm::dvec3(e[0], e[1], e[2]);
              acc_a += w;
              if (acc_a >= limit) done = true;
            }
            break;
          }
        }
        have_prev = true;
        prev_v = v;
        prev_t = vt;
        prev_p = p;
      }
      switch (options.mode) {
        case Mode::FirstHit: break;
        case Mode::Average: res.rgb = glm::dvec3(count ? sum / count : 0.0); break;
        case Mode::Mip: res.rgb = glm::dvec3(vmax); break;
        case Mode::MinIp: res.rgb = glm::dvec3(res.inside ? vmin : 0.0); break;
        case Mode::Composite:
          res.rgb = acc;
          res.alpha = acc_a;
          break;
      }
    }

  // Shading: float normals and Phong, V = n, L towards the light (default the viewer).
  if (shading) {
    const glm::dvec3 V = basis.n;
    const glm::dvec3 L = options.light_set ? glm::normalize(options.light) : V;
    std::vector<glm::dvec3> col(rays.size());
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const RayResult& r = rays[size_t(y) * W + x];
        col[size_t(y) * W + x] = r.rgb;
        if (!r.hit) continue;
        glm::dvec3 nrm(0.0);
        if (!r.surf) {
          nrm = V;
        } else if (options.normals == NormalMethod::Gradient || options.normals == NormalMethod::Sobel) {
          nrm = -smp.gradient(r.surf_idx);
        } else {
          // Five polygons of the neighbours' hit points (world), oriented towards the viewer.
          static const int kDx[4] = {1, 0, -1, 0}, kDy[4] = {0, -1, 0, 1};  // E, N (up), W, S
          glm::dvec3 d[4] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
          bool ok[4];
          const glm::dvec3 hp = r.surf_idx * sp;
          for (int e = 0; e < 4; ++e) {
            const int xq = x + kDx[e], yq = y + kDy[e];
            ok[e] = false;
            if (xq < 0 || yq < 0 || xq >= W || yq >= H) continue;
            const RayResult& o = rays[size_t(yq) * W + xq];
            if (!o.surf || std::abs(o.surf_depth - r.surf_depth) > options.max_jump) continue;
            ok[e] = true;
            d[e] = o.surf_idx * sp - hp;
          }
          for (int e = 0; e < 4; ++e)
            if (ok[e] && ok[(e + 1) % 4]) nrm += glm::cross(d[e], d[(e + 1) % 4]);
          if (ok[0] && ok[1] && ok[2] && ok[3]) nrm += glm::cross(d[0] - d[2], d[1] - d[3]);
          if (glm::dot(nrm, V) < 0) nrm = -nrm;
        }
        const double len = glm::length(nrm);
        nrm = len > 1e-12 ? nrm / len : V;
        const double ndl = glm::dot(nrm, L), ndv = glm::dot(nrm, V);
        const double rdv = 2.0 * ndl * ndv - glm::dot(L, V);
        const double spec = std::pow(std::max(0.0, rdv), options.shininess);
        const double lit = options.ka + options.kd * std::max(0.0, ndl);
        col[size_t(y) * W + x] = glm::min(r.rgb * lit + 255.0 * options.ks * spec, glm::dvec3(255.0));
      }
    for (size_t i = 0; i < rays.size(); ++i) rays[i].rgb = col[i];
  }

  Image img;
  img.w = W;
  img.h = H;
  img.rgba.assign(size_t(W) * H, 0);
  img.depth.assign(size_t(W) * H, kNoDepth);
  for (size_t i = 0; i < rays.size(); ++i) {
    const RayResult& r = rays[i];
    if (!r.inside) continue;  // background, as the warp gives outside the base plane
    const double a = options.mode == Mode::Composite ? 255.0 * r.alpha : 255.0;
    img.rgba[i] = pack_rgba(to8(r.rgb.x), to8(r.rgb.y), to8(r.rgb.z), to8(a));
    const bool has_depth = options.mode == Mode::FirstHit || options.mode == Mode::Composite ||
                           (options.mode == Mode::Mip && r.hit);
    if (has_depth && r.hit) img.depth[i] = uint16_t(std::lround(r.depth));
  }
  return img;
}

}  // namespace

Image ideal_render(const Volume& vol, const View& view, const RenderOptions& options, IdealSampling sampling) {
  if (vol.data.size() != vol.size() || vol.size() == 0) throw Error("ideal: volume " + vol.name + " has no data");
  // Each pixel is the mean of kSuper x kSuper rays over its area (a box-filtered image).
  constexpr int kSuper = 3;
  const Image hi = render_rays(vol, view, options, sampling, kSuper);
  Image img;
  img.w = view.viewport_w;
  img.h = view.viewport_h;
  img.rgba.assign(size_t(img.w) * img.h, 0);
  img.depth.assign(size_t(img.w) * img.h, kNoDepth);
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) {
      double sum[4] = {0, 0, 0, 0};
      for (int sy = 0; sy < kSuper; ++sy)
        for (int sx = 0; sx < kSuper; ++sx) {
          const uint32_t p = hi.rgba[size_t(y * kSuper + sy) * hi.w + size_t(x * kSuper + sx)];
          for (int ch = 0; ch < 4; ++ch) sum[ch] += (p >> (8 * ch)) & 255;
        }
      const double n = kSuper * kSuper;
      img.rgba[size_t(y) * img.w + x] = pack_rgba(to8(sum[0] / n), to8(sum[1] / n), to8(sum[2] / n), to8(sum[3] / n));
      img.depth[size_t(y) * img.w + x] = hi.depth[size_t(y * kSuper + kSuper / 2) * hi.w + size_t(x * kSuper + kSuper / 2)];
    }
  return img;
}

double psnr(const Image& a, const Image& b) {
  if (a.w != b.w || a.h != b.h || a.rgba.size() != b.rgba.size() || a.rgba.size() != size_t(a.w) * size_t(a.h))
    throw Error("psnr: images differ in size (" + std::to_string(a.w) + "x" + std::to_string(a.h) + " vs " +
                std::to_string(b.w) + "x" + std::to_string(b.h) + ")");
  if (a.rgba.empty()) throw Error("psnr: empty images");
  double se = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i)
    for (int ch = 0; ch < 3; ++ch) {
      const double d = double((a.rgba[i] >> (8 * ch)) & 255) - double((b.rgba[i] >> (8 * ch)) & 255);
      se += d * d;
    }
  if (se == 0) return std::numeric_limits<double>::infinity();
  const double mse = se / (3.0 * double(a.rgba.size()));
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace tvr
