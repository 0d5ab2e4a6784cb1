// triangle (DESIGN §4; paper §4.5; Basu and Owen, "Low discrepancy constructions in the triangle",
// 2015; notes/elements.md §5.3): the base element's digits (StART or CMJ) read as a path in the
// Basu–Owen subdivision, where each triangle has 4 congruent children: its three corners and the
// inverted middle one. Each digit picks a child, so the tree of V's intervals maps onto the tree of
// sub-triangles with the same bijective nesting as the square's quadrants, and static interval
// order carries over.
#pragma once

#include "nile/element/element.hpp"
#include "nile/element/square_map.hpp"
#include "nile/element/start.hpp"

#include <cstdint>

namespace nile::element {

/// The Basu–Owen point of a square point's digit path (digit k = x bit, y bit at depth k):
/// barycentrics (b0, b1) of corners A, B; C = 1 − b0 − b1. Digits: 0 the middle child (inverted),
/// 1 the A corner, 2 the B corner, 3 the C corner.
///
/// The path is followed for 22 digits, in integers: a sub-triangle is a corner point P and a signed
/// side s (vertices P + s·e0, P + s·e1, P; s < 0 when inverted). Digit d moves P by s/2 along e0
/// when its x bit is 0 and along e1 when its y bit is 0, halves s, and negates s when d = 0. So P's
/// coordinates are sums of the masked bits of x and y, each bit signed by the parity of the middle
/// children above it: a prefix parity, five shift-XOR steps rather than a walk digit by digit.
/// The point returned is P + (s/4)(1, 1) of the level-22 triangle, its interior point on the
/// 2^-24 lattice:
///  - it lies strictly inside its sub-triangle at every level, never on an edge;
///  - its coordinates are multiples of 2^-24, exact in float, and so is 1 − b0 − b1 in float.
/// Precision: 22 levels (side 2^-22), the deepest at which a triangle has an interior point on the
/// float's 2^-24 lattice; start's sample supplies 16 scrambled digits and 6 hashed jitter digits.
constexpr value2 basu_owen_point(fixed2 p) noexcept {
    constexpr std::uint32_t path = 0x00fffffcu; // digits 0..21 at weights 2^23..2^2 (units 2^-24)
    const std::uint32_t x = p.x >> 8, y = p.y >> 8;
    const std::uint32_t middle = ~x & ~y & path;
    std::uint32_t inverted = middle >> 1; // at bit i: the parity of the middle digits above it
    for (int shift = 1; shift < 32; shift *= 2) inverted ^= inverted >> shift;
    const auto coordinate = [&](std::uint32_t bits) {
        const std::uint32_t moves = ~bits & path;
        return static_cast<std::int32_t>(moves & ~inverted) - static_cast<std::int32_t>(moves & inverted);
    };
    const std::int32_t quarter_side = (inverted & 2u) != 0 ? -1 : 1; // s/4 at level 22
    return {static_cast<float>(coordinate(x) + quarter_side) * 0x1p-24f,
            static_cast<float>(coordinate(y) + quarter_side) * 0x1p-24f};
}

/// A square sample from its base (DESIGN §4's `base`: StART or CMJ; 16 scrambled digits, then the
/// hashed jitter bits as 6 more digits), read as a Basu–Owen path.
template <class Base = default_provider>
using triangle = square_map<Base, basu_owen_point>;

// The default base is the one measured better (docs/RESULTS.md): StART (the triangle light 1–3 %
// lower than on CMJ, within the errors).
template <>
inline constexpr spec::element_declaration mapped_entry<basu_owen_point>{
    .name = "triangle", .params = {base_parameter(0)}, .param_count = 1, .design = spec::design_rule::of_base};

} // namespace nile::element
