// Bit utilities: reversal, 2D Morton codes, powers of two.
// Morton convention (as in pbrt-v4 and DESIGN §2): x occupies the even bits, y the odd bits, so a
// base-4 digit of a Morton code is (y bit, x bit) with the x bit lower.
#pragma once

#include <bit>
#include <cstdint>

namespace nile {

/// Swaps within bytes, then one byte swap (a single instruction; g++ and clang both evaluate the
/// builtin in constant expressions) in place of the last two swap stages.
constexpr std::uint32_t reverse_bits(std::uint32_t v) noexcept {
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
    return __builtin_bswap32(v);
}

/// The same swaps on a whole 64-bit word: one reversal of two packed 32-bit words costs what one
/// 32-bit reversal does (the halves come back swapped).
constexpr std::uint64_t reverse_bits(std::uint64_t v) noexcept {
    v = ((v >> 1) & 0x5555555555555555ull) | ((v & 0x5555555555555555ull) << 1);
    v = ((v >> 2) & 0x3333333333333333ull) | ((v & 0x3333333333333333ull) << 2);
    v = ((v >> 4) & 0x0f0f0f0f0f0f0f0full) | ((v & 0x0f0f0f0f0f0f0f0full) << 4);
    return __builtin_bswap64(v);
}

/// Inserts a zero bit above every bit of a 32-bit value.
constexpr std::uint64_t spread_bits(std::uint32_t x) noexcept {
    std::uint64_t v = x;
    v = (v | (v << 16)) & 0x0000ffff0000ffffull;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
    v = (v | (v << 2)) & 0x3333333333333333ull;
    v = (v | (v << 1)) & 0x5555555555555555ull;
    return v;
}

/// Inverse of spread_bits: gathers the even bits of v.
constexpr std::uint32_t compact_bits(std::uint64_t v) noexcept {
    v &= 0x5555555555555555ull;
    v = (v | (v >> 1)) & 0x3333333333333333ull;
    v = (v | (v >> 2)) & 0x0f0f0f0f0f0f0f0full;
    v = (v | (v >> 4)) & 0x00ff00ff00ff00ffull;
    v = (v | (v >> 8)) & 0x0000ffff0000ffffull;
    v = (v | (v >> 16)) & 0x00000000ffffffffull;
    return static_cast<std::uint32_t>(v);
}

namespace detail {
/// Delta swap `step` of the outer shuffle (Hacker's Delight §7-2): exchanges the bits under the
/// mask with those 2^step above them. Each swap is its own inverse.
constexpr std::uint32_t shuffle_swap(std::uint32_t v, int step) noexcept {
    constexpr std::uint32_t masks[4] = {0x22222222u, 0x0c0c0c0cu, 0x00f000f0u, 0x0000ff00u};
    const int shift = 1 << step;
    const std::uint32_t t = (v ^ (v >> shift)) & masks[step];
    return v ^ t ^ (t << shift);
}
} // namespace detail

/// The outer shuffle of a 32-bit word: its low half, in order, to the even bits and its high half
/// to the odd bits (four delta swaps), cheaper than two spread_bits.
constexpr std::uint32_t outer_shuffle(std::uint32_t v) noexcept {
    for (int step = 3; step >= 0; --step) v = detail::shuffle_swap(v, step);
    return v;
}

/// The inverse of outer_shuffle: the even bits, in order, to the low half and the odd bits to the
/// high half (the same swaps in the opposite order). Of a Morton code below 2^32 it gives
/// x | y << 16 in one pass, where morton_decode compacts each axis on its own.
constexpr std::uint32_t outer_unshuffle(std::uint32_t v) noexcept {
    for (int step = 0; step <= 3; ++step) v = detail::shuffle_swap(v, step);
    return v;
}

constexpr std::uint64_t morton_encode(std::uint32_t x, std::uint32_t y) noexcept {
    return spread_bits(x) | (spread_bits(y) << 1);
}

struct morton_point {
    std::uint32_t x, y;
    friend constexpr bool operator==(morton_point, morton_point) = default;
};

constexpr morton_point morton_decode(std::uint64_t code) noexcept {
    return {compact_bits(code), compact_bits(code >> 1)};
}

constexpr int popcount(std::uint64_t v) noexcept {
    return std::popcount(v);
}

constexpr bool is_power_of_two(std::uint64_t v) noexcept {
    return std::has_single_bit(v);
}

/// floor(log2 v) for v > 0.
constexpr int log2_floor(std::uint64_t v) noexcept {
    return static_cast<int>(std::bit_width(v)) - 1;
}

/// ceil(log2 v) for v > 0: the exponent of the smallest power of two >= v.
constexpr int log2_ceil(std::uint64_t v) noexcept {
    return v <= 1 ? 0 : static_cast<int>(std::bit_width(v - 1));
}

/// Mask of the low `bits` bits, valid for bits in [0, 64].
constexpr std::uint64_t low_mask(int bits) noexcept {
    return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

} // namespace nile
