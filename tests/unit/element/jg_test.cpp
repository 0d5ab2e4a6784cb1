#include "nile/element/jg.hpp"

#include "nile/element/cmj.hpp"

#include "support/digit_samples.hpp"
#include "support/element_harness.hpp"
#include "support/nets.hpp"
#include "support/static_order.hpp"

#include <gtest/gtest.h>

#include <set>
#include <type_traits>
#include <utility>

namespace {

using points2 = std::vector<std::array<std::uint32_t, 2>>;

// The paper's plain element (§4.2): no scramble, so the order digits are the Morton code itself
// and the offset is V's later digits as they are.
struct morton_digits {
    static constexpr int digit_base = 4;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr std::uint32_t digits(std::uint32_t v, const nile::element_context&) const noexcept { return v; }
    constexpr nile::fixed2 sample(std::uint32_t v, const nile::element_context&) const noexcept {
        return nile::deinterleave(v);
    }
};

static_assert(nile::digit_map<morton_digits> &&
              morton_digits::order != nile::order_proof::violated); // a provider has static order
static_assert(nile::digit_map<nile::element::jg<>>);
static_assert(std::is_trivially_copyable_v<nile::element::jg<>>);

nile::element_context context(int m) {
    return {m, nile::derive_seed(3, 2)};
}

using nile::test::sample_points;

// A jittered grid: every sample is its cell of the 2^g × 2^g grid (g = ceil(m/2)) plus one common
// offset, and the cells are distinct; at odd m they are the cells of one colour of the
// checkerboard, so the set is a quincunx lattice.
testing::AssertionResult is_jittered_grid(const points2& p, int m) {
    const int g = (m + 1) / 2;
    const std::uint32_t offset_mask = ~0u >> g;
    std::set<std::pair<std::uint64_t, std::uint64_t>> cells;
    for (const auto& s : p) {
        if ((s[0] & offset_mask) != (p[0][0] & offset_mask) || (s[1] & offset_mask) != (p[0][1] & offset_mask))
            return testing::AssertionFailure() << "the offset differs between samples";
        const std::uint64_t cx = nile::test::leading_digits(s[0], g), cy = nile::test::leading_digits(s[1], g);
        if (m % 2 != 0 &&
            (cx + cy) % 2 != (nile::test::leading_digits(p[0][0], g) + nile::test::leading_digits(p[0][1], g)) % 2)
            return testing::AssertionFailure() << "the cells are not one colour of the checkerboard";
        if (!cells.insert({cx, cy}).second) return testing::AssertionFailure() << "two samples share a cell";
    }
    return p.size() == std::size_t{1} << m ? testing::AssertionSuccess()
                                           : testing::AssertionFailure() << "not 2^m samples";
}

template <class E>
class Jg : public testing::Test {};
// The default, the unscrambled element, and a deep nest whose jitter is itself an element.
using jg_variants = testing::Types<nile::element::jg<>, nile::element::jg<morton_digits, morton_digits>,
                                   nile::element::jg<nile::element::start, nile::element::cmj<>>>;
TYPED_TEST_SUITE(Jg, jg_variants);

TYPED_TEST(Jg, EveryPixelIsAJitteredGridWithOneOffset) {
    for (int m : {0, 1, 2, 3, 4, 5, 6, 8}) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 3};
        for (std::uint32_t pixel = 0; pixel < 16; ++pixel) {
            const auto p = sample_points(TypeParam{}, nile::test::pixel_v(z, pixel % 4, pixel / 4 + 3, 2), context(m));
            EXPECT_TRUE(is_jittered_grid(p, m)) << "m " << m << " pixel " << pixel;
        }
    }
}

// The jitter is hashed from the digits the pixel shares, not taken from V's deep digits (constant
// over the image): different pixels get different lattices, told apart by where their samples
// sit in the strata of level floor(m/2) (one place at even m, two at odd m).
TYPED_TEST(Jg, PixelsGetDifferentLattices) {
    for (int m : {2, 5}) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 3};
        const std::uint32_t in_stratum = ~0u >> (m / 2);
        std::set<std::set<std::pair<std::uint32_t, std::uint32_t>>> lattices;
        for (std::uint32_t pixel = 0; pixel < 64; ++pixel) {
            std::set<std::pair<std::uint32_t, std::uint32_t>> places;
            const auto vs = nile::test::pixel_v(z, pixel % 8, pixel / 8, 2);
            for (const auto& s : sample_points(TypeParam{}, vs, context(m)))
                places.insert({s[0] & in_stratum, s[1] & in_stratum});
            EXPECT_EQ(places.size(), m % 2 != 0 ? 2u : 1u) << "m " << m;
            lattices.insert(places);
        }
        EXPECT_EQ(lattices.size(), 64u) << "m " << m;
    }
}

// P1 and P2: a pixel's samples (and an aligned block's) take every slice of their level once; odd
// m = 2k+1: two per level-k square, in different quadrants.
TYPED_TEST(Jg, PixelsAndBlocksHitEverySliceOfTheirLevel) {
    const auto holds = [](const std::vector<std::uint32_t>& vs, int m, int bits) {
        return nile::test::is_level_stratified_2d(sample_points(TypeParam{}, vs, context(m)), bits);
    };
    EXPECT_EQ(nile::test::first_block_failure({.z_seed = 3, .x0 = 8, .y0 = 0, .dim = 2}, holds), "");
}

// P5 with the providers, at every spp: the strata, the Bayer digit and the offset are each a
// bijective tree map on their digits.
TYPED_TEST(Jg, StaticIntervalOrderAtEveryLevel) {
    EXPECT_EQ(nile::test::first_static_order_failure_up_to_m(TypeParam{}, context, 9), "");
}

TYPED_TEST(Jg, SamplesLieInTheSlicesOfTheirDigitsAndBelowOne) {
    EXPECT_EQ(nile::test::first_sample_off_its_digits(TypeParam{}, context, {0, 3, 4}), "");
}

// Providers change the samples (and keep the properties above).
TEST(Jg, ProvidersChangeTheSamples) {
    const nile::zindex z{nile::image{16, 16}, 16, 3};
    const auto vs = nile::test::block_v(z, 0, 0, 2, 2);
    const auto base = sample_points(nile::element::jg<>{}, vs, context(4));
    const auto plain = sample_points(nile::element::jg<morton_digits, morton_digits>{}, vs, context(4));
    const auto nested = sample_points(nile::element::jg<nile::element::start, nile::element::cmj<>>{}, vs, context(4));
    int differ_plain = 0, differ_nested = 0;
    for (std::size_t i = 0; i < vs.size(); ++i) {
        differ_plain += base[i] != plain[i];
        differ_nested += base[i] != nested[i];
    }
    EXPECT_GT(differ_plain, 56);
    EXPECT_GT(differ_nested, 56);
}

// At odd m the half digit's map depends on seed and level only; different seeds pick different
// maps, so the pixel's diagonal is not the same for every seed.
TEST(Jg, TheBayerDigitDependsOnTheSeed) {
    const nile::element::jg<morton_digits, morton_digits> e;
    std::set<std::uint32_t> maps;
    for (std::uint64_t seed = 0; seed < 64; ++seed) {
        std::uint32_t table = 0;
        for (std::uint32_t digit = 0; digit < 4; ++digit) table = table << 2 | e.digits(digit << 30, {1, seed}) >> 30;
        maps.insert(table);
    }
    EXPECT_EQ(maps.size(), 8u);
}

} // namespace
