// Correlated multi-jitter made modular by XOR codes, CMJ (DESIGN §4; paper §4.3 after Kensler 2013;
// notes/elements.md §5.2, §8): the order digits pick a stratum (i, j) of the pixel's n × n grid
// (N = n² = 2^m samples), the next m digits a code (c_x, c_y), and the sample's fine cell in the
// N × N grid is (i·n + (π(j) ⊕ c_x), j·n + (π(i) ⊕ c_y)). A pixel's code is fixed, so its samples
// are N-rooks; an aligned block of n × n pixels takes every code once and fills the fine grid.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/element/element.hpp"
#include "nile/element/start.hpp"

#include <cstdint>

namespace nile::element {

/// π is bit reversal: then the fine digits of y (x) hold the digits of i (j) that the strata do
/// not fix, so each pixel's set is also a (0,m,2)-net (Kensler's random π is not). Odd m = 2k + 1:
/// the strata are 2^(k+1) columns × 2^k rows (the odd level splits along x), c_x has k bits and
/// c_y k + 1, and an aligned block of 4^(k+1) pixels fills the fine grid twice.
///
/// Needs 2·log2_spp <= 32 (the bit budget: order plus code digits). Providers, each on whole
/// base-4 digits: `order` on the order digits and `sequence` on the code digits (range scope),
/// `jitter` after them (prefix scope; it must sample the unit square, fixed2). At odd m the digit
/// that holds the last order bit and the first code bit is shifted by a digit keyed by seed and
/// level only, so that neither provider reads across the border between its digits and the next.
template <digit_map Order = default_provider, digit_map Sequence = default_provider,
          digit_map Jitter = default_provider>
struct cmj {
    static constexpr int digit_base = 4;
    static constexpr order_proof order = order_proof::by_construction;
    static constexpr spec::element_declaration spec_entry{
        .name = "cmj",
        .role_mask = spec::roles({spec::role::order, spec::role::sequence, spec::role::jitter}),
        .design = spec::design_rule::order_digit_count};
    template <class O, class S, class J>
    using with_providers = cmj<O, S, J>;

    [[no_unique_address]] Order order_provider{};
    [[no_unique_address]] Sequence sequence_provider{};
    [[no_unique_address]] Jitter jitter_provider{};

    /// The fine cell's digits, then the jitter: the stratum, then the code XOR a constant of the
    /// stratum (a bijective refinement at every level), then the jitter provider's digits.
    constexpr std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept {
        const std::uint32_t w = apply_provider(jitter_provider, coded(v, c, shared(v, c)), 2 * c.log2_spp, 32,
                                               provider_scope::prefix, provider_context(c, provider_role::jitter));
        return w ^ code_offset(w, c.log2_spp);
    }

    /// The pixel's code (pixel_sharing): its digits [m + m mod 2, 2m) scrambled by the sequence
    /// provider, the rest zero. The provider sees those digits alone (range scope), and they
    /// follow the order digits, so the code is common to the pixel.
    using shared_part = std::uint32_t;

    constexpr std::uint32_t shared(std::uint32_t v, const element_context& c) const noexcept {
        const int m = c.log2_spp;
        return apply_provider(sequence_provider, v, m + m % 2, 2 * m, provider_scope::range,
                              provider_context(c, provider_role::sequence)) &
               code_mask(m);
    }

    constexpr fixed2 sample(std::uint32_t v, const element_context& c, std::uint32_t code) const noexcept {
        const std::uint32_t w = coded(v, c, code);
        const fixed2 cell = deinterleave(leading_bits(w ^ code_offset(w, c.log2_spp), 2 * c.log2_spp));
        const fixed2 jitter = jitter_provider.sample(w, provider_context(c, provider_role::jitter));
        return with_bits_below(cell, jitter, c.log2_spp);
    }

    constexpr fixed2 sample(std::uint32_t v, const element_context& c) const noexcept {
        return sample(v, c, shared(v, c));
    }

private:
    /// The binary digits the sequence provider scrambles.
    static constexpr std::uint32_t code_mask(int m) noexcept { return digit_mask(m + m % 2, 2 * m); }

    /// V with its order digits scrambled by the order provider and its code digits replaced by
    /// the pixel's code. The order provider and the odd-m digit stay below digit m + m mod 2.
    constexpr std::uint32_t coded(std::uint32_t v, const element_context& c, std::uint32_t code) const noexcept {
        const int m = c.log2_spp;
        const int full = m & ~1;
        const element_context order_context = provider_context(c, provider_role::order);
        std::uint32_t w = apply_provider(order_provider, v, 0, full, provider_scope::range, order_context);
        if (m % 2 != 0) {
            const auto hash = hash_words({order_context.seed, static_cast<std::uint64_t>(full / 2)});
            w ^= (static_cast<std::uint32_t>(hash) & 3u) << (30 - full);
        }
        return (w & ~code_mask(m)) | code;
    }

    /// (π(j), π(i)) at the code's place, digits [m, 2m) of the output: x's bits after the
    /// ⌈m/2⌉ bits of i, y's bits after the ⌊m/2⌋ bits of j. That is the order digits' m bits
    /// reversed as one string: x_0 y_0 x_1 y_1 ... reversed reads ... y_1 x_1 y_0 x_0, each axis's
    /// bits reversed and moved to the other axis, and at odd m the lone x bit lands on the first y
    /// position of the code, as the axes' alternation requires.
    static constexpr std::uint32_t code_offset(std::uint32_t w, int m) noexcept {
        return m == 0 ? 0u : reverse_bits(leading_bits(w, m)) << (32 - 2 * m);
    }
};

} // namespace nile::element
