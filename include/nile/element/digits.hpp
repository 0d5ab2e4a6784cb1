// Reading V as a stream of digits (DESIGN §2): base 2 for 1D elements, base 4 for 2D ones, where
// base-4 digit k is bits (31 - 2k, 30 - 2k) of V and its first (higher) bit is the x bit. A 2D
// element's digit string is therefore an interleaved point: x on the odd bit positions of the
// word, y on the even ones.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/element/value.hpp"

#include <cstdint>

namespace nile {

/// Splits an interleaved 2D digit string into its x and y halves, 16 digits each, as fractions.
constexpr fixed2 deinterleave(std::uint32_t digits) noexcept {
    const std::uint32_t halves = outer_unshuffle(digits); // x (odd bits) on top, y below
    return {halves & 0xffff0000u, halves << 16};
}

/// The inverse of deinterleave on the 16 leading bits of each axis.
constexpr std::uint32_t interleave(fixed2 p) noexcept {
    return outer_shuffle((p.x & 0xffff0000u) | (p.y >> 16));
}

/// A cell's `bits` leading bits per axis with a finer sample's bits below them: how the hosts put
/// their jitter provider's sample inside the cell they chose (0 <= bits <= 31).
constexpr fixed2 with_bits_below(fixed2 cell, fixed2 fine, int bits) noexcept {
    const std::uint32_t below = ~0u >> bits;
    return {cell.x | (fine.x & below), cell.y | (fine.y & below)};
}

/// The first `bits` binary digits of V (0 <= bits <= 32), as a fraction (the rest cleared).
constexpr std::uint32_t leading_bits(std::uint32_t v, int bits) noexcept {
    return bits == 0 ? 0u : v & (~0u << (32 - bits)); // a shift by 32 would be undefined
}

} // namespace nile
