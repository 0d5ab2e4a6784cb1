// Reading V as a stream of digits (DESIGN §2): base 2 for 1D elements, base 4 for 2D ones, where
// base-4 digit k is bits (31 - 2k, 30 - 2k) of V and its first (higher) bit is the x bit. A 2D
// element's digit string is therefore an interleaved point: x on the odd bit positions of the
// word, y on the even ones.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/device.hpp"
#include "nile/element/value.hpp"

#include <array>
#include <cstdint>

namespace nile {

namespace detail {

/// The split of one byte of a digit string (four digits) into axes, by table: entry b holds the
/// x bits of b's digits, first digit first, in bits 31..28 and their y bits in bits 15..12. A
/// byte of a bit-reversed string holds digit k's x bit at bit 2k and its y bit at 2k + 1; a byte
/// of a plain one holds them at 7 − 2k and 6 − 2k.
constexpr std::array<std::uint32_t, 256> digit_byte_split_table(bool reversed) noexcept {
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t b = 0; b < 256; ++b) {
        for (int k = 0; k < 4; ++k) {
            const int x_bit = reversed ? 2 * k : 7 - 2 * k, y_bit = reversed ? 2 * k + 1 : 6 - 2 * k;
            table[b] |= ((b >> x_bit) & 1u) << (31 - k) | ((b >> y_bit) & 1u) << (15 - k);
        }
    }
    return table;
}

inline constexpr std::array<std::uint32_t, 256> plain_digit_bytes = digit_byte_split_table(false);
inline constexpr std::array<std::uint32_t, 256> reversed_digit_bytes = digit_byte_split_table(true);
NILE_DEVICE_TABLE(plain_digit_bytes)
NILE_DEVICE_TABLE(reversed_digit_bytes)

/// The x and y halves of a digit string from its four bytes, first digits' byte first: each
/// byte's four digits land four bits below the previous byte's.
constexpr fixed2 split_digit_bytes(const std::array<std::uint32_t, 256>& table, std::uint32_t b0, std::uint32_t b1,
                                   std::uint32_t b2, std::uint32_t b3) noexcept {
    const std::uint32_t halves = table[b0] | table[b1] >> 4 | table[b2] >> 8 | table[b3] >> 12;
    return {halves & 0xffff0000u, halves << 16};
}

} // namespace detail

// Splitting a digit string into axes is a fixed bit permutation. Four table loads (two 1 KiB
// tables, L1-resident) do it with a short dependency chain, where the shift network of an outer
// unshuffle (and a bit reversal for the reversed string) is four to seven steps long: the Fig. 1
// composite went from 224 to 185 ns when its elements switched (docs/BENCHMARKS.md).

/// Splits an interleaved 2D digit string into its x and y halves, 16 digits each, as fractions.
constexpr fixed2 deinterleave(std::uint32_t digits) noexcept {
    return detail::split_digit_bytes(NILE_TABLE(detail::plain_digit_bytes), digits >> 24, (digits >> 16) & 0xffu,
                                     (digits >> 8) & 0xffu, digits & 0xffu);
}

/// The same for a bit-reversed digit string (digit k = bits 2k x, 2k + 1 y), as fast_owen4_half
/// leaves it: the same result as deinterleave(reverse_bits(r)).
constexpr fixed2 deinterleave_reversed(std::uint32_t r) noexcept {
    return detail::split_digit_bytes(NILE_TABLE(detail::reversed_digit_bytes), r & 0xffu, (r >> 8) & 0xffu,
                                     (r >> 16) & 0xffu, r >> 24);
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
