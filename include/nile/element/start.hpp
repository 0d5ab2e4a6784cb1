// StART (DESIGN §4; paper §3, notes/elements.md §1.4): a base-4 Owen scramble of V's base-4
// digits, each digit a quadrant, keyed by the full digit prefix. A nested scramble is a bijective
// tree map, so static interval order holds at every level by construction, and the samples of a
// pixel (whose order digits run through all values) take every slice of their level once. Node
// maps are the 16 half-preserving ones, so odd levels split each square into axis-aligned halves.
// The scramble is the fast LK-style one (scramble/fast_owen4_half.hpp): two hashes per value
// instead of one per node.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/element/element.hpp"
#include "nile/scramble/fast_owen4_half.hpp"

#include <cstdint>

namespace nile::element {

struct start {
    static constexpr int digit_base = 4;
    static constexpr order_proof order = order_proof::by_construction;
    static constexpr spec::element_declaration spec_entry{.name = "start"};

    constexpr std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept {
        return fast_owen4_half_scrambler{c.seed}(v);
    }

    /// The 16 scrambled digits give each axis 16 bits; the bits below them come from a hash of the
    /// whole of V (jitter keyed by the full prefix), so the float keeps 24 random bits and the
    /// slices of every level are untouched.
    constexpr fixed2 sample(std::uint32_t v, const element_context& c) const noexcept {
        const fixed2 cell = deinterleave_reversed(fast_owen4_half_scrambler{c.seed}.reversed(reverse_bits(v)));
        const std::uint64_t below = mix64(c.seed ^ v);
        return {cell.x | static_cast<std::uint32_t>(below & 0xffffu),
                cell.y | static_cast<std::uint32_t>((below >> 16) & 0xffffu)};
    }
};

/// The provider a host takes for every role the spec leaves open (DESIGN §4's table), and the
/// first base of disc and triangle: StART. The hosts and the factories name it by this alias.
using default_provider = start;

} // namespace nile::element
