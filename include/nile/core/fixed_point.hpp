// Fixed-point fractions to float: the one conversion every value a user sees goes through.
// DESIGN §5: keep the top 24 bits, round toward zero.
//
// Why this conversion (alternatives considered):
//  - float(v) * 2^-32 rounds to nearest: values within 2^-25 of 1 become 1.0f, and a value just
//    below a cell boundary can round up into the next cell.
//  - min(float(v) * 2^-32, 1 - ulp) (pbrt) fixes 1.0 but still moves values across cell
//    boundaries finer than 2^-24.
//  - float(v >> 8) * 2^-24 is exact: the 24-bit integer is representable, the scale is a power of
//    two. The result is floor(v / 2^8) / 2^24, so it never exceeds (2^24 - 1) / 2^24 < 1, is
//    monotone, and lies in the same dyadic cell as v at every level down to 2^-24. The cost is a
//    bias of at most 2^-24 toward zero, below float resolution near 1 anyway.
#pragma once

#include <cstdint>

namespace nile {

/// Number of fraction bits a float value keeps.
inline constexpr int float_fraction_bits = 24;

constexpr float to_unit_float(std::uint32_t fraction) noexcept {
    return static_cast<float>(fraction >> (32 - float_fraction_bits)) * 0x1p-24f;
}

/// The largest float to_unit_float can return: 1 - 2^-24.
inline constexpr float max_unit_float = 0x1.fffffep-1f;

} // namespace nile
