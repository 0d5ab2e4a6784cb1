// 1D StART (DESIGN §4; notes/elements.md §1.4, "ART-Owen"): a base-2 Owen scramble of V's binary
// digits, each digit a half of the current interval, every flip a function of the full digit
// prefix. A nested scramble is a bijective tree map, so static interval order holds at every
// level by construction, and a pixel's samples (whose order digits run through all values) take
// every interval of level m once. The scramble is the fast LK one (scramble/fast_owen.hpp, as
// pbrt-v4's FastOwenScrambler), like start's: one hash per value instead of one per node.
#pragma once

#include "nile/element/element.hpp"
#include "nile/scramble/fast_owen.hpp"

#include <cstdint>

namespace nile::element {

struct start1 {
    static constexpr int digit_base = 2;
    static constexpr order_proof order = order_proof::by_construction;
    static constexpr spec::element_declaration spec_entry{.name = "start1"};

    constexpr std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept {
        return fast_owen_scrambler{static_cast<std::uint32_t>(c.seed)}(v);
    }

    /// All 32 digits are scrambled, so the float's 24 bits are a sample of its level-24 interval.
    constexpr fixed1 sample(std::uint32_t v, const element_context& c) const noexcept { return {digits(v, c)}; }
};

} // namespace nile::element
