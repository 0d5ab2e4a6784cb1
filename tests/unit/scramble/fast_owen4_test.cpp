// The fast base-4 scrambler's top-digit fix (fast_owen4.hpp): what Vegdahl's hash alone reaches,
// and that the fix changes the top digit only.
#include "nile/scramble/fast_owen4.hpp"

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

namespace {

std::uint32_t vegdahl_only(std::uint32_t v, std::uint32_t seed) {
    return nile::reverse_bits(nile::fast_owen4_reversed(nile::reverse_bits(v), seed));
}

std::uint32_t seed_of(std::uint64_t i) {
    return static_cast<std::uint32_t>(nile::derive_seed(i, 0));
}

/// Images of 0..3 under the map on digit k, packed two bits each; digits before k are taken from v.
std::uint32_t hash_permutation(std::uint32_t seed, std::uint32_t v, int k) {
    const int shift = 30 - 2 * k;
    const std::uint32_t prefix = k == 0 ? 0u : v & ~(~0u >> (2 * k));
    std::uint32_t packed = 0;
    for (std::uint32_t d = 0; d < 4; ++d)
        packed |= ((vegdahl_only(prefix | (d << shift), seed) >> shift) & 3u) << (2 * d);
    return packed;
}

TEST(FastOwen4Scrambler, TheHashAloneReachesOnlyEightMapsOfTheTopDigit) {
    // The coupling step needs the y bit of the digit before, which digit 0 does not have, so its
    // map always decides the x bit first (x' = x ^ s): 2 × 4 maps, never an axis swap.
    std::set<std::uint32_t> maps;
    for (std::uint64_t i = 0; i < 2400; ++i) {
        const std::uint32_t packed = hash_permutation(seed_of(i), 0, 0);
        const std::uint32_t x0 = (packed >> 1) & 1u, x1 = (packed >> 3) & 1u;
        const std::uint32_t x2 = (packed >> 5) & 1u, x3 = (packed >> 7) & 1u;
        EXPECT_TRUE(x0 == x1 && x2 == x3 && x0 != x2) << "the x bit of the image depends on y";
        maps.insert(packed);
    }
    EXPECT_EQ(maps.size(), 8u);
}

TEST(FastOwen4Scrambler, TheHashAloneReachesAllTwentyFourMapsBelowTheTop) {
    for (int k = 1; k < 16; ++k) {
        std::set<std::uint32_t> maps;
        for (std::uint64_t i = 0; i < 2400; ++i)
            maps.insert(hash_permutation(seed_of(i), static_cast<std::uint32_t>(nile::mix64(~i)), k));
        EXPECT_EQ(maps.size(), 24u) << "level " << k;
    }
}

TEST(FastOwen4Scrambler, TheFixChangesTheTopDigitOnly) {
    for (std::uint64_t i = 0; i < 4000; ++i) {
        const std::uint32_t seed = seed_of(i / 8);
        const auto v = static_cast<std::uint32_t>(nile::mix64(i) >> 32);
        EXPECT_EQ(nile::fast_owen4_scrambler{seed}(v)&0x3fffffffu, vegdahl_only(v, seed) & 0x3fffffffu);
    }
}

} // namespace
