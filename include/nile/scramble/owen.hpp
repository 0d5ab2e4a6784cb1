// Exact base-2 Owen scrambling of a 32-bit fixed-point value: every node of the binary digit tree
// flips its subtree with an independent hashed coin (Owen 1995; the per-bit form of pbrt-v4's
// OwenScrambler, here keyed by the original digit prefix with a depth sentinel, see prefix_hash.hpp).
#pragma once

#include "nile/scramble/prefix_hash.hpp"

#include <cstdint>

namespace nile {

/// Exact base-2 Owen scramble (nested uniform scramble) of a fixed-point value, MSB first.
///
/// Output bit b is input bit b XOR the coin of the node holding the input's first b bits, so the
/// first b output bits depend only on the first b input bits (and the seed), the map is a
/// bijection, and every (0,m,s)-net scrambled per axis (one seed per axis) stays a (0,m,s)-net.
/// The coins are the top bits of independent 64-bit hashes: this is the statistical reference the
/// fast scramblers are measured against.
///
/// Cost: 33 mix64 per value (one for the seed, one per level). The 32 level hashes depend only on
/// the input, not on each other, so they pipeline; see bench/scramble_bench.cpp for the measured
/// cost. Any 64-bit seed works; neighbouring seeds give unrelated scrambles.
struct owen_scrambler {
    std::uint64_t seed;

    constexpr std::uint32_t operator()(std::uint32_t v) const noexcept {
        const std::uint64_t seed_key = prefix_seed_key(seed);
        std::uint32_t flips = 0;
        for (int b = 0; b < 32; ++b)
            flips |= static_cast<std::uint32_t>(prefix_node_hash(seed_key, v, b) >> 63) << (31 - b);
        return v ^ flips;
    }
};

} // namespace nile
