// The frame configuration: every value the core is programmed with for one frame.
// Built on the host (tvr::make_frame_config, view.h) and consumed unchanged by the reference
// renderer and by the testbench, which writes it to the RTL through regmap.h.
// Widths and meanings: ref/README.md, "Fixed-point specification".
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace tvr {

enum class Mode : uint8_t { FirstHit = 0, Average = 1, Mip = 2, MinIp = 3, Composite = 4 };
// PolygonSum: the five cross products summed (the RTL's); PolygonMean: the seed's mean of the
// five unit polygon normals; Gradient: central differences; Sobel: the 3x3x3 Sobel operator.
enum class NormalMethod : uint8_t { PolygonSum = 0, Gradient = 1, PolygonMean = 2, Sobel = 3 };
enum class Op : uint8_t { Render = 0, Slice = 1 };

// One axis of the ray template as a digital line (ref/README.md section 2).
struct LineParams {
  uint32_t num = 0;   // 0 <= num <= den
  uint32_t den = 1;   // 1 .. 2^18-1
  uint32_t init = 0;  // 0 <= init < den
  bool neg = false;   // offsets decrease
};

constexpr int kRsqrtLutSize = 384;
constexpr int kTfLutSize = 256;
constexpr int kSpecLutSize = 256;

struct FrameConfig {
  Op op = Op::Render;

  // Volume (also fixed by the loaded memory image).
  std::array<uint32_t, 3> dims{1, 1, 1};  // nx, ny, nz: 1..256
  uint32_t lanes = 1;                     // P the layout below is for: 1, 2, 4, 8
  uint32_t stride_y = 1;                  // SY = ceil(nx / P)
  uint32_t stride_z = 1;                  // SZ = SY * ny

  // Axes: (a, b, k) = ((k+1)%3, (k+2)%3, k); k_dir = 1: k = Nk-1-s.
  uint32_t k_axis = 2;
  bool k_dir = false;
  LineParams line_a, line_b;

  // Base plane (rays i0 .. i0+Wb-1, j0 .. j0+Hb-1).
  int32_t i0 = 0, j0 = 0;
  uint32_t bp_w = 1, bp_h = 1;

  // Ray operator.
  Mode mode = Mode::FirstHit;
  bool leap = true;
  uint32_t threshold = 1;          // firsthit: v >= threshold hits (0..255)
  uint32_t opacity_limit = 65536;  // composite: U1.16, 65536 = no early termination
  // firsthit: the threshold crossing between the sample before the hit and the hit, depth
  // U8.8 steps (section 7); the ray's slopes d_a/|d_k|, d_b/|d_k| for the hit positions, Q1.16.
  bool subvoxel = false;
  std::array<int32_t, 2> slope{0, 0};

  // Shading (firsthit, composite).
  bool shade = false;
  NormalMethod normals = NormalMethod::PolygonSum;
  bool white_material = false;  // firsthit: Phong on rgb 255 instead of the hit value
  uint32_t smooth_k = 0;      // 0 off, 3 or 5
  int32_t smooth_thr = 0;     // Q1.14 dot-product threshold
  uint32_t max_jump = 4;      // 1..15: neighbour depth difference that still counts
  std::array<uint32_t, 3> normal_scale{256, 256, 256};    // sc_a, sc_b, sc_k, U1.8 (polygon)
  std::array<uint32_t, 3> gradient_scale{256, 256, 256};  // sc'_a, sc'_b, sc'_k, U1.8
  std::array<int32_t, 3> light{0, 0, 16384};  // L, unit Q1.14, (a, b, k) frame
  std::array<int32_t, 3> view{0, 0, 16384};   // V, unit Q1.14, (a, b, k) frame
  uint32_t ka = 51, kd = 205, ks = 77;        // U1.8, 0..256

  // Warp: base plane -> viewport (Q15.16), and the output size.
  std::array<int32_t, 4> warp_m{65536, 0, 0, 65536};  // M00, M01, M10, M11
  std::array<int32_t, 2> warp_t{0, 0};                // T0, T1
  bool bilinear = false;
  uint32_t out_w = 1, out_h = 1;  // viewport, 1..1024

  // Slice: p = O + x*S + y*T in index space (Q15.16), per volume axis x, y, z.
  std::array<int32_t, 3> slice_o{0, 0, 0}, slice_s{65536, 0, 0}, slice_t{0, 65536, 0};
  bool trilinear = false;

  // Look-up tables.
  std::array<uint32_t, kTfLutSize> tf{};      // RGBA8, r in bits 7:0 .. alpha in 31:24
  std::array<uint32_t, kSpecLutSize> spec{};  // 8-bit
  std::array<uint32_t, kRsqrtLutSize> rsqrt{};  // 20-bit

  // Empty string when every field is in range, else a message naming the first bad field.
  std::string validate() const;
};

// The constant rsqrt table of the normaliser (ref/README.md section 8).
std::array<uint32_t, kRsqrtLutSize> make_rsqrt_lut();
// spec_lut[x] = round(255 * (x/255)^shininess).
std::array<uint32_t, kSpecLutSize> make_spec_lut(double shininess);

}  // namespace tvr
