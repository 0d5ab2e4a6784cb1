// The 24 permutations of a base-4 digit as affine maps d' = A·d ⊕ b over GF(2)^2 (S4 = AGL(2,2)).
// One hash per node picks one of them; this is the node step of every base-4 Owen scramble in nile
// (value scramblers and the Z-indexing unit alike). notes/elements.md §1.4.
#pragma once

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

/// Applies the affine digit map number `choice` in [0, 24): matrix choice / 4, translation choice % 4.
constexpr std::uint32_t agl2_apply(std::uint32_t choice, std::uint32_t digit) noexcept {
    const auto& a = gl2_basis_images[choice >> 2];
    const std::uint32_t hi = 0u - ((digit >> 1) & 1u);
    const std::uint32_t lo = 0u - (digit & 1u);
    return ((a[0] & hi) ^ (a[1] & lo) ^ choice) & 3u;
}

/// Picks one of the 24 maps from 32 hash bits. The modulo bias is below 2^-27 per map.
constexpr std::uint32_t agl2_choice(std::uint32_t hash) noexcept { return hash % 24u; }

} // namespace nile
