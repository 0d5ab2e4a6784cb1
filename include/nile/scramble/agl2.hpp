// The 24 permutations of a base-4 digit as affine maps d' = A·d ⊕ b over GF(2)^2 (S4 = AGL(2,2)).
// One hash per node picks one of them; this is the node step of every base-4 Owen scramble in nile
// (value scramblers and the Z-indexing unit alike). notes/elements.md §1.4.
#pragma once

#include "nile/core/device.hpp"

#include <array>
#include <cstdint>

namespace nile {

/// The six invertible 2×2 binary matrices, acting on a digit d = (hi bit, lo bit): entry [i] gives
/// the images of the two basis digits 0b10 and 0b01; A·d is the XOR of the images of d's set bits.
inline constexpr std::array<std::array<std::uint32_t, 2>, 6> gl2_basis_images{{
    {0b10, 0b01}, // identity
    {0b01, 0b10}, // swap
    {0b11, 0b01}, // shear: hi -> hi^lo
    {0b10, 0b11}, // shear: lo -> hi^lo
    {0b01, 0b11}, // order-3 element
    {0b11, 0b10}, // its square
}};
NILE_DEVICE_TABLE(gl2_basis_images)

/// Applies the affine digit map number `choice` in [0, 24): matrix choice / 4, translation choice % 4.
constexpr std::uint32_t agl2_apply(std::uint32_t choice, std::uint32_t digit) noexcept {
    const auto& a = NILE_TABLE(gl2_basis_images)[choice >> 2];
    const std::uint32_t hi = 0u - ((digit >> 1) & 1u);
    const std::uint32_t lo = 0u - (digit & 1u);
    return ((a[0] & hi) ^ (a[1] & lo) ^ choice) & 3u;
}

/// Picks one of the 24 maps from 32 hash bits. The modulo bias is below 2^-27 per map.
constexpr std::uint32_t agl2_choice(std::uint32_t hash) noexcept {
    return hash % 24u;
}

/// Picks one of the 16 maps that send the halves {0, 1} and {2, 3} of a digit (the split at an
/// odd binary level, along x) to the halves along x or along y, never to the diagonal pairs
/// {0, 3}, {1, 2}: the matrices whose image of the low basis digit is 01 or 10. A scramble made of
/// them keeps static interval order at odd levels too (DESIGN §4), at the price of 8 of the 24
/// permutations per node.
constexpr std::uint32_t agl2_half_preserving_choice(std::uint32_t hash) noexcept {
    constexpr std::array<std::uint32_t, 4> matrices{0, 1, 2, 5};
    const std::uint32_t c = hash % 16u;
    return matrices[c >> 2] * 4u + (c & 3u);
}

/// Which digit maps a base-4 scramble draws from.
enum class agl2_maps : std::uint8_t {
    all,             ///< all 24 permutations: a full base-4 Owen scramble
    half_preserving, ///< the 16 that keep odd-level halves axis-aligned (StART)
};

constexpr std::uint32_t agl2_choice(std::uint32_t hash, agl2_maps maps) noexcept {
    return maps == agl2_maps::all ? agl2_choice(hash) : agl2_half_preserving_choice(hash);
}

} // namespace nile
