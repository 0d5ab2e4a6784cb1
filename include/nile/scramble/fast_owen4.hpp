// Fast base-4 Owen scrambling with one LK-style hash on the bit-reversed value (Vegdahl,
// psychopath.io, 2022-08-14: the base-2 hash of fast_owen.hpp with a digit coupling step), plus a
// fix for its top digit, which the hash alone maps by only 8 of the 24 permutations (notes §1.4).
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/scramble/agl2.hpp"
#include "nile/scramble/fast_owen.hpp"

#include <cstdint>

namespace nile {

/// On a bit-reversed word, where base-4 digit k is bits (2k x, 2k+1 y): flips the x bit of digit k
/// when the y bits of digits k and k−1 are both set. An involution that changes digit k only as a
/// function of digits <= k, so it keeps the hash nested; it couples the two bits of a digit, which
/// the multiply-and-add stages alone would leave as two nested base-2 levels. Digit 0 has no
/// digit −1, so it is left alone there: hence the top-digit fix below.
constexpr std::uint32_t lk4_couple(std::uint32_t x) noexcept {
    return x ^ ((x >> 1) & (x << 1) & 0x55555555u);
}

/// Vegdahl's base-4 hash on a bit-reversed word: a nested base-4 permutation whose digits k >= 1
/// reach all 24 permutations, but whose digit 0 is mapped by one of only 8 (those that decide the x
/// bit first: x' = x ⊕ s, y' = y ⊕ a·x ⊕ b, never an axis swap).
constexpr std::uint32_t fast_owen4_reversed(std::uint32_t x, std::uint32_t seed) noexcept {
    return lk_postmix(lk4_couple(lk_seed(lk4_couple(lk_premix(x)), seed)));
}

/// Fast base-4 Owen scramble of a fixed-point value, digit k = bits (31 − 2k, 30 − 2k), x bit first.
///
/// Vegdahl's hash on the reversed value, then one hashed AGL(2,2) map on the top digit, chosen by
/// mix32(seed): composed with the hash's own top-digit map it is uniform over all 24. A nested
/// permutation like owen4_scrambler, so it keeps the 4^k square strata; like it, it may break
/// non-square elementary intervals. Limits, as for every LK hash: one 32-bit hash reaches only a
/// subset of all base-4 Owen scrambles and the maps of different nodes are correlated. Below the
/// top digit the 24 maps are reached but not uniformly: over random seeds and prefixes the most
/// frequent map is about twice as frequent as the rarest (0.7× to 1.55× of 1/24, measured at every
/// level). Use owen4_scrambler where the statistics of the scramble matter. The seed is used as
/// is: pass a well-mixed one (see fast_owen_scrambler).
///
/// Cost: two bit reversals, four multiplies, two couplings and the top-digit map (mix32 of the
/// seed is loop-invariant for a fixed scrambler); see bench/scramble_bench.cpp.
struct fast_owen4_scrambler {
    std::uint32_t seed;

    constexpr std::uint32_t operator()(std::uint32_t v) const noexcept {
        const std::uint32_t hashed = reverse_bits(fast_owen4_reversed(reverse_bits(v), seed));
        const std::uint32_t top = agl2_apply(agl2_choice(mix32(seed)), hashed >> 30);
        return (hashed & 0x3fffffffu) | (top << 30);
    }
};

} // namespace nile
