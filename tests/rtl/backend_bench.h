// Helpers for the back-end unit benches (tvr_shade, tvr_warp, tvr_slice): FrameConfig ->
// tvr_pkg::cfg_t bits, base-plane pixel packing, a banked memory model with random latency,
// and random test data. Twin of rtl/tvr_pkg.sv (cfg_t, bp_pixel_t field order).
#pragma once
#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

#include <verilated.h>

#include "tvr/base_plane.h"
#include "tvr/frame_config.h"
#include "tvr/ray_dispatch.h"
#include "tvr/volume.h"

namespace tvr_bench {

// Writes `width` bits of `value` at bit `lsb` of a Verilator wide word array.
inline void put_bits(uint32_t* words, int lsb, int width, uint64_t value) {
  for (int i = 0; i < width; ++i) {
    const int bit = lsb + i;
    const uint32_t m = 1u << (bit % 32);
    if ((value >> i) & 1) words[bit / 32] |= m; else words[bit / 32] &= ~m;
  }
}
inline uint64_t get_bits(const uint32_t* words, int lsb, int width) {
  uint64_t v = 0;
  for (int i = 0; i < width; ++i) v |= uint64_t((words[(lsb + i) / 32] >> ((lsb + i) % 32)) & 1) << i;
  return v;
}

// cfg_t fields, MSB first, as (width, value).
inline std::vector<std::pair<int, uint64_t>> cfg_fields(const tvr::FrameConfig& c) {
  auto s = [](int64_t v) { return uint64_t(v); };
  return {
      {1, c.op == tvr::Op::Slice},
      {8, c.dims[0] - 1u}, {8, c.dims[1] - 1u}, {8, c.dims[2] - 1u},
      {17, c.stride_y}, {25, c.stride_z},
      {2, c.k_axis}, {1, c.k_dir},
      {18, c.line_a.num}, {18, c.line_a.den}, {18, c.line_a.init}, {1, c.line_a.neg},
      {18, c.line_b.num}, {18, c.line_b.den}, {18, c.line_b.init}, {1, c.line_b.neg},
      {16, s(c.i0)}, {16, s(c.j0)}, {16, c.bp_w}, {16, c.bp_h},
      {3, uint64_t(c.mode)},
      {1, c.leap}, {1, c.shade},
      {1, c.normals == tvr::NormalMethod::Gradient || c.normals == tvr::NormalMethod::Sobel},
      {1, c.normals == tvr::NormalMethod::PolygonMean}, {1, c.normals == tvr::NormalMethod::Sobel},
      {1, c.bilinear}, {1, c.trilinear},
      {4, c.smooth_k}, {4, c.max_jump}, {8, c.threshold}, {17, c.opacity_limit}, {16, s(c.smooth_thr)},
      {9, c.normal_scale[0]}, {9, c.normal_scale[1]}, {9, c.normal_scale[2]},
      {9, c.gradient_scale[0]}, {9, c.gradient_scale[1]}, {9, c.gradient_scale[2]},
      {16, s(c.light[0])}, {16, s(c.light[1])}, {16, s(c.light[2])},
      {16, s(c.view[0])}, {16, s(c.view[1])}, {16, s(c.view[2])},
      {9, c.ka}, {9, c.kd}, {9, c.ks},
      {32, s(c.warp_m[0])}, {32, s(c.warp_m[1])}, {32, s(c.warp_m[2])}, {32, s(c.warp_m[3])},
      {32, s(c.warp_t[0])}, {32, s(c.warp_t[1])},
      {16, c.out_w}, {16, c.out_h},
      {32, s(c.slice_o[0])}, {32, s(c.slice_o[1])}, {32, s(c.slice_o[2])},
      {32, s(c.slice_s[0])}, {32, s(c.slice_s[1])}, {32, s(c.slice_s[2])},
      {32, s(c.slice_t[0])}, {32, s(c.slice_t[1])}, {32, s(c.slice_t[2])},
  };
}
inline int cfg_width() {
  int w = 0;
  for (auto& f : cfg_fields(tvr::FrameConfig{})) w += f.first;
  return w;
}
// Fills a VlWide cfg_t port.
template <typename Wide>
void pack_cfg(Wide& port, const tvr::FrameConfig& c) {
  auto fields = cfg_fields(c);
  int bit = cfg_width();
  for (auto& f : fields) {
    bit -= f.first;
    put_bits(port.data(), bit, f.first, f.second);
  }
}

// bp_pixel_t: {rgba32, depth16, hit_a9, hit_b9, hit_k9} (75 bits).
template <typename Wide>
void pack_pixel(Wide& port, const tvr::BpPixel& p) {
  put_bits(port.data(), 0, 9, p.hit_k);
  put_bits(port.data(), 9, 9, p.hit_b);
  put_bits(port.data(), 18, 9, p.hit_a);
  put_bits(port.data(), 27, 16, p.depth);
  put_bits(port.data(), 43, 32, p.rgba);
}
template <typename Wide>
tvr::BpPixel unpack_pixel(const Wide& port) {
  tvr::BpPixel p;
  p.hit_k = uint16_t(get_bits(port.data(), 0, 9));
  p.hit_b = uint16_t(get_bits(port.data(), 9, 9));
  p.hit_a = uint16_t(get_bits(port.data(), 18, 9));
  p.depth = uint16_t(get_bits(port.data(), 27, 16));
  p.rgba = uint32_t(get_bits(port.data(), 43, 32));
  return p;
}

// The base-plane pixel stream between compositor, shading and warp goes row by row in the
// dispatch's order (tvr::bp_stream_row: bottom-up when M11 < 0). stream_order takes a
// row-major image (bp_w x bp_h pixels) to that order, image_order a stream back.
template <typename Px>
std::vector<Px> stream_order(const tvr::FrameConfig& cfg, const std::vector<Px>& px) {
  std::vector<Px> out;
  out.reserve(px.size());
  for (uint32_t n = 0; n < cfg.bp_h; ++n) {
    const size_t r = tvr::bp_stream_row(cfg, n);
    for (uint32_t c = 0; c < cfg.bp_w && r * cfg.bp_w + c < px.size(); ++c) out.push_back(px[r * cfg.bp_w + c]);
  }
  return out;
}
template <typename Px>
std::vector<Px> image_order(const tvr::FrameConfig& cfg, const std::vector<Px>& px) {
  return stream_order(cfg, px);   // reversing the rows twice gives them back
}

// Asynchronous active-low reset with a real falling edge, then two clocks.
template <typename Dut, typename Tick>
void reset(Dut& dut, Tick tick) {
  dut.clk_i = 0;
  dut.rst_ni = 1;
  dut.eval();
  dut.rst_ni = 0;
  dut.eval();
  tick();
  tick();
  dut.rst_ni = 1;
  dut.eval();
}

// P-bank volume memory (ref/README.md section 6): bank (x+y+z) mod P, address
// (x >> log2 P) + SY*y + SZ*z; random ready and latency, responses in order per bank.
class BankedMemory {
 public:
  BankedMemory(const tvr::Volume& vol, int lanes, int max_latency, double stall, uint32_t seed)
      : lanes_(lanes), max_latency_(max_latency), stall_(stall), rng_(seed), banks_(lanes), q_(lanes) {
    int lg = 0;
    while ((1 << lg) < lanes) ++lg;
    const size_t sy = (vol.nx() + lanes - 1) / lanes, sz = sy * vol.ny();
    for (auto& b : banks_) b.assign(sz * vol.nz(), 0);
    for (int z = 0; z < vol.nz(); ++z)
      for (int y = 0; y < vol.ny(); ++y)
        for (int x = 0; x < vol.nx(); ++x)
          banks_[(x + y + z) % lanes][(x >> lg) + sy * y + sz * z] = vol.at(x, y, z);
  }
  // Before the clock edge: which banks are ready this cycle.
  uint32_t ready_mask() {
    ready_ = 0;
    for (int b = 0; b < lanes_; ++b)
      if (std::uniform_real_distribution<double>(0, 1)(rng_) >= stall_) ready_ |= 1u << b;
    return ready_;
  }
  // At the clock edge: take the requests that fired; return this cycle's responses.
  void request(uint32_t valid, const uint32_t* addr_words, int addr_w, uint64_t now) {
    for (int b = 0; b < lanes_; ++b) {
      if (!((valid & ready_) >> b & 1)) continue;
      const uint64_t a = get_bits(addr_words, b * addr_w, addr_w);
      const uint64_t lat = 1 + (max_latency_ ? rng_() % max_latency_ : 0);
      const uint64_t due = std::max(now + lat, q_[b].empty() ? 0 : q_[b].back().first);
      q_[b].push_back({due, a < banks_[b].size() ? banks_[b][a] : 0xEE});
      ++requests;
    }
  }
  // Responses due at cycle `now`: valid mask and data bytes.
  uint32_t respond(uint64_t now, uint64_t& data) {
    uint32_t v = 0;
    data = 0;
    for (int b = 0; b < lanes_; ++b)
      if (!q_[b].empty() && q_[b].front().first <= now) {
        v |= 1u << b;
        data |= uint64_t(q_[b].front().second) << (8 * b);
        q_[b].pop_front();
      }
    return v;
  }
  uint64_t requests = 0;

 private:
  int lanes_, max_latency_;
  double stall_;
  std::mt19937 rng_;
  std::vector<std::vector<uint8_t>> banks_;
  std::vector<std::deque<std::pair<uint64_t, uint8_t>>> q_;
  uint32_t ready_ = 0;
};

inline tvr::Volume random_volume(std::mt19937& rng, int nx, int ny, int nz) {
  tvr::Volume v;
  v.dims = {nx, ny, nz};
  v.data.resize(v.size());
  for (auto& d : v.data) d = uint8_t(rng());
  v.name = "random";
  return v;
}

}  // namespace tvr_bench
