// A hashed bijection of [0, 2^bits): shuffles the sample order of per-pixel baselines (stratified,
// padded Sobol'). Built from steps that are each bijective modulo 2^bits — XOR with a key,
// multiplication by an odd constant, and xorshifts to the right that feed high bits into low ones.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"

#include <cstdint>

namespace nile {

/// The bijection with one key per round, each already well mixed (a mix64 output), or for the
/// first round at least spread over the word: a caller whose key comes out of a mix can start the
/// first round on the mix's input while the mix runs (the padded dimensions do).
constexpr std::uint64_t permute_bits_by_rounds(std::uint64_t v, int bits, std::uint64_t first,
                                               std::uint64_t second) noexcept {
    if (bits == 0) return 0;
    const std::uint64_t mask = low_mask(bits);
    const int half = (bits + 1) / 2;
    v &= mask;
    const std::uint64_t keys[2] = {first, second};
    for (int round = 0; round < 2; ++round) {
        const std::uint64_t k = keys[round];
        // No mask between the key and the multiply: carries run upwards only, so the bits
        // above the mask cannot reach the bits below it.
        v = ((v ^ (k >> (8 * round))) * (((k >> 32) | 1u) + 2u * std::uint64_t(round))) & mask;
        v ^= v >> half;
        v = (v * 0x2545f4914f6cdd1dull) & mask;
        v ^= v >> (half > 1 ? half / 2 : 1);
    }
    return v;
}

/// The bijection of [0, 2^bits) keyed by any 64-bit key, which it mixes first.
constexpr std::uint64_t permute_bits(std::uint64_t v, int bits, std::uint64_t key) noexcept {
    const std::uint64_t k = mix64(key);
    return permute_bits_by_rounds(v, bits, k, k);
}

} // namespace nile
