// tvr::Volume: an 8-bit voxel grid with its spacing, and the readers that make one.
// Voxel (x, y, z) is data[x + nx*(y + ny*z)]; its centre is at world (x*sx, y*sy, z*sz).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tvr {

constexpr int kMaxDim = 256;  // per axis, what the core addresses

// How a file's index axes were turned onto the canonical frame on load (ref/README.md,
// "Orientation"): volume axis w (x, y, z = towards the patient's Right, Anterior, Superior,
// RAS+) is the file's index axis file_axis[w], reversed when flip[w].
struct AxisMap {
  std::array<int, 3> file_axis{0, 1, 2};
  std::array<bool, 3> flip{false, false, false};
  double obliquity_deg = 0;  // the largest angle between a file axis and the RAS+ axis it became
};

// The AxisMap of a file whose index axis c points along directions[c] (RAS+ world, any
// length): each file axis goes to the RAS+ axis nearest it (the largest |component| first,
// each RAS+ axis taken once), reversed when that component is negative. Throws tvr::Error
// "FILE: ..." for a zero, non-finite or degenerate (coplanar) set of directions.
AxisMap ras_axis_map(const std::array<std::array<double, 3>, 3>& directions, const std::string& file);

// A one-line account of a map, e.g. "RAS+ = file (-i, +k, +j), oblique 0.0 deg".
std::string describe(const AxisMap& map);

struct Volume {
  std::array<int, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1.0, 1.0, 1.0};
  std::vector<uint8_t> data;
  std::string name;  // file name or phantom spec, for messages
  std::optional<AxisMap> axis_map;  // set when the file gave an orientation (then x, y, z are RAS+)

  int nx() const { return dims[0]; }
  int ny() const { return dims[1]; }
  int nz() const { return dims[2]; }
  size_t size() const { return size_t(dims[0]) * dims[1] * dims[2]; }
  uint8_t at(int x, int y, int z) const { return data[size_t(x) + size_t(dims[0]) * (size_t(y) + size_t(dims[1]) * z)]; }
  // 0 outside the volume.
  uint8_t at_or_zero(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) return 0;
    return at(x, y, z);
  }
};

// Sample types of the files (NRRD uchar/signed char/ushort/short, MET_UCHAR/MET_CHAR/..., raw
// --type); Real: values already decoded and scaled (NIfTI, DICOM in Hounsfield units).
enum class SampleType { UInt8, UInt16, Int16, Int8, Real };

// How to read a volume; the fields a format's header gives are taken from the header.
struct VolumeOptions {
  std::optional<std::array<int, 3>> dims;        // --dims XxYxZ (raw)
  std::optional<SampleType> type;                // --type (raw)
  std::optional<std::array<double, 3>> spacing;  // --spacing sx,sy,sz (overrides the header)
  std::optional<std::array<double, 2>> window_level;  // --window-level W,L (16-bit data)
  std::optional<std::string> preset;             // --window-level preset name, e.g. ct-bone
  bool big_endian = false;                       // raw 16-bit byte order (--endian big)
  bool phantom = false;                          // `source` names a phantom, not a file
  int downsample = 1;                            // --downsample N: N x N x N blocks averaged
};

// Loads `source`: a file (raw with options or NAME.XxYxZ naming, .nrrd/.nhdr, .mhd/.mha, .den,
// NIfTI-1 .nii/.nii.gz/.hdr/.img), a DICOM series (a directory, or one file of the series), or a phantom "shepp-logan|sphere|box|torus|slab[:SIZE]" when `phantom` is true.
// Throws tvr::Error naming the file and the problem. Dims above kMaxDim are an error.
// Samples other than uint8 are mapped to 8 bits by window_level_map() with the window given
// (window_level W,L, or a preset: ct-bone 2000,500; ct-soft 400,40; ct-lung 1500,-600;
// mr or auto: auto_window_level()); with none given, auto_window_level(). uint8 samples are kept
// as they are unless a window is given. A file with an orientation (NIfTI qform/sform, NRRD
// space directions in an anatomical space, MetaImage TransformMatrix, DICOM) is then turned
// onto RAS+ (ras_axis_map); files without one keep their index axes. Then downsample(options.downsample). Formats and errors: ref/README.md, "Volume input".
Volume load_volume(const std::string& source, const VolumeOptions& options);

// Every n x n x n block of v (the last ones partial) averaged into one voxel: dims
// ceil(d / n), value (sum + count/2) / count, spacing * n. n = 1 returns v. For builds with
// small volume memories (the iCE40 board: dims up to 32). Throws tvr::Error for n < 1.
Volume downsample(const Volume& v, int n);

// The built-in phantoms (phantom.cpp): "shepp-logan", "sphere", "box", "torus", "slab",
// optionally ":SIZE" (default 64); throws tvr::Error on an unknown name or size.
Volume make_phantom(const std::string& spec);

// 16-bit -> 8-bit: out = clamp(floor((v - (L - W/2)) * 255 / W + 1/2), 0, 255);
// W <= 0 gives a step: v >= L -> 255, else 0.
uint8_t window_level_map(double value, double window, double level);

// The automatic window {W, L} of a set of samples: with s the samples sorted ascending and n
// their count, lo = s[(n-1)/100], hi = s[(n-1)*99/100] (integer division: the 1st and 99th
// percentiles), W = max(hi - lo, 1), L = (lo + hi) / 2; so lo maps to 0 and hi to 255.
std::array<double, 2> auto_window_level(const std::vector<int32_t>& samples);
// The same for real values (NaN samples are left out; W = hi - lo, or 1 when that is 0).
std::array<double, 2> auto_window_level(const std::vector<float>& samples);

}  // namespace tvr
