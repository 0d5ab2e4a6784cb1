// Base-4 Owen scramblers: the properties the exact (owen4.hpp) and the fast (fast_owen4.hpp) one
// share, then what only the exact one promises (uniform maps, bounded digit counts).
#include "nile/scramble/fast_owen4.hpp"
#include "nile/scramble/owen4.hpp"

#include "nile/core/bits.hpp"
#include "nile/core/gf2_matrix.hpp"
#include "nile/core/hash.hpp"
#include "support/nets.hpp"
#include "support/owen_scramblers.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace {

using nile::test::make_scrambler;

std::uint32_t random_word(std::uint64_t i) {
    return static_cast<std::uint32_t>(nile::mix64(i ^ 0x1b873593u) >> 32);
}

/// The 2D point of a value: x = bits 31, 29, ..., y = bits 30, 28, ... (16 bits each, MSB first).
std::array<std::uint32_t, 2> deinterleave(std::uint32_t v) {
    return {nile::compact_bits(v >> 1) << 16, nile::compact_bits(v) << 16};
}

/// The inverse of deinterleave on the first 16 bits of each coordinate.
std::uint32_t interleave(std::uint32_t x, std::uint32_t y) {
    return static_cast<std::uint32_t>((nile::spread_bits(x >> 16) << 1) | nile::spread_bits(y >> 16));
}

/// The permutation a scrambler applies to digit k of values with v's first k digits, as the images
/// of 0..3 packed two bits each (0b11100100 = identity). Each image is taken with its own random
/// tail: digit k's image must not depend on later digits.
template <class Scrambler>
std::uint32_t digit_permutation(const Scrambler& scramble, std::uint32_t v, int k, std::uint64_t salt) {
    const int shift = 30 - 2 * k;
    const std::uint32_t prefix = k == 0 ? 0u : v & ~(~0u >> (2 * k));
    std::uint32_t packed = 0;
    for (std::uint32_t d = 0; d < 4; ++d) {
        const std::uint32_t tail = shift == 0 ? 0u : random_word(salt * 4 + d) & ((1u << shift) - 1);
        packed |= ((scramble(prefix | (d << shift) | tail) >> shift) & 3u) << (2 * d);
    }
    return packed;
}

template <class Scrambler>
class Base4Owen : public ::testing::Test {};
using base4_scramblers = ::testing::Types<nile::owen4_scrambler, nile::fast_owen4_scrambler>;
TYPED_TEST_SUITE(Base4Owen, base4_scramblers);

TYPED_TEST(Base4Owen, KeepsTheSquareStrata) {
    for (std::uint64_t s = 0; s < 4; ++s) {
        const auto scramble = make_scrambler<TypeParam>(s);
        for (int k = 0; k <= 8; ++k) {
            std::vector<std::array<std::uint32_t, 2>> points;
            const std::uint32_t tail_mask = ~0u >> (2 * k);
            for (std::uint64_t i = 0; i < (std::uint64_t{1} << (2 * k)); ++i) {
                const auto prefix = static_cast<std::uint32_t>(i << (32 - 2 * k));
                points.push_back(deinterleave(scramble(prefix | (random_word(i + s) & tail_mask))));
            }
            EXPECT_TRUE(nile::test::is_stratified_2d(points, k, k)) << "seed " << s << ", k " << k;
        }
    }
}

TYPED_TEST(Base4Owen, LeadingOutputDigitsDependOnlyOnLeadingInputDigits) {
    EXPECT_EQ(nile::test::leading_digit_mismatches<TypeParam>(2, random_word), 0);
}

TYPED_TEST(Base4Owen, IsABijectionOnEightDigitPrefixes) {
    for (std::uint64_t s = 0; s < 4; ++s) {
        const std::uint32_t tail = random_word(s) & 0xffffu;
        EXPECT_EQ(nile::test::distinct_prefix_images(make_scrambler<TypeParam>(s), tail), std::size_t{1} << 16)
            << "seed " << s;
    }
}

TYPED_TEST(Base4Owen, ReachesAllTwentyFourPermutationsAtEveryLevel) {
    for (int k = 0; k < 16; ++k) {
        std::map<std::uint32_t, int> count;
        for (std::uint64_t i = 0; i < 2400; ++i)
            ++count[digit_permutation(make_scrambler<TypeParam>(i), random_word(i), k, i)];
        EXPECT_EQ(count.size(), 24u) << "level " << k;
    }
}

TYPED_TEST(Base4Owen, DistinctNodesGetUnrelatedPermutations) {
    // Keys made of the prefix value alone would give one permutation to the root and every node on
    // the all-zero path, and to prefix "1" at level 1 and "01" at level 2 (pbrt-v4 BlueNoiseSample);
    // keys made of the level alone, one permutation to all nodes of a level (siblings below).
    // Unrelated nodes share their permutation for about 1 seed in 24.
    constexpr int trials = 2400;
    struct node {
        int level;
        std::uint32_t prefix; // the level's leading digits as an integer
    };
    auto at = [](node n) { return n.level == 0 ? 0u : n.prefix << (32 - 2 * n.level); };
    std::vector<std::array<node, 2>> pairs;
    for (int k = 1; k < 16; ++k) pairs.push_back({node{0, 0}, node{k, 0}});
    for (std::uint32_t p = 1; p < 4; ++p) pairs.push_back({node{1, p}, node{2, p}});
    pairs.push_back({node{2, 6}, node{3, 6}});
    for (std::uint32_t p = 1; p < 4; ++p) pairs.push_back({node{1, 0}, node{1, p}});
    pairs.push_back({node{2, 0}, node{2, 15}});
    pairs.push_back({node{5, 100}, node{5, 101}});
    pairs.push_back({node{15, 12345}, node{15, 12346}});
    for (const auto& [a, b] : pairs) {
        int same = 0;
        for (std::uint64_t i = 0; i < trials; ++i) {
            const auto scramble = make_scrambler<TypeParam>(i);
            same += digit_permutation(scramble, at(a), a.level, i) == digit_permutation(scramble, at(b), b.level, i);
        }
        EXPECT_LT(same, 0.15 * trials) << "nodes (" << a.level << ", " << a.prefix << ") and (" << b.level << ", "
                                       << b.prefix << ")";
    }
}

TYPED_TEST(Base4Owen, DifferentSeedsGiveDifferentScrambles) {
    EXPECT_EQ(nile::test::first_seeds_alike<TypeParam>(random_word), "");
}

TYPED_TEST(Base4Owen, MayBreakNonSquareElementaryIntervals) {
    // A characterisation, not a defect: (I, P) nets read as quadrant digits are (0,m,2)-nets, and
    // a per-node axis swap or shear keeps the squares but not the 2^a × 2^b cells with a ≠ b.
    const auto identity = nile::gf2_identity();
    const auto pascal = nile::gf2_pascal<32>();
    for (int m = 2; m <= 8; m += 2) {
        std::vector<std::uint32_t> values;
        for (std::uint64_t n = 0; n < (std::uint64_t{1} << m); ++n)
            values.push_back(interleave(nile::gf2_apply_index(identity, n), nile::gf2_apply_index(pascal, n)));
        auto points_of = [&](auto scramble) {
            std::vector<std::array<std::uint32_t, 2>> points;
            for (std::uint32_t v : values) points.push_back(deinterleave(scramble(v)));
            return points;
        };
        ASSERT_TRUE(nile::test::is_dyadic_02_net(points_of([](std::uint32_t v) { return v; }), m));
        int broken = 0;
        for (std::uint64_t s = 0; s < 64; ++s) {
            const auto points = points_of(make_scrambler<TypeParam>(s));
            EXPECT_TRUE(nile::test::is_stratified_2d(points, m / 2, m / 2)) << "m " << m;
            broken += !nile::test::is_dyadic_02_net(points, m);
        }
        EXPECT_GT(broken, 0) << "m " << m;
    }
}

TEST(Owen4Scrambler, EachNodePermutationIsUniformOverTheTwentyFour) {
    // 2400 (seed, prefix) draws per level: 100 expected per permutation, standard deviation ~10.
    for (int k = 0; k < 16; ++k) {
        std::map<std::uint32_t, int> count;
        for (std::uint64_t i = 0; i < 2400; ++i)
            ++count[digit_permutation(nile::owen4_scrambler{i}, random_word(i), k, i)];
        for (const auto& [permutation, n] : count) {
            EXPECT_GT(n, 50) << "level " << k << ", permutation " << permutation;
            EXPECT_LT(n, 150) << "level " << k << ", permutation " << permutation;
        }
    }
}

TEST(Owen4Scrambler, BoundedDigitCountsScrambleOnlyTheLeadingDigits) {
    for (std::uint64_t i = 0; i < 2000; ++i) {
        const std::uint64_t seed = nile::mix64(i);
        const std::uint32_t v = random_word(i);
        const int digits = static_cast<int>(i % 17);
        const std::uint32_t low = digits == 16 ? 0u : ~0u >> (2 * digits);
        const std::uint32_t bounded = nile::owen4_scramble(v, seed, digits);
        EXPECT_EQ(bounded & low, v & low);
        EXPECT_EQ(bounded & ~low, nile::owen4_scrambler{seed}(v) & ~low);
    }
}

TEST(Owen4Scramblers, ValuesArePinnedAndComputableAtCompileTime) {
    constexpr std::uint32_t exact = nile::owen4_scrambler{7}(0x12345678u);
    constexpr std::uint32_t fast = nile::fast_owen4_scrambler{0x9e3779b9u}(0x12345678u);
    EXPECT_EQ(exact, 0xad8f9a18u);
    EXPECT_EQ(fast, 0xd4241450u);
}

} // namespace
