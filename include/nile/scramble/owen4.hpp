// Exact base-4 Owen scrambling of a 32-bit fixed-point value read as 16 quadrant digits (StART):
// every node of the quad-tree applies its own hashed permutation of the 4 quadrants, one AGL(2,2)
// map per node (agl2.hpp), keyed by the full digit prefix with a depth sentinel (notes/elements.md §1.4).
#pragma once

#include "nile/scramble/agl2.hpp"
#include "nile/scramble/prefix_hash.hpp"

#include <cstdint>

namespace nile {

/// The node step of every base-4 Owen scramble in nile (owen4_scramble and the Z-index's,
/// zindex_scramble.hpp): the AGL(2,2) map of the node whose key (node_key of the digits above it)
/// is `node`, picked by its node_hash under `seed_key`, so distinct nodes get independent maps.
constexpr std::uint32_t owen4_node_map(std::uint64_t seed_key, std::uint64_t node,
                                       agl2_maps maps = agl2_maps::all) noexcept {
    return agl2_choice(static_cast<std::uint32_t>(node_hash(seed_key, node) >> 32), maps);
}

/// Base-4 Owen scramble of the first `digits` base-4 digits of v (digits in [0, 16]); later digits
/// are returned unchanged. Digit k is bits (31 − 2k, 30 − 2k), the higher one the x bit (DESIGN §2).
///
/// Digit k is mapped by the permutation that the node of the input's digits 0..k−1 picks, so the
/// first k output digits depend only on the first k input digits and the seed (a nested
/// permutation, hence a bijection). Each node's map is uniform over all 24 permutations (up to a
/// modulo bias below 2^-27), independently across nodes.
///
/// What survives: every set whose first k digits run through all 4^k values still covers each of
/// the 4^k squares of side 2^-k once (any k). What need not: elementary intervals that are not
/// squares (2^a × 2^b cells with a ≠ b), because a node's map may swap or shear the axes. Use
/// per-axis base-2 Owen scrambling (owen.hpp) for (0,m,2)-nets.
///
/// Cost: one mix64 per digit plus one for the seed (17 for a full value).
/// `maps` restricts the node maps to the half-preserving ones (agl2.hpp) for elements that need
/// static order at odd binary levels.
constexpr std::uint32_t owen4_scramble(std::uint32_t v, std::uint64_t seed, int digits,
                                       agl2_maps maps = agl2_maps::all) noexcept {
    const std::uint64_t seed_key = prefix_seed_key(seed);
    std::uint32_t out = v;
    for (int k = 0; k < digits; ++k) {
        const int shift = 30 - 2 * k;
        const std::uint32_t digit = (v >> shift) & 3u;
        out ^= (digit ^ agl2_apply(owen4_node_map(seed_key, prefix_node_key(v, 2 * k), maps), digit)) << shift;
    }
    return out;
}

/// The full 16-digit base-4 Owen scramble as a function object (see owen4_scramble).
struct owen4_scrambler {
    std::uint64_t seed;
    agl2_maps maps = agl2_maps::all;

    constexpr std::uint32_t operator()(std::uint32_t v) const noexcept { return owen4_scramble(v, seed, 16, maps); }
};

} // namespace nile
