#include "nile/element/cmj.hpp"

#include "nile/element/jg.hpp"

#include "support/digit_samples.hpp"
#include "support/element_harness.hpp"
#include "support/nets.hpp"
#include "support/static_order.hpp"

#include <gtest/gtest.h>

#include <set>
#include <type_traits>

namespace {

// Complements every base-4 digit (d -> 3 - d at every node): a bijective tree map that is not a
// scramble, so the test sees which digits each provider is handed.
struct complement_digits {
    static constexpr int digit_base = 4;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr std::uint32_t digits(std::uint32_t v, const nile::element_context&) const noexcept { return ~v; }
    constexpr nile::fixed2 sample(std::uint32_t v, const nile::element_context&) const noexcept {
        return nile::deinterleave(~v);
    }
};

static_assert(nile::digit_map<complement_digits> &&
              complement_digits::order != nile::order_proof::violated); // a provider has static order
static_assert(nile::digit_map<nile::element::cmj<>>);
static_assert(std::is_trivially_copyable_v<nile::element::cmj<>>);

nile::element_context context(int m) {
    return {m, nile::derive_seed(5, 3)};
}

using nile::test::sample_points;

template <class E>
class Cmj : public testing::Test {};
// The default, complemented digits in every role, and a deep nest whose jitter is a JG.
using cmj_variants =
    testing::Types<nile::element::cmj<>, nile::element::cmj<complement_digits, complement_digits, complement_digits>,
                   nile::element::cmj<nile::element::start, nile::element::start, nile::element::jg<>>>;
TYPED_TEST_SUITE(Cmj, cmj_variants);

// A pixel's N = 2^m samples: one in each column and each row of the fine N × N grid (N-rooks), one
// in each stratum (n × n; odd m: 2^(k+1) columns × 2^k rows), and with π = bit reversal a
// (0,m,2)-net.
TYPED_TEST(Cmj, EveryPixelIsNRooksAndStratified) {
    for (int m : {0, 1, 2, 3, 4, 5, 6, 8}) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 3};
        for (std::uint32_t pixel = 0; pixel < 16; ++pixel) {
            const auto p = sample_points(TypeParam{}, nile::test::pixel_v(z, pixel % 4 + 4, pixel / 4, 3), context(m));
            EXPECT_TRUE(nile::test::is_stratified_2d(p, m, 0)) << "columns, m " << m << " pixel " << pixel;
            EXPECT_TRUE(nile::test::is_stratified_2d(p, 0, m)) << "rows, m " << m << " pixel " << pixel;
            EXPECT_TRUE(nile::test::is_stratified_2d(p, (m + 1) / 2, m / 2)) << "strata, m " << m << " pixel " << pixel;
            EXPECT_TRUE(nile::test::is_dyadic_02_net(p, m)) << "m " << m << " pixel " << pixel;
        }
    }
}

// The codes of an aligned block of 2^ceil(m/2) × 2^ceil(m/2) pixels run through all values, so the
// union fills the fine N × N grid once (odd m: twice, in different quadrants of each cell).
TYPED_TEST(Cmj, ABlockOfPixelsFillsTheFineGrid) {
    for (int m : {0, 1, 2, 3, 4, 5, 6, 8}) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 3};
        const std::uint32_t side = 1u << (m + 1) / 2;
        const auto p = sample_points(TypeParam{}, nile::test::block_v(z, 0, 0, side, 3), context(m));
        EXPECT_TRUE(nile::test::is_stratified_2d(p, m, m, m % 2 ? 2 : 1)) << "m " << m;
        if (m % 2) {
            for (std::size_t count : nile::test::cell_counts(p, m + 1, m + 1)) EXPECT_LE(count, 1u) << "m " << m;
        }
    }
}

// P1 and P2: a pixel's samples (and an aligned block's) take every slice of their level once; odd
// m = 2k+1: two per level-k square, in different quadrants.
TYPED_TEST(Cmj, PixelsAndBlocksHitEverySliceOfTheirLevel) {
    const auto holds = [](const std::vector<std::uint32_t>& vs, int m, int bits) {
        return nile::test::is_level_stratified_2d(sample_points(TypeParam{}, vs, context(m)), bits);
    };
    EXPECT_EQ(nile::test::first_block_failure({.z_seed = 3, .x0 = 8, .y0 = 8, .dim = 3}, holds), "");
}

// P5 with the providers, at every spp the bit budget allows.
TYPED_TEST(Cmj, StaticIntervalOrderAtEveryLevel) {
    EXPECT_EQ(nile::test::first_static_order_failure_up_to_m(TypeParam{}, context, 16), "");
}

TYPED_TEST(Cmj, SamplesLieInTheSlicesOfTheirDigitsAndBelowOne) {
    EXPECT_EQ(nile::test::first_sample_off_its_digits(TypeParam{}, context, {0, 3, 4, 16}), "");
}

// The jitter is keyed by the full prefix, order digits included, so each sample of a pixel sits
// at its own place in its fine cell (unlike Kensler's CMJ, whose offsets are shared).
TEST(Cmj, SamplesOfAPixelGetTheirOwnJitter) {
    for (int m : {2, 5, 8}) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 3};
        const std::uint32_t in_cell = ~0u >> m;
        std::set<std::uint32_t> x_places, y_places;
        for (const auto& s : sample_points(nile::element::cmj<>{}, nile::test::pixel_v(z, 1, 2, 3), context(m))) {
            x_places.insert(s[0] & in_cell);
            y_places.insert(s[1] & in_cell);
        }
        EXPECT_EQ(x_places.size(), std::size_t{1} << m) << "m " << m;
        EXPECT_EQ(y_places.size(), std::size_t{1} << m) << "m " << m;
    }
}

// Providers change the samples (and keep the properties above).
TEST(Cmj, ProvidersChangeTheSamples) {
    const nile::zindex z{nile::image{16, 16}, 16, 3};
    const auto vs = nile::test::block_v(z, 0, 0, 2, 3);
    const auto base = sample_points(nile::element::cmj<>{}, vs, context(4));
    const auto complemented =
        sample_points(nile::element::cmj<complement_digits, complement_digits, complement_digits>{}, vs, context(4));
    const auto nested = sample_points(
        nile::element::cmj<nile::element::start, nile::element::start, nile::element::jg<>>{}, vs, context(4));
    int differ_complemented = 0, differ_nested = 0;
    for (std::size_t i = 0; i < vs.size(); ++i) {
        differ_complemented += base[i] != complemented[i];
        differ_nested += base[i] != nested[i];
    }
    EXPECT_GT(differ_complemented, 56);
    EXPECT_GT(differ_nested, 56);
}

} // namespace
