// The ULX3S board's brick-contiguous volume image (tvr/board_image.h).
#include "tvr/board_image.h"

#include <cstdio>

#include "tvr/error.h"
#include "tvr/regmap.h"

namespace tvr {

BoardBrickGrid board_brick_grid(const Volume& vol, uint32_t lanes) {
  if (lanes != 1 && lanes != 2 && lanes != 4 && lanes != 8) throw Error("board image: P must be 1, 2, 4 or 8");
  const uint32_t sy = (uint32_t(vol.nx()) + lanes - 1) / lanes;
  const uint32_t words_per_brick_row = 8 / lanes;
  return BoardBrickGrid{(sy + words_per_brick_row - 1) / words_per_brick_row, (uint32_t(vol.ny()) + 7) / 8,
                        (uint32_t(vol.nz()) + 7) / 8};
}

uint32_t board_byte_address(const BoardBrickGrid& g, uint32_t lanes, int x, int y, int z) {
  (void)lanes;  // bricks of 8 voxels along x hold 8 / P words of every bank: the order is P-free
  const uint32_t brick = uint32_t(x / 8) + g.nbx * (uint32_t(y / 8) + g.nby * uint32_t(z / 8));
  return brick * 512u + uint32_t(x % 8) + 8u * uint32_t(y % 8) + 64u * uint32_t(z % 8);
}

std::vector<uint8_t> board_image(const Volume& vol, uint32_t lanes) {
  const BoardBrickGrid g = board_brick_grid(vol, lanes);
  std::vector<uint8_t> img(size_t(g.bricks()) * 512u, 0);
  for (int z = 0; z < vol.nz(); ++z)
    for (int y = 0; y < vol.ny(); ++y)
      for (int x = 0; x < vol.nx(); ++x) img[board_byte_address(g, lanes, x, y, z)] = vol.at(x, y, z);
  return img;
}

std::string register_file_text(const std::vector<FrameConfig>& frames) {
  std::string s = "# tvr register writes: ADDR DATA (hex), in order; each frame ends with CTRL START\n";
  char line[96];
  for (size_t n = 0; n < frames.size(); ++n) {
    std::snprintf(line, sizeof line, "# frame %zu\n", n);
    s += line;
    for (const RegWrite& w : register_writes(frames[n])) {
      std::snprintf(line, sizeof line, "0x%03x 0x%08x  # %s\n", w.addr, w.data, register_name(w.addr).c_str());
      s += line;
    }
    std::snprintf(line, sizeof line, "0x%03x 0x%08x  # CTRL START\n", reg::kCtrl, reg::kCtrlStart);
    s += line;
  }
  return s;
}

}  // namespace tvr
