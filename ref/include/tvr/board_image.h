// The ULX3S board's volume memory image (rtl/board/README.md, "Volume in SDRAM"): the volume
// cut into bricks of 8^3 voxels, each brick 512 contiguous bytes (x fastest inside), bricks
// numbered x fastest over the grid the board's tvr_vol_geometry derives from the core's
// registers: nbx = ceil(SY / (8 / P)) with SY = ceil(nx / P), nby = ceil(ny / 8),
// nbz = ceil(nz / 8). Voxels past the volume's edge are 0. Byte address = brick * 512 + voxel.
// Twins: rtl/board/tvr_vol_geometry.sv and tvr_vol_addr_map.sv (which invert the core's
// word address into this order).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tvr/frame_config.h"
#include "tvr/volume.h"

namespace tvr {

struct BoardBrickGrid {
  uint32_t nbx = 0, nby = 0, nbz = 0;
  uint32_t bricks() const { return nbx * nby * nbz; }
};

BoardBrickGrid board_brick_grid(const Volume& vol, uint32_t lanes);
// The byte address of voxel (x, y, z) in the image.
uint32_t board_byte_address(const BoardBrickGrid& g, uint32_t lanes, int x, int y, int z);
std::vector<uint8_t> board_image(const Volume& vol, uint32_t lanes);
// The register writes of frames as text (lines "0xADDR 0xDATA  # NAME"), each frame ending
// with CTRL START: what scripts/tvr_host.py streams to the board.
std::string register_file_text(const std::vector<FrameConfig>& frames);

}  // namespace tvr
