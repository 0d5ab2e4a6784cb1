// A hashed bijection of [0, 2^bits): shuffles the sample order of per-pixel baselines (stratified,
// padded Sobol'). Built from steps that are each bijective modulo 2^bits — XOR with a key,
// multiplication by an odd constant, and xorshifts to the right that feed high bits into low ones.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"

#include <cstdint>

namespace nile {

constexpr std::uint64_t permute_bits(std::uint64_t v, int bits, std::uint64_t key) noexcept {
    if (bits == 0) return 0;
    const std::uint64_t mask = low_mask(bits);
    const int half = (bits + 1) / 2;
    const std::uint64_t k = mix64(key);
    v &= mask;
    for (int round = 0; round < 2; ++round) {
        v = (v ^ (k >> (8 * round))) & mask;
        v = (v * (((k >> 32) | 1u) + 2u * std::uint64_t(round))) & mask;
        v ^= v >> half;
        v = (v * 0x2545f4914f6cdd1dull) & mask;
        v ^= v >> (half > 1 ? half / 2 : 1);
    }
    return v;
}

} // namespace nile
