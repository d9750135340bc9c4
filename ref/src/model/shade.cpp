// tvr::Shade and the shading host maths (ref/README.md section 8): five-polygon or gradient
// normals on the base-plane image, the shared Q1.14 normaliser, KxK smoothing, Phong.
// Twin: rtl/tvr_shade.sv (with rtl/tvr_normalize.sv).
#include "tvr/shade.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "tvr/error.h"
#include "tvr/view.h"

namespace tvr {

namespace {

constexpr int64_t kOne = 16384;  // 1.0 in Q1.14

int32_t to_q14(double x) { return int32_t(std::lround(x * double(kOne))); }

uint32_t to_u18(double k, const char* name) {
  if (!(k >= 0.0 && k <= 1.0)) throw Error(std::string("shading: ") + name + " = " + std::to_string(k) + " is out of range (0 .. 1)");
  return uint32_t(std::lround(k * 256.0));
}

// (a, b, k) components of a world vector.
std::array<double, 3> permute(const glm::dvec3& w, uint32_t k_axis) {
  return {w[(k_axis + 1) % 3], w[(k_axis + 2) % 3], w[k_axis]};
}

int64_t dot3(const Normal& p, const Normal& q) {
  return int64_t(p[0]) * q[0] + int64_t(p[1]) * q[1] + int64_t(p[2]) * q[2];
}

struct Vec64 {
  int64_t c[3];
};

Vec64 cross(const Vec64& p, const Vec64& q) {
  return {{p.c[1] * q.c[2] - p.c[2] * q.c[1], p.c[2] * q.c[0] - p.c[0] * q.c[2], p.c[0] * q.c[1] - p.c[1] * q.c[0]}};
}

}  // namespace

void configure_shading(FrameConfig& cfg, const Volume& vol, const ViewBasis& basis, const RenderOptions& options) {
  if (cfg.k_axis > 2) throw Error("shading: k_axis = " + std::to_string(cfg.k_axis) + " is not an axis (set the axes first)");
  if (options.shade && options.mode != Mode::FirstHit && options.mode != Mode::Composite)
    throw Error("shading: needs a surface, mode must be firsthit or composite");
  if (options.smooth_k != 0 && options.smooth_k != 3 && options.smooth_k != 5)
    throw Error("shading: smoothing kernel " + std::to_string(options.smooth_k) + " is not 0, 3 or 5");
  if (!(options.smooth_thr >= -1.0 && options.smooth_thr <= 1.0))
    throw Error("shading: smoothing threshold cos = " + std::to_string(options.smooth_thr) + " is out of range (-1 .. 1)");
  if (options.max_jump < 1 || options.max_jump > 15)
    throw Error("shading: max jump " + std::to_string(options.max_jump) + " is out of range (1 .. 15)");
  if (!(options.shininess >= 0.0 && options.shininess <= 1e6))
    throw Error("shading: shininess " + std::to_string(options.shininess) + " is out of range (0 .. 1e6)");
  for (double s : vol.spacing)
    if (!(s > 0.0 && std::isfinite(s))) throw Error("shading: volume " + vol.name + " has a spacing that is not positive");

  cfg.shade = options.shade;
  cfg.normals = options.normals;
  cfg.smooth_k = uint32_t(options.smooth_k);
  cfg.smooth_thr = to_q14(options.smooth_thr);
  cfg.max_jump = uint32_t(options.max_jump);
  cfg.ka = to_u18(options.ka, "ka");
  cfg.kd = to_u18(options.kd, "kd");
  cfg.ks = to_u18(options.ks, "ks");

  // Per-axis scales: polygon differences to world units (spacing / max), gradients to world
  // units (min / spacing), both U1.8 so that the larger factor is 256.
  const std::array<double, 3> sp = permute(glm::dvec3(vol.spacing[0], vol.spacing[1], vol.spacing[2]), cfg.k_axis);
  const double smax = std::max({sp[0], sp[1], sp[2]}), smin = std::min({sp[0], sp[1], sp[2]});
  for (int c = 0; c < 3; ++c) {
    cfg.normal_scale[c] = uint32_t(std::clamp<long>(std::lround(256.0 * sp[c] / smax), 1, 256));
    cfg.gradient_scale[c] = uint32_t(std::clamp<long>(std::lround(256.0 * smin / sp[c]), 1, 256));
  }

  // V = n (towards the viewer), L towards the light (default: the viewer), world directions.
  glm::dvec3 light = basis.n;
  if (options.light_set) {
    const double len = glm::length(options.light);
    if (!(len > 1e-12) || !std::isfinite(len)) throw Error("shading: light direction is zero");
    light = options.light / len;
  }
  const std::array<double, 3> v = permute(basis.n, cfg.k_axis), l = permute(light, cfg.k_axis);
  for (int c = 0; c < 3; ++c) {
    cfg.view[c] = to_q14(v[c]);
    cfg.light[c] = to_q14(l[c]);
  }
  cfg.spec = make_spec_lut(options.shininess);
  cfg.rsqrt = make_rsqrt_lut();
}

Normal normalize_q14(const Normal& n, const std::array<uint32_t, kRsqrtLutSize>& rsqrt) {
  int64_t x = n[0], y = n[1], z = n[2];
  const int64_t m = std::max({x < 0 ? -x : x, y < 0 ? -y : y, z < 0 ? -z : z});
  if (m == 0) return {0, 0, 0};
  // Bring the largest magnitude into [2^11, 2^12) by one shift of all components: with
  // m in [2^t, 2^(t+1)), up by 11 - t or down by t - 11.
  const int t = 63 - __builtin_clzll(uint64_t(m));
  if (t < 11) {
    const int64_t up = int64_t(1) << (11 - t);
    x *= up;
    y *= up;
    z *= up;
  } else {
    x >>= t - 11;
    y >>= t - 11;
    z >>= t - 11;
  }
  // One more halving brings r = N.N into the table's range [2^22, 2^24).
  if (x * x + y * y + z * z >= (int64_t(1) << 24)) {
    x >>= 1;
    y >>= 1;
    z >>= 1;
  }
  const int64_t r = x * x + y * y + z * z;
  const int64_t idx = std::clamp<int64_t>((r >> 15) - 128, 0, kRsqrtLutSize - 1);
  const int64_t k = rsqrt[size_t(idx)];
  return {int32_t((x * k + (1 << 15)) >> 16), int32_t((y * k + (1 << 15)) >> 16), int32_t((z * k + (1 << 15)) >> 16)};
}

Normal Shade::gradient(const Volume& vol, int a, int b, int k) const {
  const int ax = int((cfg_.k_axis + 1) % 3), bx = int((cfg_.k_axis + 2) % 3), kx = int(cfg_.k_axis);
  std::array<int, 3> xyz{};
  xyz[ax] = a;
  xyz[bx] = b;
  xyz[kx] = k;
  const int axis[3] = {ax, bx, kx};
  Normal g;
  if (cfg_.normals == NormalMethod::Sobel) {
    // Sobel: the difference [-1 0 1] along the axis, weighted [1 2 1] x [1 2 1] across.
    int acc[3] = {0, 0, 0};
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int l = -1; l <= 1; ++l) {
          const int v = vol.at_or_zero(xyz[0] + i, xyz[1] + j, xyz[2] + l);
          const int off[3] = {i, j, l};
          for (int d = 0; d < 3; ++d) {
            const int u = off[(axis[d] + 1) % 3], t = off[(axis[d] + 2) % 3];
            acc[d] += off[axis[d]] * (2 - u * u) * (2 - t * t) * v;
          }
        }
    for (int d = 0; d < 3; ++d) g[d] = -acc[d] * int32_t(cfg_.gradient_scale[d]);
    return g;
  }
  for (int d = 0; d < 3; ++d) {
    std::array<int, 3> lo = xyz, hi = xyz;
    --lo[axis[d]];
    ++hi[axis[d]];
    const int diff = int(vol.at_or_zero(hi[0], hi[1], hi[2])) - int(vol.at_or_zero(lo[0], lo[1], lo[2]));
    g[d] = -diff * int32_t(cfg_.gradient_scale[d]);
  }
  return g;
}

Normal Shade::normal_at(const BasePlaneImage& bp, const Volume& vol, int c, int r) const {
  const int w = bp.w, h = bp.h;
  const BpPixel& p = bp.at(c, r);
  if (!p.hit()) return {0, 0, 0};
  const Normal view{cfg_.view[0], cfg_.view[1], cfg_.view[2]};

  if (cfg_.normals == NormalMethod::Gradient || cfg_.normals == NormalMethod::Sobel) {
    // Central differences (or Sobel) at the hit voxel; voxels outside the volume read 0.
    Normal g = gradient(vol, p.hit_a, p.hit_b, p.hit_k);
    // Sub-voxel: the gradients of the voxel before the hit and of the hit voxel,
    // interpolated to the crossing, back/256 of a step before the hit.
    const int back = cfg_.subvoxel ? (256 - (p.depth & 255)) & 255 : 0;
    if (back) {
      const Normal g0 = gradient(vol, p.hit_a - p.step_a, p.hit_b - p.step_b, p.hit_k + (cfg_.k_dir ? 1 : -1));
      for (int i = 0; i < 3; ++i) g[i] = g0[i] * back + g[i] * (256 - back);
    }
    return (g[0] | g[1] | g[2]) ? normalize_q14(g, cfg_.rsqrt) : view;
  }

  // Sub-voxel depths are U8.8 steps.
  const int64_t max_dt = int64_t(cfg_.max_jump) * (cfg_.subvoxel ? 256 : 1);
  // E, N, W, S: scaled hit-position differences, valid (ok) when hit and close in depth;
  // zero when not valid.
  Vec64 d[4];
  bool ok[4];
  const auto neighbour = [&](int q, int dc, int dr) {
    const int cq = c + dc, rq = r + dr;
    d[q] = {{0, 0, 0}};
    ok[q] = false;
    if (cq < 0 || rq < 0 || cq >= w || rq >= h) return;
    const BpPixel& o = bp.at(cq, rq);
    const int64_t dt = int64_t(o.depth) - int64_t(p.depth);
    if (!o.hit() || std::abs(dt) > max_dt) return;
    ok[q] = true;
    if (cfg_.subvoxel) {
      // Points on the rays (i, j) + t (m_a, m_b, +-1) at the crossings, in 1/256 voxel.
      const int64_t da = 256 * dc + ((int64_t(cfg_.slope[0]) * dt + (1 << 15)) >> 16);
      const int64_t db = 256 * dr + ((int64_t(cfg_.slope[1]) * dt + (1 << 15)) >> 16);
      const int64_t dk = cfg_.k_dir ? -dt : dt;
      d[q] = {{(da * cfg_.normal_scale[0] + 128) >> 8, (db * cfg_.normal_scale[1] + 128) >> 8,
               (dk * cfg_.normal_scale[2] + 128) >> 8}};
    } else {
      d[q] = {{(int64_t(o.hit_a) - p.hit_a) * cfg_.normal_scale[0], (int64_t(o.hit_b) - p.hit_b) * cfg_.normal_scale[1],
               (int64_t(o.hit_k) - p.hit_k) * cfg_.normal_scale[2]}};
    }
  };
  neighbour(0, 1, 0);
  neighbour(1, 0, 1);
  neighbour(2, -1, 0);
  neighbour(3, 0, -1);
  // The five polygons: four triangles around P (q, q+1), and the quad (E, N, W, S); a
  // triangle with a side that is not valid is zero, as its zero side makes it.
  const bool quad = ok[0] && ok[1] && ok[2] && ok[3];
  const Vec64 ew{{d[0].c[0] - d[2].c[0], d[0].c[1] - d[2].c[1], d[0].c[2] - d[2].c[2]}};
  const Vec64 ns{{d[1].c[0] - d[3].c[0], d[1].c[1] - d[3].c[1], d[1].c[2] - d[3].c[2]}};
  const Vec64 poly[5] = {cross(d[0], d[1]), cross(d[1], d[2]), cross(d[2], d[3]), cross(d[3], d[0]),
                         quad ? cross(ew, ns) : Vec64{{0, 0, 0}}};
  Vec64 sum{{0, 0, 0}};
  if (cfg_.normals == NormalMethod::PolygonMean) {
    // The seed's mean: each polygon's unit normal counts once (a zero polygon not at all).
    for (const Vec64& pq : poly) {
      const Normal x{int32_t(pq.c[0]), int32_t(pq.c[1]), int32_t(pq.c[2])};
      if (!(x[0] | x[1] | x[2])) continue;
      const Normal u = normalize_q14(x, cfg_.rsqrt);
      for (int i = 0; i < 3; ++i) sum.c[i] += u[i];
    }
  } else {
    for (int i = 0; i < 3; ++i) sum.c[i] = poly[0].c[i] + poly[1].c[i] + poly[2].c[i] + poly[3].c[i] + poly[4].c[i];
  }
  if (cfg_.view[2] < 0)
    for (int64_t& x : sum.c) x = -x;
  const Normal n{int32_t(sum.c[0]), int32_t(sum.c[1]), int32_t(sum.c[2])};
  return (n[0] | n[1] | n[2]) ? normalize_q14(n, cfg_.rsqrt) : view;
}

std::vector<Normal> Shade::normals(const BasePlaneImage& bp, const Volume& vol) const {
  std::vector<Normal> out(size_t(bp.w) * bp.h);
  for (int r = 0; r < bp.h; ++r)
    for (int c = 0; c < bp.w; ++c) out[size_t(r) * bp.w + c] = normal_at(bp, vol, c, r);
  return out;
}

Normal Shade::smooth_at(const BasePlaneImage& bp, const Normal* n, int c, int r) const {
  const int w = bp.w, h = bp.h, half = int(cfg_.smooth_k) / 2;
  const Normal& np = n[size_t(r) * w + c];
  if (half == 0 || !bp.at(c, r).hit()) return np;
  Normal sum{0, 0, 0};
  for (int dr = -half; dr <= half; ++dr)
    for (int dc = -half; dc <= half; ++dc) {
      const int cq = c + dc, rq = r + dr;
      if (cq < 0 || rq < 0 || cq >= w || rq >= h || !bp.at(cq, rq).hit()) continue;
      const Normal& nq = n[size_t(rq) * w + cq];
      if ((dot3(nq, np) >> 14) < cfg_.smooth_thr) continue;
      for (int i = 0; i < 3; ++i) sum[i] += nq[i];
    }
  return (sum[0] | sum[1] | sum[2]) ? normalize_q14(sum, cfg_.rsqrt) : np;
}

std::vector<Normal> Shade::smooth(const BasePlaneImage& bp, const std::vector<Normal>& n) const {
  if (!smoothing()) return n;
  std::vector<Normal> out(n.size());
  for (int r = 0; r < bp.h; ++r)
    for (int c = 0; c < bp.w; ++c) out[size_t(r) * bp.w + c] = smooth_at(bp, n.data(), c, r);
  return out;
}

uint32_t Shade::phong(uint32_t rgba, const Normal& n) const {
  const Normal l{cfg_.light[0], cfg_.light[1], cfg_.light[2]}, v{cfg_.view[0], cfg_.view[1], cfg_.view[2]};
  const int64_t ndl = dot3(n, l) >> 14, ndv = dot3(n, v) >> 14, ldv = dot3(l, v) >> 14;
  const int64_t diff = std::max<int64_t>(0, ndl);
  const int64_t rdv = ((2 * ndl * ndv) >> 14) - ldv;
  const int64_t spec = cfg_.spec[size_t(std::min<int64_t>(255, std::max<int64_t>(0, rdv) >> 6))];
  const int64_t lit = (int64_t(cfg_.ka) << 14) + int64_t(cfg_.kd) * diff;
  const int64_t hl = (int64_t(cfg_.ks) * spec + 128) >> 8;
  uint32_t out = rgba & 0xFF000000u;
  for (int ch = 0; ch < 3; ++ch) {
    const int64_t col = (rgba >> (8 * ch)) & 255;
    out |= uint32_t(std::min<int64_t>(255, ((col * lit) >> 22) + hl)) << (8 * ch);
  }
  return out;
}

void Shade::check(const BasePlaneImage& bp, const Volume& vol) const {
  if (cfg_.mode != Mode::FirstHit && cfg_.mode != Mode::Composite)
    throw Error("shade: shading needs a surface, mode must be firsthit or composite");
  if (bp.w < 0 || bp.h < 0 || bp.px.size() != size_t(bp.w) * size_t(bp.h))
    throw Error("shade: base-plane image size does not match its pixels");
  if ((cfg_.normals == NormalMethod::Gradient || cfg_.normals == NormalMethod::Sobel) && vol.data.size() != vol.size())
    throw Error("shade: volume " + vol.name + " has no data for gradient normals");
}

void Shade::run(BasePlaneImage& bp, const Volume& vol) const {
  if (!cfg_.shade) return;
  check(bp, vol);
  const std::vector<Normal> n = smooth(bp, normals(bp, vol));
  for (size_t i = 0; i < bp.px.size(); ++i)
    if (bp.px[i].hit()) bp.px[i].rgba = lit(bp.px[i].rgba, n[i]);
}

}  // namespace tvr
