// tvr::AddrUnit: permutation and skewed P-bank layout (ref/README.md section 6).
// Twin of tvr_addr_unit.
#include "tvr/addr_unit.h"

#include "tvr/error.h"

namespace tvr {

AddrUnit::AddrUnit(const FrameConfig& cfg)
    : k_axis_(cfg.k_axis % 3),
      a_axis_((cfg.k_axis + 1) % 3),
      b_axis_((cfg.k_axis + 2) % 3),
      lanes_(cfg.lanes),
      lanes_log2_(cfg.lanes == 8 ? 3 : cfg.lanes == 4 ? 2 : cfg.lanes == 2 ? 1 : 0),
      sy_(cfg.stride_y),
      sz_(cfg.stride_z),
      nz_(cfg.dims[2]) {}

BankImage AddrUnit::memory_image(const Volume& vol) const {
  if (vol.size() == 0 || vol.data.size() != vol.size()) throw Error("memory image: volume '" + vol.name + "' is empty or inconsistent");
  BankImage banks(lanes_, std::vector<uint8_t>(bank_words(), 0));
  for (int z = 0; z < vol.nz(); ++z)
    for (int y = 0; y < vol.ny(); ++y)
      for (int x = 0; x < vol.nx(); ++x) {
        const BankAddr ba = address(uint32_t(x), uint32_t(y), uint32_t(z));
        if (ba.word >= bank_words()) throw Error("memory image: volume '" + vol.name + "' does not match the frame's dims and strides");
        banks[ba.bank][ba.word] = vol.at(x, y, z);
      }
  return banks;
}

}  // namespace tvr
