#include "nile/element/element.hpp"

#include <gtest/gtest.h>

#include <type_traits>

namespace {

// A provider that complements every digit it is shown (a bijective tree map), which makes visible
// where apply_provider moves and masks digits.
struct complement_digits {
    static constexpr int digit_base = 2;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr std::uint32_t digits(std::uint32_t v, const nile::element_context&) const { return ~v; }
    constexpr nile::fixed1 sample(std::uint32_t v, const nile::element_context& c) const { return {digits(v, c)}; }
};

// Flips each digit iff the previous input digit is 1: keyed by the prefix it sees.
struct prefix_flip {
    static constexpr int digit_base = 2;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr std::uint32_t digits(std::uint32_t v, const nile::element_context&) const { return v ^ (v >> 1); }
    constexpr nile::fixed1 sample(std::uint32_t v, const nile::element_context& c) const { return {digits(v, c)}; }
};

static_assert(nile::digit_map<complement_digits> && nile::dim_element<complement_digits>);
static_assert(nile::dim_element<prefix_flip>);
static_assert(!nile::pair_element<prefix_flip>);

constexpr nile::element_context context{4, 1};

TEST(Element, DigitMaskCoversExactlyTheRange) {
    EXPECT_EQ(nile::digit_mask(0, 4), 0xf0000000u);
    EXPECT_EQ(nile::digit_mask(4, 8), 0x0f000000u);
    EXPECT_EQ(nile::digit_mask(30, 32), 0x00000003u);
    EXPECT_EQ(nile::digit_mask(0, 32), 0xffffffffu);
    EXPECT_EQ(nile::digit_mask(5, 5), 0u);
}

TEST(Element, ProviderReplacesOnlyItsRange) {
    const std::uint32_t v = 0x12345678u;
    EXPECT_EQ(nile::apply_provider(complement_digits{}, v, 8, 16, nile::provider_scope::range, context), 0x12cb5678u);
    EXPECT_EQ(nile::apply_provider(complement_digits{}, v, 8, 16, nile::provider_scope::prefix, context), 0x12cb5678u);
    EXPECT_EQ(nile::apply_provider(complement_digits{}, v, 3, 3, nile::provider_scope::range, context), v);
}

TEST(Element, RangeScopeHidesThePrefixAndPrefixScopeShowsIt) {
    // Digit 8 of v follows a 1 (digit 7 of 0x01...). Range scope: the provider sees digit 8 first,
    // with nothing before it, so it is not flipped; prefix scope: it sees digit 7 and flips it.
    const std::uint32_t v = 0x01800000u;
    EXPECT_EQ(nile::apply_provider(prefix_flip{}, v, 8, 9, nile::provider_scope::range, context), v);
    EXPECT_EQ(nile::apply_provider(prefix_flip{}, v, 8, 9, nile::provider_scope::prefix, context), 0x01000000u);
}

TEST(Element, InterleavingPutsTheXBitFirstInEachDigit) {
    // Digits 0b10 (x = 1, y = 0) then 0b01 (x = 0, y = 1): x = .10, y = .01.
    const auto p = nile::deinterleave(0x90000000u);
    EXPECT_EQ(p.x, 0x80000000u);
    EXPECT_EQ(p.y, 0x40000000u);
    EXPECT_EQ(nile::interleave(p), 0x90000000u);
    for (std::uint32_t v : {0u, 0xffffffffu, 0xdeadbeefu, 0x12345678u})
        EXPECT_EQ(nile::interleave(nile::deinterleave(v)), v);
}

// Both splits only move bits (the byte tables' entries for one byte's bits are disjoint, so OR is
// XOR and the maps are linear), so the images of single bits prove them: digit k's x bit to x's
// bit 31 - k, its y bit to y's.
TEST(Element, DeinterleavingSendsEachDigitsBitsToItsAxis) {
    for (int k = 0; k < 16; ++k) {
        const nile::fixed2 x{std::uint32_t{1} << (31 - k), 0}, y{0, std::uint32_t{1} << (31 - k)};
        EXPECT_EQ(nile::deinterleave(std::uint32_t{1} << (31 - 2 * k)), x) << k;
        EXPECT_EQ(nile::deinterleave(std::uint32_t{1} << (30 - 2 * k)), y) << k;
        EXPECT_EQ(nile::deinterleave_reversed(std::uint32_t{1} << (2 * k)), x) << k;
        EXPECT_EQ(nile::deinterleave_reversed(std::uint32_t{1} << (2 * k + 1)), y) << k;
    }
    static_assert(nile::deinterleave_reversed(0x12345678u) == nile::deinterleave(nile::reverse_bits(0x12345678u)),
                  "usable in constant expressions");
}

TEST(Element, ProviderSeedsFollowTheRolePath) {
    const auto order = nile::provider_context(context, nile::provider_role::order);
    const auto jitter = nile::provider_context(context, nile::provider_role::jitter);
    EXPECT_NE(order.seed, jitter.seed);
    EXPECT_NE(order.seed, context.seed);
    EXPECT_EQ(order.log2_spp, context.log2_spp);
    EXPECT_NE(nile::provider_context(order, nile::provider_role::order).seed, order.seed);
}

// A sampler passes each element its providers' seeds, derived once; a provider's context must be
// the one it would derive itself, role by role, and the seeds stop at the first level.
TEST(Element, KeptProviderSeedsAreTheDerivedOnes) {
    const nile::provider_seeds kept = nile::provider_seeds_of(context.seed);
    const nile::element_context with_kept{context.log2_spp, context.seed, &kept};
    for (const auto role : {nile::provider_role::order, nile::provider_role::sequence, nile::provider_role::jitter}) {
        const auto derived = nile::provider_context(context, role);
        const auto from_kept = nile::provider_context(with_kept, role);
        EXPECT_EQ(from_kept.seed, derived.seed) << static_cast<int>(role);
        EXPECT_EQ(from_kept.log2_spp, derived.log2_spp);
        EXPECT_EQ(from_kept.providers, nullptr);
        EXPECT_EQ(nile::provider_context(from_kept, role).seed, nile::provider_context(derived, role).seed);
    }
    // A context's seed cannot be changed apart from its kept providers: another seed needs a new
    // context, whose providers are derived.
    static_assert(!std::is_assignable_v<decltype((with_kept.seed)), std::uint64_t>);
    static_assert(!std::is_copy_assignable_v<nile::element_context>);
}

TEST(Element, FixedValuesConvertThroughTheOneFloatConversion) {
    EXPECT_EQ(nile::to_value(nile::fixed2{0xffffffffu, 0}), (nile::value2{nile::max_unit_float, 0.0f}));
    EXPECT_EQ(nile::to_value(nile::value2{0.25f, -0.5f}), (nile::value2{0.25f, -0.5f}));
}

} // namespace
