// Fast base-2 Owen scrambling with one Laine–Karras style hash on the bit-reversed value (Laine and
// Karras 2011; Burley 2020, JCGT 9(4)), with Vegdahl's improved constants (psychopath.io, "Building
// a better LK hash", 2021). The same construction as pbrt-v4's FastOwenScrambler.
#pragma once

#include "nile/core/bits.hpp"

#include <cstdint>

namespace nile {

// The stages of the hash on a bit-reversed word (first digit = bit 0). Each stage is a bijection in
// which bit i changes only as a function of bits <= i: x * even has bit 0 clear and carries only
// upwards, x + c and x * odd carry only upwards. Composed, they are a nested bijection, i.e. an
// Owen scramble in the reversed domain. fast_owen4.hpp inserts its digit coupling between them.

/// Seed-independent mixing before the seed is applied.
constexpr std::uint32_t lk_premix(std::uint32_t x) noexcept {
    return x ^ (x * 0x3d20adeau);
}

/// The seeded stage: an addition (the digital shift part) and an odd multiplier from the seed's
/// high half.
constexpr std::uint32_t lk_seed(std::uint32_t x, std::uint32_t seed) noexcept {
    return (x + seed) * ((seed >> 16) | 1u);
}

/// Seed-independent mixing after the seed is applied.
constexpr std::uint32_t lk_postmix(std::uint32_t x) noexcept {
    x ^= x * 0x05526c56u;
    return x ^ (x * 0x53a22864u);
}

/// The Laine–Karras hash with Vegdahl's constants, on a bit-reversed word.
constexpr std::uint32_t fast_owen_reversed(std::uint32_t x, std::uint32_t seed) noexcept {
    return lk_postmix(lk_seed(lk_premix(x), seed));
}

/// Fast base-2 Owen scramble of a fixed-point value, MSB first: reverse, hash, reverse back.
///
/// Like owen_scrambler it is a nested bijection (the first b output bits depend only on the first b
/// input bits), so per-axis scrambling keeps (0,m,s)-nets. Limits: one 32-bit hash reaches only a
/// small subset of all Owen scrambles, and the flips of different nodes are correlated (the root
/// flip is the seed's bit 0; nodes deep in the tree see few distinct seeds). Fine for rendering;
/// use owen_scrambler where the statistics of the scramble itself matter.
///
/// The seed is used as is: pass a well-mixed one (derive_seed, mix32). Seeds below 2^16 all get
/// the multiplier 1 and differ only by the addition, i.e. they are closely related scrambles.
///
/// Cost: two bit reversals and four multiplies, branch-free (see bench/scramble_bench.cpp).
struct fast_owen_scrambler {
    std::uint32_t seed;

    constexpr std::uint32_t operator()(std::uint32_t v) const noexcept {
        return reverse_bits(fast_owen_reversed(reverse_bits(v), seed));
    }
};

} // namespace nile
