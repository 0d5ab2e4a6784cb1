// O2 / One-Three (paper §4.6, Eqs. 13–14; notes/elements.md §3.2–3.3): the self-similar
// (0,2)-sequence ξ of Ahmed et al. 2023 on V's digits, C_x = L·ξ_u and C_y = L·ξ'_u, where
// ξ_u = S2⁻¹·P and ξ'_u = P·ξ_u are the paper's finite-row factors and L = C_x·ξ_u⁻¹ is unit lower
// triangular (columns 0x80000000, 0x68808000, 0x28808000, 0x1cc0c000, ...): it mixes each axis'
// leading digits among themselves, so nets and slice tree are those of (ξ_u, ξ'_u). On an aligned
// SZ pair the second V is z: diag(L, L, I)·(I, P, S2)·ξ_u·SZ_2j, 3D Sobol' re-indexed within every
// aligned block, a (1,3)-net there. Both need V as SZ made it (notes §8): the only randomisation
// is a base-2 Owen scramble per output axis, which keeps elementary intervals and nested slices.
#pragma once

#include "nile/core/device.hpp"
#include "nile/core/gf2_matrix.hpp"
#include "nile/core/hash.hpp"
#include "nile/element/element.hpp"
#include "nile/scramble/fast_owen.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace nile::element {

namespace detail {

/// The O2 matrix of one axis: base-4 digit k adds the level-k shifts of 1/2 and of `second`, that
/// axis's coordinate of the second generator b.
constexpr gf2_matrix32 o2_level_shifts(std::uint32_t second) noexcept {
    gf2_matrix32 m;
    for (std::size_t k = 0; k < 16; ++k) {
        m.columns[2 * k] = 0x80000000u >> k;
        m.columns[2 * k + 1] = second >> k;
    }
    return m;
}

} // namespace detail

struct o2 {
    static constexpr int digit_base = 4;
    static constexpr order_proof order = order_proof::linear;
    static constexpr spec::element_declaration spec_entry{
        .name = "o2", .params = {spec::seed_parameter}, .param_count = 1};

    /// Over V's binary digits: column j = digit j (0 = the first), word bit 31 = the first output
    /// digit. Base-4 digit k of V adds the level-k shifts of ξ's generators a = (1/2, 1/2) (its
    /// first bit) and b = (2ξ·a_x, (1 + 2ξ)·a_y) (its second), 2ξ = 0x68808000 as a GF(2) multiplier.
    static constexpr gf2_matrix32 matrix_x = detail::o2_level_shifts(0x68808000u);
    static constexpr gf2_matrix32 matrix_y = detail::o2_level_shifts(0xe8808000u);

    /// The spec's `seed` parameter; the scramble is keyed by it and the element's derived seed.
    std::uint64_t seed = 0;

    /// (C_x·V, C_y·V).
    static constexpr fixed2 unscrambled(std::uint32_t v) noexcept {
        const fixed2 r = reversed(v);
        return {reverse_bits(r.x), reverse_bits(r.y)};
    }

    constexpr fixed2 sample(std::uint32_t v, const element_context& c) const noexcept {
        return scrambled(v, scramble_key(c));
    }

    /// The 3D One-Three sample of an aligned pair: v1, the pair's second V, is the third axis.
    constexpr fixed3 sample(std::uint32_t v0, std::uint32_t v1, const element_context& c) const noexcept {
        const std::uint64_t key = scramble_key(c);
        const fixed2 p = scrambled(v0, key);
        const auto z_key = static_cast<std::uint32_t>(hash_combine(key, 3));
        return {p.x, p.y, fast_owen_scrambler{z_key}(v1)};
    }

private:
    /// (C_x·V, C_y·V), each axis fast-Owen scrambled under one half of `key`.
    static constexpr fixed2 scrambled(std::uint32_t v, std::uint64_t key) noexcept {
        const fixed2 r = reversed(v);
        return {reverse_bits(fast_owen_reversed(r.x, static_cast<std::uint32_t>(key))),
                reverse_bits(fast_owen_reversed(r.y, static_cast<std::uint32_t>(key >> 32)))};
    }

    /// (C_x·V, C_y·V) bit-reversed, the domain the fast Owen hash works in: four byte-table loads
    /// (defined below the tables).
    static constexpr fixed2 reversed(std::uint32_t v) noexcept;

    constexpr std::uint64_t scramble_key(const element_context& c) const noexcept { return hash_combine(c.seed, seed); }
};

namespace detail {

// Entry [i][b]: (C_x, C_y) of byte value b at V's digits 8i..8i+7 (the byte's top bit first),
// each axis bit-reversed: reversal is linear, so the tables absorb it. At namespace scope, where
// code on a GPU can have a copy of it (core/device.hpp), rather than in the struct.
inline constexpr std::array<std::array<std::uint64_t, 256>, 4> o2_byte_tables = [] {
    std::array<std::array<std::uint64_t, 256>, 4> t{};
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t b = 0; b < 256; ++b)
            for (std::size_t d = 0; d < 8; ++d)
                if ((b >> (7 - d)) & 1u)
                    t[i][b] ^= (std::uint64_t{reverse_bits(o2::matrix_x.columns[8 * i + d])} << 32) |
                               reverse_bits(o2::matrix_y.columns[8 * i + d]);
    return t;
}();
NILE_DEVICE_TABLE(o2_byte_tables)

} // namespace detail

constexpr fixed2 o2::reversed(std::uint32_t v) noexcept {
    std::uint64_t xy = 0;
    for (std::size_t i = 0; i < 4; ++i) xy ^= NILE_TABLE(detail::o2_byte_tables)[i][(v >> (24 - 8 * i)) & 0xffu];
    return {static_cast<std::uint32_t>(xy >> 32), static_cast<std::uint32_t>(xy)};
}

} // namespace nile::element
