#include "nile/element/start.hpp"

#include "support/element_harness.hpp"
#include "support/nets.hpp"
#include "support/static_order.hpp"

#include <gtest/gtest.h>

namespace {

static_assert(nile::digit_map<nile::element::start>);

// P1 and P2: a pixel's spp samples (and an aligned block's) take every slice of the level with that
// many slices once; odd m = 2k+1: two per level-k square, in different halves.
TEST(Start, PixelsAndBlocksHitEverySliceOfTheirLevel) {
    const auto holds = [](const std::vector<std::uint32_t>& vs, int m, int bits) {
        const nile::element_context c{m, nile::derive_seed(3, 1)};
        return nile::test::is_level_stratified_2d(nile::test::sample_points(nile::element::start{}, vs, c), bits);
    };
    EXPECT_EQ(nile::test::first_block_failure({.z_seed = 3, .x0 = 8, .y0 = 0, .dim = 1}, holds), "");
}

// P5: the image of each V-interval of level ℓ lies in one level-ℓ slice, bijectively and nested.
// Even ℓ = 2k: the slice is a k-digit square, the leading 2k bits of the digit string. Odd
// ℓ = 2k + 1: the slice is half of a level-k square, along x or y per node, so the two quadrants
// the interval reaches (its next V bit 0 or 1) are axis neighbours, and the sibling interval takes
// the other half of the same square.
TEST(Start, StaticIntervalOrderAtEveryLevel) {
    const nile::element::start e;
    const nile::element_context c{4, 77};
    for (int level = 1; level <= 13; ++level) {
        const int k = level / 2;
        std::vector<bool> taken(std::size_t{1} << level, false);
        for (std::uint32_t interval = 0; interval < (1u << level); ++interval) {
            const std::uint32_t lo = interval << (32 - level), hi = lo | (~0u >> level);
            const std::uint64_t square = nile::test::leading_digits(e.digits(lo, c), 2 * k);
            for (std::uint32_t v : {hi, lo ^ (0x5a5a5a5au >> level)})
                ASSERT_EQ(nile::test::leading_digits(e.digits(v, c), 2 * k), square) << "level " << level;
            if (level % 2 == 0) {
                ASSERT_FALSE(taken[square]) << "level " << level;
                taken[square] = true;
                continue;
            }
            const auto quadrant = [&](std::uint32_t v) { return (e.digits(v, c) >> (30 - 2 * k)) & 3u; };
            const std::uint32_t q0 = quadrant(lo), q1 = quadrant(lo | (1u << (30 - 2 * k)));
            ASSERT_TRUE((q0 ^ q1) == 1u || (q0 ^ q1) == 2u) << "level " << level << ": a diagonal half";
            const std::uint32_t sibling = lo ^ (1u << (31 - 2 * k));
            const std::uint32_t q2 = quadrant(sibling), q3 = quadrant(sibling | (1u << (30 - 2 * k)));
            ASSERT_EQ(q2 ^ q3, q0 ^ q1) << "level " << level << ": siblings split along different axes";
            ASSERT_TRUE(q2 != q0 && q2 != q1 && q3 != q0 && q3 != q1) << "level " << level;
        }
    }
}

// P5 down to the last digit, with the shared checker (every interval to level 10, then samples).
TEST(Start, StaticIntervalOrderDownToTheLastDigit) {
    const nile::element::start e;
    for (std::uint64_t seed : {std::uint64_t{77}, nile::derive_seed(1, 2)}) {
        const nile::element_context c{6, seed};
        EXPECT_EQ(nile::test::first_static_order_failure([&](std::uint32_t v) { return e.digits(v, c); }), "");
    }
}

// The sample lies in the cell its 16 digits name, and its bits below them vary with V.
TEST(Start, SamplesKeepTheirCellAndAreJitteredBelowIt) {
    const nile::element::start e;
    const nile::element_context c{4, nile::derive_seed(9, 1)};
    std::uint32_t below_x = 0, below_y = 0;
    for (std::uint64_t i = 0; i < 1000; ++i) {
        const auto v = static_cast<std::uint32_t>(nile::mix64(i));
        const auto f = e.sample(v, c);
        EXPECT_EQ(nile::interleave(f), e.digits(v, c));
        below_x |= f.x & 0xffffu;
        below_y |= f.y & 0xffffu;
    }
    EXPECT_EQ(below_x, 0xffffu);
    EXPECT_EQ(below_y, 0xffffu);
}

TEST(Start, SeedsGiveDifferentScramblesAndValuesStayBelowOne) {
    const nile::element::start e;
    int differ = 0;
    for (std::uint32_t v = 0; v < 256; ++v) differ += e.digits(v << 24, {2, 1}) != e.digits(v << 24, {2, 2});
    EXPECT_GT(differ, 200);
    const auto f = nile::to_value(e.sample(0xffffffffu, {2, 5}));
    EXPECT_LT(f.x, 1.0f);
    EXPECT_LT(f.y, 1.0f);
}

} // namespace
