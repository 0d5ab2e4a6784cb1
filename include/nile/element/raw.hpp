// raw (DESIGN §4): V itself as a 1D sample, unscrambled. The identity on V's binary digits keeps
// every level's intervals in place, so static interval order is the trivial linear case, and a
// pixel's samples stratify [0,1) exactly as SZ's aligned blocks do (paper §3, (0,1)-sequences).
#pragma once

#include "nile/core/gf2_matrix.hpp"
#include "nile/element/element.hpp"

#include <cstdint>

namespace nile::element {

struct raw {
    static constexpr int digit_base = 2;
    static constexpr order_proof order = order_proof::linear;
    static constexpr spec::element_declaration spec_entry{.name = "raw"};
    /// Over V's binary digits: column j = digit j (0 = the first), word bit 31 = the first output
    /// digit (static_order.hpp checks it).
    static constexpr gf2_matrix32 matrix = gf2_identity();

    constexpr std::uint32_t digits(std::uint32_t v, const element_context&) const noexcept { return v; }
    constexpr fixed1 sample(std::uint32_t v, const element_context&) const noexcept { return {v}; }
};

} // namespace nile::element
