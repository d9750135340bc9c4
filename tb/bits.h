// Bit-field access to Verilated ports of any width (CData .. QData, VlWide<N>), so the same
// testbench code serves every build of tvr_top (P = 1, 4, ...).
#pragma once
#include <cstdint>

#include <verilated.h>

namespace tvr_tb {

template <class T>
inline uint64_t get_bits(const T& sig, int lo, int width) {
  const uint64_t v = uint64_t(sig) >> lo;
  return width >= 64 ? v : (v & ((uint64_t(1) << width) - 1));
}
template <std::size_t N>
inline uint64_t get_bits(const VlWide<N>& sig, int lo, int width) {
  uint64_t v = 0;
  for (int i = 0; i < width; ++i) {
    const int b = lo + i;
    v |= uint64_t((sig[b / 32] >> (b % 32)) & 1u) << i;
  }
  return v;
}

template <class T>
inline void set_bits(T& sig, int lo, int width, uint64_t value) {
  const uint64_t mask = (width >= 64 ? ~uint64_t(0) : ((uint64_t(1) << width) - 1)) << lo;
  sig = T((uint64_t(sig) & ~mask) | ((value << lo) & mask));
}
template <std::size_t N>
inline void set_bits(VlWide<N>& sig, int lo, int width, uint64_t value) {
  for (int i = 0; i < width; ++i) {
    const int b = lo + i;
    const uint32_t m = 1u << (b % 32);
    sig[b / 32] = ((value >> i) & 1u) ? (sig[b / 32] | m) : (sig[b / 32] & ~m);
  }
}

}  // namespace tvr_tb
