// Blue noise from an ART tile set (DESIGN §4; paper §2.2–2.3 and §4.4, notes/elements.md §2): V's
// base-4 digits are ranks, and each tile of the tree sends a rank to one of its quadrants and
// hands on to that quadrant's child tile (Algorithm 1 with a table for step 5).
//
// The tiles are pairs of Thue–Morse windows (the ART grammar); their ranks are optimised by
// tools/bn_optimiser.cpp so that the samples of a pixel, whose order digits run through every
// value while the next digits (the class) stay fixed, form a blue-noise set of one point per
// order cell (the paper's "class indices"). Every tile's ranks are a half-preserving permutation,
// so the walk is a bijective tree map whose odd-level halves are axis-aligned: static order holds
// at every level, checked by walking the table (tests/static/element_bn_static.cpp). The walk
// stops after the order digits and log4(resolution) design digits, as the paper advises against
// indexing every generation with the self-similar tiles; the jitter provider, keyed by the full
// prefix, places the sample inside its cell.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/device.hpp"
#include "nile/element/data/bn_tiles.hpp"
#include "nile/element/element.hpp"
#include "nile/element/start.hpp"

#include <cstdint>
#include <stdexcept>

namespace nile::element {

namespace data { // the walk's tables as code on a GPU reads them (the data file is written by a tool)
NILE_DEVICE_TABLE(bn_tiles)
NILE_DEVICE_TABLE(bn_roots)
} // namespace data

/// The first `levels` base-4 digits of V read as ranks down the tile tree from tile `root`, as the
/// digit string of the quadrants they reach (later digits cleared).
constexpr std::uint32_t bn_tile_walk(unsigned root, std::uint32_t v, int levels) noexcept {
    std::uint32_t out = 0;
    unsigned tile = root;
    for (int level = 0; level < levels; ++level) {
        const std::uint64_t entry = NILE_TABLE(data::bn_tiles)[tile];
        const int shift = 30 - 2 * level;
        const auto quadrant = static_cast<unsigned>(entry >> (2 * ((v >> shift) & 3u))) & 3u;
        out |= quadrant << shift;
        tile = static_cast<unsigned>(entry >> (8 + 8 * quadrant)) & 0xffu;
    }
    return out;
}

namespace detail {
/// The spec parameter: slices designed below each order cell (a namespace-scope constant: g++ 12
/// fails on a string_view member initialised inside a class template's static member).
inline constexpr spec::parameter_info bn_resolution{
    "resolution", spec::value_type::power_of_four, 4, std::uint64_t{1} << 16, 16, false, {}};
} // namespace detail

/// `resolution` (a power of 4, default 16) is the spec parameter: the slices designed below each
/// order cell. The element's seed picks the root tile.
template <digit_map Jitter = default_provider>
class bn {
public:
    static constexpr int digit_base = 4;
    static constexpr order_proof order = order_proof::table;
    static constexpr spec::element_declaration spec_entry{.name = "bn",
                                                          .role_mask = spec::roles({spec::role::jitter}),
                                                          .params = {detail::bn_resolution},
                                                          .param_count = 1,
                                                          .design = spec::design_rule::log4_of_param};
    template <class J>
    using with_providers = bn<J>;

    constexpr explicit bn(std::uint32_t resolution = 16, Jitter jitter = {})
        : resolution_{resolution}, jitter_{jitter} {
        if (!is_power_of_two(resolution) || log2_floor(resolution) % 2 != 0)
            throw std::invalid_argument("nile: bn resolution must be a power of 4");
    }

    constexpr std::uint32_t resolution() const noexcept { return resolution_; }

    /// The static-order walk (static_order.hpp's contract for table elements): the base-4 level
    /// of the first tile, reachable from a root, whose ranks are not a half-preserving permutation,
    /// or 0. A walk is a bijective tree map with axis-aligned halves exactly when every tile on it
    /// ranks its quadrants that way, so checking the reachable tiles level by level covers every
    /// depth; the tiles repeat after a few levels, so the walk ends early.
    static constexpr int first_order_violation() noexcept {
        constexpr std::size_t tiles = data::bn_tiles.size();
        bool reached[tiles]{}, checked[tiles]{};
        for (unsigned root : data::bn_roots) reached[root] = true;
        for (int level = 1; level <= 16; ++level) {
            bool next[tiles]{}, any_new = false;
            for (std::size_t t = 0; t < tiles; ++t) {
                if (!reached[t]) continue;
                const std::uint64_t entry = data::bn_tiles[t];
                unsigned seen = 0;
                for (unsigned r = 0; r < 4; ++r) seen |= 1u << ((entry >> (2 * r)) & 3u);
                const auto half = static_cast<unsigned>((entry ^ (entry >> 2)) & 3u); // rank 0 vs 1
                if (seen != 15u || half == 0u || half == 3u) return level;
                any_new = any_new || !checked[t];
                checked[t] = true;
                for (unsigned q = 0; q < 4; ++q) next[(entry >> (8 + 8 * q)) & 0xffu] = true;
            }
            if (!any_new) return 0;
            for (std::size_t t = 0; t < tiles; ++t) reached[t] = next[t];
        }
        return 0;
    }

    /// Tile levels walked under context c: the order digits (a half digit counts as a whole one)
    /// and the design digits, up to V's 16 base-4 digits.
    constexpr int walk_levels(const element_context& c) const noexcept {
        const int levels = (c.log2_spp + 1) / 2 + log2_floor(resolution_) / 2;
        return levels < 16 ? levels : 16;
    }

    constexpr std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept {
        const int levels = walk_levels(c);
        const std::uint32_t jitter = jitter_.digits(v, provider_context(c, provider_role::jitter));
        return bn_tile_walk(root(c), v, levels) | (jitter & digit_mask(2 * levels, 32));
    }

    /// The walked cell's bits per axis, then the jitter's sample below them (whose leading digits
    /// are its digit map's, so this agrees with digits()).
    constexpr fixed2 sample(std::uint32_t v, const element_context& c) const noexcept {
        const int levels = walk_levels(c);
        const fixed2 fine = jitter_.sample(v, provider_context(c, provider_role::jitter));
        const fixed2 cell = deinterleave(bn_tile_walk(root(c), v, levels));
        return with_bits_below(cell, fine, levels);
    }

private:
    static constexpr unsigned root(const element_context& c) noexcept {
        return NILE_TABLE(data::bn_roots)[c.seed % data::bn_roots.size()];
    }

    std::uint32_t resolution_;
    Jitter jitter_;
};

} // namespace nile::element
