// tvr::AddrUnit: axis permutation (a, b, k) -> (x, y, z) and the skewed P-bank memory layout
// (ref/README.md section 6): bank = (x + y + z) mod P, word = (x >> log2 P) + SY*y + SZ*z.
// memory_image() gives the P bank arrays the testbench loads. Twin of tvr_addr_unit.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "tvr/frame_config.h"
#include "tvr/volume.h"

namespace tvr {

struct BankAddr {
  uint32_t bank = 0;
  uint32_t word = 0;
};

using BankImage = std::vector<std::vector<uint8_t>>;  // [bank][word]

class AddrUnit {
 public:
  explicit AddrUnit(const FrameConfig& cfg);

  // Voxel (x, y, z) of the frame coordinates (a, b, k).
  std::array<uint32_t, 3> to_xyz(uint32_t a, uint32_t b, uint32_t k) const {
    std::array<uint32_t, 3> p{};
    p[a_axis_] = a;
    p[b_axis_] = b;
    p[k_axis_] = k;
    return p;
  }
  BankAddr address(uint32_t x, uint32_t y, uint32_t z) const {
    return {(x + y + z) & (lanes_ - 1), (x >> lanes_log2_) + sy_ * y + sz_ * z};
  }
  BankAddr address_abk(uint32_t a, uint32_t b, uint32_t k) const {
    const auto p = to_xyz(a, b, k);
    return address(p[0], p[1], p[2]);
  }
  // Words per bank: SZ * nz.
  uint32_t bank_words() const { return sz_ * nz_; }

  // The volume laid out in P banks (unused words 0).
  BankImage memory_image(const Volume& vol) const;

 private:
  uint32_t k_axis_, a_axis_, b_axis_;
  uint32_t lanes_, lanes_log2_;
  uint32_t sy_, sz_, nz_;
};

}  // namespace tvr
