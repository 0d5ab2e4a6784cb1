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

/// The images of the four digits under the affine digit map number `choice` in [0, 24) (matrix
/// choice / 4, translation choice % 4), digit d's image in nibble d: A·d is the XOR of the images
/// of d's set bits, then the translation.
inline constexpr std::array<std::uint16_t, 24> agl2_images = [] {
    std::array<std::uint16_t, 24> images{};
    for (std::uint32_t choice = 0; choice < 24; ++choice)
        for (std::uint32_t d = 0; d < 4; ++d) {
            const auto& a = gl2_basis_images[choice >> 2];
            const std::uint32_t image = ((d & 2u ? a[0] : 0u) ^ (d & 1u ? a[1] : 0u) ^ choice) & 3u;
            images[choice] = static_cast<std::uint16_t>(images[choice] | image << (4 * d));
        }
    return images;
}();
NILE_DEVICE_TABLE(agl2_images)

/// The four images of map `choice` at once, digit d's in nibble d: how a table of every prefix's
/// scrambled digits takes a node's four children in one step (zindex_scramble's prefix table).
constexpr std::uint32_t agl2_images_of(std::uint32_t choice) noexcept {
    return NILE_TABLE(agl2_images)[choice];
}

/// Applies the affine digit map number `choice` in [0, 24) to one digit: one table load.
constexpr std::uint32_t agl2_apply(std::uint32_t choice, std::uint32_t digit) noexcept {
    return (agl2_images_of(choice) >> (4 * digit)) & 3u;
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
