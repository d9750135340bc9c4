// Transfer functions (--tf): 256 RGBA8 entries (r in bits 7:0 .. alpha in 31:24), the table
// the compositor reads. Text format, one control point per line:
//     value r g b a        # 0..255 each, values strictly increasing
// '#' starts a comment, blank lines are ignored; entries between two control points are
// linearly interpolated (rounded), entries before the first / after the last repeat it.
// Presets: "gray", "ct-bone", "mri" (example files: ref/tf/*.tf).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tvr {

using TransferFunction = std::array<uint32_t, 256>;

// Parses the text format; `name` (a file name) is used in error messages.
TransferFunction parse_tf(const std::string& text, const std::string& name);
// A regular file of at most kMaxTfFileBytes (a FIFO, a device or a larger file is an error,
// found before anything is read).
constexpr size_t kMaxTfFileBytes = 1 << 20;
TransferFunction load_tf(const std::string& path);
bool is_tf_preset(const std::string& name);
TransferFunction tf_preset(const std::string& name);
std::vector<std::string> tf_preset_names();
// A preset name or else a file.
TransferFunction resolve_tf(const std::string& preset_or_file);
// The transfer function of a render without --tf: the "gray" preset.
TransferFunction default_tf();
// Opacity corrected for a step of `step` unit lengths (ref/README.md section 7):
// alpha' = round(255 * (1 - (1 - alpha/255)^step)), colours unchanged. step >= 1 keeps every
// alpha > 0 above 0, so the leaping table's empty ranges stay the same.
TransferFunction correct_opacity(const TransferFunction& tf, double step);

}  // namespace tvr
