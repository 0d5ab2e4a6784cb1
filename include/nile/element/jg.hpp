// Jittered grid, JG (DESIGN §4; paper §4.2 after Ramamoorthi et al. 2012; notes/elements.md §5.1,
// §8): the order digits, read as a Morton code, pick a stratum of the pixel's grid, and one offset
// shared by the pixel places a sample in every stratum, so each pixel gets a jittered grid, a
// lattice. The offset may depend only on the digits after the order digits, which the pixel's
// samples share. Odd m: Bayer's map puts each stratum's two samples on the same diagonal (a quincunx).
#pragma once

#include "nile/core/hash.hpp"
#include "nile/element/element.hpp"
#include "nile/element/start.hpp"
#include "nile/scramble/agl2.hpp"

#include <array>
#include <cstdint>

namespace nile::element {

/// Needs log2_spp <= 30. Providers: `order` scrambles the whole base-4 order digits (range scope),
/// `jitter` supplies the offset from the digits after the strata (range scope) and must sample
/// the unit square (fixed2).
template <digit_map Order = default_provider, digit_map Jitter = default_provider>
struct jg {
    static constexpr int digit_base = 4;
    static constexpr order_proof order = order_proof::by_construction;
    static constexpr spec::element_declaration spec_entry{
        .name = "jg", .role_mask = spec::roles({spec::role::order, spec::role::jitter})};
    template <class O, class J>
    using with_providers = jg<O, J>;

    [[no_unique_address]] Order order_provider{};
    [[no_unique_address]] Jitter jitter_provider{};

    /// The stratum's digits, then the offset's digits: a bijective tree map, each part one.
    constexpr std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept {
        const int bits = strata_bits(c.log2_spp);
        return apply_provider(jitter_provider, stratum(v, c) | (v & ~leading_bits(~0u, bits)), bits, 32,
                              provider_scope::range, provider_context(c, provider_role::jitter));
    }

    /// The pixel's offset (pixel_sharing): the jitter provider's sample of the digits after the
    /// strata, which start at or after the order digits.
    using shared_part = fixed2;

    constexpr fixed2 shared(std::uint32_t v, const element_context& c) const noexcept {
        return jitter_provider.sample(v << strata_bits(c.log2_spp), provider_context(c, provider_role::jitter));
    }

    constexpr fixed2 sample(std::uint32_t v, const element_context& c, const fixed2& offset) const noexcept {
        const int bits = strata_bits(c.log2_spp);
        const fixed2 cell = deinterleave(stratum(v, c));
        return {cell.x | (offset.x >> (bits / 2)), cell.y | (offset.y >> (bits / 2))};
    }

    constexpr fixed2 sample(std::uint32_t v, const element_context& c) const noexcept {
        return sample(v, c, shared(v, c));
    }

private:
    /// The binary digits that place a sample's grid cell: the order digits, rounded up to whole
    /// base-4 digits (at odd m the cell is a quadrant of a stratum).
    static constexpr int strata_bits(int log2_spp) noexcept { return (log2_spp + 1) & ~1; }

    /// The first strata_bits digits of the output, the rest zero.
    constexpr std::uint32_t stratum(std::uint32_t v, const element_context& c) const noexcept {
        const int full = c.log2_spp & ~1;
        const element_context order_context = provider_context(c, provider_role::order);
        std::uint32_t cell =
            leading_bits(apply_provider(order_provider, v, 0, full, provider_scope::range, order_context), full);
        if (c.log2_spp % 2 != 0) {
            const int shift = 30 - full;
            cell |= bayer_digit((v >> shift) & 3u, order_context.seed, full / 2) << shift;
        }
        return cell;
    }

    /// Base-4 digit `level` at odd m: the half digit (its first bit) with the first post-order bit.
    /// Its map is one of the Bayer-type affine maps, the half digit moving along the diagonal,
    /// keyed by seed and level only: every stratum gets the same map, so the pixel's two samples
    /// per stratum keep one common offset (a per-node map would break the lattice). The maps are
    /// half-preserving, so the odd level still splits each square into axis-aligned halves.
    static constexpr std::uint32_t bayer_digit(std::uint32_t digit, std::uint64_t seed, int level) noexcept {
        static_assert(gl2_basis_images[2] == std::array<std::uint32_t, 2>{0b11, 0b01} &&
                          gl2_basis_images[5] == std::array<std::uint32_t, 2>{0b11, 0b10},
                      "matrices 2 and 5 send the half digit to the diagonal (5 is Bayer's [[0,2],[3,1]])");
        const auto hash = static_cast<std::uint32_t>(hash_words({seed, static_cast<std::uint64_t>(level)}));
        const std::uint32_t matrix = (hash & 1u) != 0 ? 5u : 2u;
        return agl2_apply(matrix * 4u + ((hash >> 1) & 3u), digit);
    }
};

} // namespace nile::element
