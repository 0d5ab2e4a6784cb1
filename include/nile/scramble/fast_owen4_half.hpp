// Fast base-4 Owen scrambling restricted to the 16 half-preserving digit maps (agl2.hpp), for
// StART: two Laine–Karras hashes (fast_owen.hpp) instead of one hash per quad-tree node.
//
// Why it works: a half-preserving map is an "x-first" map (x' = x ⊕ t, y' = y ⊕ a·x ⊕ b, i.e. a
// base-2 Owen scramble of the digit's two bits read x then y) followed by an optional swap of the
// two output bits. A nested base-2 scramble of the whole digit string gives the x-first maps at
// every digit; a per-node swap coin, a function of the digits before, adds the swap. Both parts
// come from LK hashes on the bit-reversed word, where bit i of the hash changes only as a function
// of bits < i: the first hash is the scramble itself, the second one's flip bits (hash ⊕ input) at
// the x position of each digit are the swap coins.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/scramble/fast_owen.hpp"

#include <cstdint>

namespace nile {

/// The swap coins of every node, on a bit-reversed word: bit 2k is set iff digit k's two output
/// bits are exchanged. The flip bits of an LK hash (output ⊕ input) depend only on the bits below
/// them, so bit 2k depends only on digits 0..k−1, i.e. it is a coin of digit k's node; the root's
/// coin is bit 0 of the seed. The output bits themselves would not do: output bit 2k−1 equals
/// input bit 2k−1 ⊕ a coin of the bits below it, so sibling nodes would always swap oppositely.
constexpr std::uint32_t half_swap_coins(std::uint32_t reversed, std::uint32_t seed) noexcept {
    return (fast_owen_reversed(reversed, seed) ^ reversed) & 0x55555555u;
}

/// Exchanges the two bits of every digit of a bit-reversed word whose coin (bit 2k) is set.
constexpr std::uint32_t swap_digit_bits(std::uint32_t reversed, std::uint32_t coins) noexcept {
    const std::uint32_t differ = (reversed ^ (reversed >> 1)) & coins;
    return reversed ^ differ ^ (differ << 1);
}

/// Fast half-preserving base-4 Owen scramble of a fixed-point value: digit k = bits (31 − 2k,
/// 30 − 2k), x bit first (DESIGN §2), all 16 digits.
///
/// Digit k is mapped by one of the 16 half-preserving AGL(2,2) maps, chosen by the node of digits
/// 0..k−1, so the first k output digits depend only on the first k input digits (a nested
/// bijection: the 4^k squares stay stratified) and the V half-intervals of every odd binary level
/// map to axis-aligned halves of their square (static interval order, DESIGN §4).
///
/// Statistics (tests/unit/scramble/fast_owen4_half_test.cpp): at every digit each of the 16 maps is
/// taken with frequency 1/16 within a few percent over seeds and prefixes, and never another map.
/// Limits, as for every LK hash: one pair of 32-bit hashes reaches only a subset of all scrambles,
/// and nodes are not independent: two sibling nodes (prefixes that differ in their last bit) show
/// only 128 of the 256 pairs of maps, because LK flips of siblings are related (as in
/// fast_owen_scrambler, 32 of 64); nodes further apart show all 256. Use owen4_scrambler with
/// agl2_maps::half_preserving where the statistics of the scramble matter.
///
/// The seed's low half keys the x-first scramble, its high half the swap coins: pass a well-mixed
/// 64-bit seed (derive_seed). Cost: two bit reversals and two independent LK hashes (eight
/// multiplies that pipeline), branch-free; see bench/element_start_bench.cpp.
struct fast_owen4_half_scrambler {
    std::uint64_t seed;

    /// The scramble on a bit-reversed word (digit k = bits 2k x, 2k + 1 y), for callers that
    /// read the digits in that order anyway.
    constexpr std::uint32_t reversed(std::uint32_t r) const noexcept {
        const std::uint32_t x_first = fast_owen_reversed(r, static_cast<std::uint32_t>(seed));
        return swap_digit_bits(x_first, half_swap_coins(r, static_cast<std::uint32_t>(seed >> 32)));
    }

    constexpr std::uint32_t operator()(std::uint32_t v) const noexcept {
        return reverse_bits(reversed(reverse_bits(v)));
    }
};

} // namespace nile
