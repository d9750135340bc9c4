// Bit-field access to Verilator port values of any width (CData .. VlWide), for the board
// benches (test_axi_read_master.cpp, test_uart_bridge.cpp).
#pragma once
#include <cstdint>
#include <verilated.h>

namespace board_sig {

template <class T>
inline void set_bits(T& sig, int lsb, int width, uint64_t value) {
  const uint64_t mask = (width >= 64) ? ~0ull : ((1ull << width) - 1);
  sig = T((uint64_t(sig) & ~(mask << lsb)) | ((value & mask) << lsb));
}
template <std::size_t N>
inline void set_bits(VlWide<N>& sig, int lsb, int width, uint64_t value) {
  for (int i = 0; i < width; ++i) {
    const int b = lsb + i;
    const uint32_t bit = 1u << (b % 32);
    if ((value >> i) & 1) sig[b / 32] |= bit; else sig[b / 32] &= ~bit;
  }
}
template <class T>
inline uint64_t get_bits(const T& sig, int lsb, int width) {
  const uint64_t mask = (width >= 64) ? ~0ull : ((1ull << width) - 1);
  return (uint64_t(sig) >> lsb) & mask;
}
template <std::size_t N>
inline uint64_t get_bits(const VlWide<N>& sig, int lsb, int width) {
  uint64_t v = 0;
  for (int i = 0; i < width; ++i) {
    const int b = lsb + i;
    v |= uint64_t((sig[b / 32] >> (b % 32)) & 1u) << i;
  }
  return v;
}

}  // namespace board_sig
