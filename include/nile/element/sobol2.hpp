// sobol2 (DESIGN §4): plain 2D Sobol' (I, P) of V's binary digits. The Pascal matrix's first row is
// all ones, so the first y digit depends on every digit of V: the pair permutes the visiting order
// of intervals (paper §4.6) and exists only so the static-order checker has something to reject.
#pragma once

#include "nile/core/gf2_matrix.hpp"
#include "nile/element/element.hpp"

#include <cstdint>

namespace nile::element {

struct sobol2 {
    static constexpr int digit_base = 4;
    static constexpr order_proof order = order_proof::violated;
    static constexpr spec::element_declaration spec_entry{.name = "sobol2"};
    /// Over V's binary digits: column j = digit j (0 = the first), word bit 31 = the first output
    /// digit of that axis.
    static constexpr gf2_matrix32 matrix_x = gf2_identity();
    static constexpr gf2_matrix32 matrix_y = gf2_pascal();

    /// P · V in five shift-XOR steps. Output digit r is the XOR of the digits j whose 5-bit index
    /// contains r's bits (Lucas); that superset sum factors into one step per index bit b, and since
    /// digit j sits at bit 31 − j, "j without bit b" is the position 2^b below.
    static constexpr std::uint32_t pascal_digits(std::uint32_t v) noexcept {
        v ^= (v << 1) & 0xaaaaaaaau;
        v ^= (v << 2) & 0xccccccccu;
        v ^= (v << 4) & 0xf0f0f0f0u;
        v ^= (v << 8) & 0xff00ff00u;
        v ^= (v << 16) & 0xffff0000u;
        return v;
    }

    constexpr fixed2 sample(std::uint32_t v, const element_context&) const noexcept { return {v, pascal_digits(v)}; }
};

} // namespace nile::element
