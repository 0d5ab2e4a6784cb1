// The Z-index's scramble as a scrambler of its own (zindex_scramble.hpp): a nested permutation of
// a pass's codes, whose bands compose, whose prefix table is what it does to the top sample bits,
// and whose identity form is Morton order. zindex_test.cpp checks the Z-index built on it.
#include "nile/scramble/zindex_scramble.hpp"

#include "nile/core/bits.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

namespace {

struct pass_shape {
    int log2_spp;
    int log2_resolution;
    int bits() const { return 2 * log2_resolution + log2_spp; }
};

// Odd and even log2 spp (the lone bit), no pixel bits, and spp 1.
constexpr pass_shape shapes[] = {{0, 2}, {1, 2}, {2, 1}, {3, 2}, {4, 1}, {5, 1}, {6, 0}};
constexpr std::uint64_t key = 0x9e3779b97f4a7c15ull;

TEST(ZindexScramble, PermutesEveryPassAndKeepsEveryAlignedBlock) {
    for (const pass_shape p : shapes) {
        const nile::zindex_scramble scramble{p.log2_spp, p.bits(), false};
        const std::uint64_t codes = std::uint64_t{1} << p.bits();
        std::set<std::uint64_t> images;
        bool moved = false;
        for (std::uint64_t z = 0; z < codes; ++z) {
            const std::uint64_t out = scramble(z, key, 0, p.bits());
            images.insert(out);
            moved = moved || out != z;
            // A nested scramble: the digits above any digit boundary depend on those digits alone,
            // so every aligned block of codes (a pixel, a block of pixels) maps onto one.
            for (int low = p.log2_spp & 1; low <= p.bits(); low += 2)
                ASSERT_EQ(out >> low, scramble(z & ~nile::low_mask(low), key, 0, p.bits()) >> low)
                    << "log2 spp " << p.log2_spp << ", code " << z << ", above bit " << low;
        }
        EXPECT_EQ(images.size(), codes) << "log2 spp " << p.log2_spp;
        EXPECT_TRUE(moved || codes == 1) << "log2 spp " << p.log2_spp;
    }
}

TEST(ZindexScramble, BandsComposeIntoTheWholeScramble) {
    for (const pass_shape p : shapes) {
        const nile::zindex_scramble scramble{p.log2_spp, p.bits(), false};
        for (std::uint64_t z = 0; z < (std::uint64_t{1} << p.bits()); ++z) {
            const std::uint64_t pixel = scramble(z, key, p.log2_spp, p.bits());
            const std::uint64_t sample = scramble(z, key, 0, p.log2_spp);
            ASSERT_EQ(pixel | sample, scramble(z, key, 0, p.bits())) << "log2 spp " << p.log2_spp << ", code " << z;
        }
    }
}

TEST(ZindexScramble, PrefixTableHoldsTheScrambledTopSampleBits) {
    for (const pass_shape p : shapes) {
        const nile::zindex_scramble scramble{p.log2_spp, p.bits(), false};
        const int top = scramble.top_bits(), below = p.log2_spp - top;
        for (std::uint64_t morton = 0; morton < (std::uint64_t{1} << (2 * p.log2_resolution)); ++morton) {
            const std::uint64_t table = scramble.prefix_table(morton, key);
            for (std::uint64_t t = 0; t < (std::uint64_t{1} << top); ++t) {
                const std::uint64_t z = (morton << p.log2_spp) | (t << below);
                ASSERT_EQ((table >> (4 * t)) & 15u, scramble(z, key, below, p.log2_spp) >> below)
                    << "log2 spp " << p.log2_spp << ", pixel " << morton << ", prefix " << t;
            }
        }
    }
}

TEST(ZindexScramble, IdentityIsMortonOrder) {
    const nile::zindex_scramble identity{3, 7, true};
    for (std::uint64_t z = 0; z < 128; ++z) EXPECT_EQ(identity(z, key, 0, 7), z);
    EXPECT_EQ(identity(0x7f, key, 3, 7), 0x78u);
    EXPECT_EQ(identity.prefix_table(5, key), 0x76543210u);
}

} // namespace
