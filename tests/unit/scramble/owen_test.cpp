// Base-2 Owen scramblers: the properties the exact (owen.hpp) and the fast (fast_owen.hpp) one
// share, then the statistics only the exact one promises.
#include "nile/scramble/fast_owen.hpp"
#include "nile/scramble/owen.hpp"

#include "nile/core/gf2_matrix.hpp"
#include "nile/core/hash.hpp"
#include "support/nets.hpp"
#include "support/owen_scramblers.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace {

using nile::test::make_scrambler;

std::uint32_t random_word(std::uint64_t i) {
    return static_cast<std::uint32_t>(nile::mix64(i ^ 0x5bd1e995u) >> 32);
}

template <class Scrambler>
class Base2Owen : public ::testing::Test {};
using base2_scramblers = ::testing::Types<nile::owen_scrambler, nile::fast_owen_scrambler>;
TYPED_TEST_SUITE(Base2Owen, base2_scramblers);

TYPED_TEST(Base2Owen, PerAxisScramblingKeepsEveryElementaryIntervalOfIPNets) {
    const auto identity = nile::gf2_identity();
    const auto pascal = nile::gf2_pascal<32>();
    for (std::uint64_t s = 0; s < 4; ++s) {
        const auto scramble_x = make_scrambler<TypeParam>(2 * s);
        const auto scramble_y = make_scrambler<TypeParam>(2 * s + 1);
        for (int m = 0; m <= 12; ++m) {
            // Block 0 is the first 2^m points; the others are aligned blocks at an offset.
            for (std::uint64_t block : {0u, 1u, 7u, 4099u}) {
                std::vector<std::array<std::uint32_t, 2>> points;
                for (std::uint64_t n = block << m; n < (block + 1) << m; ++n)
                    points.push_back(
                        {scramble_x(nile::gf2_apply_index(identity, n)), scramble_y(nile::gf2_apply_index(pascal, n))});
                EXPECT_TRUE(nile::test::is_dyadic_02_net(points, m))
                    << "seed " << s << ", m " << m << ", block " << block;
            }
        }
    }
}

TYPED_TEST(Base2Owen, LeadingOutputBitsDependOnlyOnLeadingInputBits) {
    EXPECT_EQ(nile::test::leading_digit_mismatches<TypeParam>(1, random_word), 0);
}

TYPED_TEST(Base2Owen, IsABijectionOnSixteenBitPrefixes) {
    for (std::uint64_t s = 0; s < 4; ++s) {
        const std::uint32_t tail = random_word(s) & 0xffffu;
        EXPECT_EQ(nile::test::distinct_prefix_images(make_scrambler<TypeParam>(s), tail), std::size_t{1} << 16)
            << "seed " << s;
    }
}

TYPED_TEST(Base2Owen, DifferentSeedsGiveDifferentScrambles) {
    EXPECT_EQ(nile::test::first_seeds_alike<TypeParam>(random_word), "");
}

TYPED_TEST(Base2Owen, TheRootAndTheAllZeroPathNodesFlipIndependently) {
    // Keys without a depth marker make the root and every node on the all-zero path one node.
    constexpr int trials = 4000;
    std::array<int, 32> agree{};
    for (std::uint64_t i = 0; i < trials; ++i) {
        const std::uint32_t image = make_scrambler<TypeParam>(i)(0);
        for (std::size_t b = 1; b < 32; ++b) agree[b] += (image >> 31) == ((image >> (31 - b)) & 1u);
    }
    for (std::size_t b = 1; b < 32; ++b) {
        EXPECT_GT(agree[b], 0.4 * trials) << "depth " << b;
        EXPECT_LT(agree[b], 0.6 * trials) << "depth " << b;
    }
}

TEST(OwenScrambler, NodeFlipsAreUniformAndIndependent) {
    // At every depth b: the coin of a node (input prefix p, all later bits zero, so output bit b is
    // the coin) is fair, and agrees about half the time with its sibling's, its first child's, the
    // same node's under the next seed, and its sibling's under the seed with bit 0 flipped (equal
    // if seeds met the keys unmixed). Seeds are consecutive integers on purpose.
    constexpr int trials = 4096;
    auto near_half = [](int count, int total) { return count > 0.45 * total && count < 0.55 * total; };
    for (int b = 0; b < 31; ++b) {
        int ones = 0, sibling = 0, child = 0, next_seed = 0, crossed = 0;
        for (std::uint64_t i = 0; i < trials; ++i) {
            const std::uint32_t v =
                static_cast<std::uint32_t>((std::uint64_t{random_word(i + 77)} >> (32 - b)) << (32 - b));
            const std::uint32_t bit = 1u << (31 - b);
            const std::uint32_t image = nile::owen_scrambler{i}(v);
            const std::uint32_t flip = image & bit;
            ones += flip != 0;
            child += ((image << 1) & bit) == flip;
            next_seed += (nile::owen_scrambler{i + 1}(v)&bit) == flip;
            if (b > 0) {
                sibling += (nile::owen_scrambler{i}(v ^ (bit << 1)) & bit) == flip;
                crossed += (nile::owen_scrambler{i ^ 1}(v ^ (bit << 1)) & bit) == flip;
            }
        }
        EXPECT_TRUE(near_half(ones, trials)) << "depth " << b << ": " << ones;
        EXPECT_TRUE(near_half(child, trials)) << "depth " << b << ": " << child;
        EXPECT_TRUE(near_half(next_seed, trials)) << "depth " << b << ": " << next_seed;
        if (b > 0) {
            EXPECT_TRUE(near_half(sibling, trials)) << "depth " << b << ": " << sibling;
            EXPECT_TRUE(near_half(crossed, trials)) << "depth " << b << ": " << crossed;
        }
    }
}

TEST(OwenScramblers, ValuesArePinnedAndComputableAtCompileTime) {
    // Every sampler's values follow from these maps: changing them changes every image.
    constexpr std::uint32_t exact = nile::owen_scrambler{7}(0x12345678u);
    constexpr std::uint32_t fast = nile::fast_owen_scrambler{0x9e3779b9u}(0x12345678u);
    EXPECT_EQ(exact, 0x36bd0490u);
    EXPECT_EQ(fast, 0x942414a5u);
}

} // namespace
