#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/element/element.hpp"

#include <gtest/gtest.h>

#include <array>
#include <set>

namespace {

TEST(Hash, MixersAreInjectiveOnASample) {
    std::set<std::uint64_t> seen64;
    std::set<std::uint32_t> seen32;
    for (std::uint32_t i = 0; i < 100000; ++i) {
        seen64.insert(nile::mix64(i));
        seen32.insert(nile::mix32(i));
    }
    EXPECT_EQ(seen64.size(), 100000u);
    EXPECT_EQ(seen32.size(), 100000u);
}

TEST(Hash, SingleBitFlipsAvalanche) {
    // Flipping one input bit flips about half of the output bits, on average over many inputs.
    for (int bit = 0; bit < 64; ++bit) {
        double flipped = 0;
        for (std::uint64_t i = 0; i < 2000; ++i) {
            const std::uint64_t v = nile::mix64(i * 0x9e3779b97f4a7c15ull);
            flipped += nile::popcount(nile::mix64(v) ^ nile::mix64(v ^ (1ull << bit)));
        }
        EXPECT_NEAR(flipped / 2000, 32.0, 1.0) << "input bit " << bit;
    }
}

// Every element seed (seed, dimension) and every provider seed below it (one role per level, two
// levels deep, as provider_context extends them) is distinct.
TEST(Hash, DeriveSeedSeparatesSeedsDimensionsAndRoles) {
    std::set<std::uint64_t> seen;
    constexpr std::array roles{nile::provider_role::order, nile::provider_role::sequence, nile::provider_role::jitter};
    for (std::uint64_t seed = 0; seed < 8; ++seed)
        for (std::uint64_t dim = 0; dim < 256; ++dim) {
            const nile::element_context element{4, nile::derive_seed(seed, dim)};
            seen.insert(element.seed);
            for (auto outer : roles) {
                const nile::element_context provider = nile::provider_context(element, outer);
                seen.insert(provider.seed);
                for (auto inner : roles) seen.insert(nile::provider_context(provider, inner).seed);
            }
        }
    EXPECT_EQ(seen.size(), 8u * 256u * (1u + 3u + 9u));
    EXPECT_NE(nile::hash_words({1}), nile::hash_words({1, 0}));
    EXPECT_NE(nile::hash_words({1, 2}), nile::hash_words({2, 1}));
}

} // namespace
