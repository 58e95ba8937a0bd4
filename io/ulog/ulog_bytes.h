// Little-endian loads of the fixed-size numbers a PX4 ULog file is made of.
//
// ULog stores every number little-endian and does not align fields, so each value is assembled
// byte by byte from its first byte, whatever the host's byte order or alignment. No frames or
// units here: the callers name them.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace boresight::ulog {

// Unsigned integer of the same size as T (T is an arithmetic type of 1, 2, 4 or 8 bytes).
template <typename T>
using UnsignedOfSize = std::conditional_t<
    sizeof(T) == 1, std::uint8_t,
    std::conditional_t<sizeof(T) == 2, std::uint16_t,
                       std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

// The value of type T stored little-endian at bytes[0 .. sizeof(T)). The caller has checked that
// these bytes exist.
template <typename T>
T LoadLittleEndian(const std::uint8_t* bytes) {
  static_assert(std::is_arithmetic_v<T> && sizeof(T) <= 8, "arithmetic types of up to 8 bytes");
  using Unsigned = UnsignedOfSize<T>;
  Unsigned bits = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    bits = static_cast<Unsigned>(bits | (static_cast<Unsigned>(bytes[i]) << (8 * i)));
  }
  if constexpr (std::is_same_v<T, bool>) {
    return bits != 0;
  } else {
    return std::bit_cast<T>(bits);
  }
}

}  // namespace boresight::ulog
