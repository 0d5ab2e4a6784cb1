#include "nile/sampler/dynamic_sampler.hpp"
#include "nile/sampler/sampler.hpp"

#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace {

using demo = nile::sampler<R"nile(sampler demo {
  spp 16; seed 3;
  dim 0 = start as light;
  dim 1 = start;
  dims 16..19 = start as bounce;
})nile">;

std::array<std::uint32_t, 2> fixed(nile::value2 v) {
    return {static_cast<std::uint32_t>(static_cast<double>(v.x) * 0x1p32),
            static_cast<std::uint32_t>(static_cast<double>(v.y) * 0x1p32)};
}

TEST(TypedSampler, SettingsComeFromTheSpecAndCanBeReplaced) {
    const demo s{nile::image{8, 8}};
    EXPECT_EQ(s.spp(), 16u);
    EXPECT_EQ(s.seed(), 3u);
    const demo t{nile::image{8, 8}, 9, nile::samples_per_pixel{64}};
    EXPECT_EQ(t.spp(), 64u);
    EXPECT_EQ(t.seed(), 9u);
    EXPECT_THROW((demo{nile::image{8, 8}, 9, nile::samples_per_pixel{12}}), std::invalid_argument);
}

TEST(TypedSampler, EachPixelCoversEveryStratumOfEverySubspaceAndTheFilm) {
    const demo s{nile::image{6, 5}, 11};
    for (std::uint32_t y = 0; y < 5; ++y)
        for (std::uint32_t x = 0; x < 6; ++x) {
            const auto px = s.pixel(x, y);
            std::vector<std::array<std::uint32_t, 2>> light, d1, bounce2, film;
            for (std::uint64_t i = 0; i < 16; ++i) {
                const auto smp = px.sample(i);
                light.push_back(fixed(smp.get<"light">()));
                d1.push_back(fixed(nile::get<"d1">(smp)));
                bounce2.push_back(fixed(nile::get<"bounce">(smp, 2)));
                film.push_back(fixed(smp.film()));
            }
            for (const auto* set : {&light, &d1, &bounce2, &film})
                ASSERT_TRUE(nile::test::is_stratified_2d(*set, 2, 2)) << x << "," << y;
        }
}

TEST(TypedSampler, SubspacesAreDecorrelatedAndValuesAreInTheSquare) {
    const demo s{nile::image{4, 4}};
    const auto smp = s.pixel(1, 2).sample(5);
    const auto a = smp.get<"light">(), b = smp.get<"d1">(), c = smp.get<"bounce">(0), d = smp.get<"bounce">(3);
    EXPECT_NE(a, b);
    EXPECT_NE(c, d);
    for (auto v : {a, b, c, d}) {
        EXPECT_GE(v.x, 0.0f);
        EXPECT_LT(v.x, 1.0f);
        EXPECT_GE(v.y, 0.0f);
        EXPECT_LT(v.y, 1.0f);
    }
}

TEST(TypedSampler, ValuesArePureFunctionsOfPixelSampleAndSeed) {
    const demo s{nile::image{4, 4}, 5}, t{nile::image{4, 4}, 5}, u{nile::image{4, 4}, 6};
    const auto later = s.pixel(3, 3).sample(7).get<"bounce">(1);
    (void)s.pixel(0, 0).sample(0).get<"light">();
    EXPECT_EQ(t.pixel(3, 3).sample(7).get<"bounce">(1), later);
    EXPECT_NE(u.pixel(3, 3).sample(7).get<"bounce">(1), later);
}

TEST(TypedSampler, ArrayIndexBeyondTheArrayIsAnError) {
    const demo s{nile::image{2, 2}};
    const auto smp = s.pixel(0, 0).sample(0);
    EXPECT_NO_THROW((void)smp.get<"bounce">(3));
    EXPECT_THROW((void)smp.get<"bounce">(4), std::out_of_range);
    EXPECT_THROW((void)s.pixel(2, 0), std::out_of_range);
}

TEST(TypedSampler, SamplesPastSppContinueIntoFreshIndices) {
    const demo s{nile::image{2, 2}};
    std::set<std::uint64_t> seen;
    for (std::uint64_t i = 0; i < 48; ++i) EXPECT_TRUE(seen.insert(s.pixel(1, 0).sample(i).index()).second);
}

// No subspace: the pixel handles keep no values (cached_dimensions 0) and the film still samples.
TEST(TypedSampler, ASpecWithoutSubspacesStillSamplesTheFilm) {
    using film_only = nile::sampler<"sampler film_only { spp 4; }">;
    static_assert(film_only::cached_dimensions == 0);
    const film_only s{nile::image{3, 2}};
    const nile::dynamic_sampler d{nile::dynamic_spec{film_only::ast}, nile::image{3, 2}};
    for (std::uint64_t i = 0; i < 8; ++i) {
        const nile::value2 f = s.pixel(2, 1).sample(i).film();
        EXPECT_TRUE(f.x >= 0.0f && f.x < 1.0f && f.y >= 0.0f && f.y < 1.0f) << i;
        EXPECT_EQ(f, d.pixel(2, 1).sample(i).film()) << i;
    }
}

// A pixel keeps the sequence values of the dimensions its spec reads, at most 16 of them.
static_assert(demo::cached_dimensions == 16);
static_assert(nile::sampler<"sampler two { dim 0 = start; dims 2, 3 = o2; }">::cached_dimensions == 4);
static_assert(nile::sampler<"sampler one { dim 0 = start; }">::cached_dimensions == 1);

static_assert(std::is_trivially_copyable_v<demo>);
// Small: the shared core (Z-index, seed keys, the sequence's tables) and the kept seeds of each
// element of each binding, nothing more.
static_assert(sizeof(nile::sampler_core) <= 72 && sizeof(nile::element_seeds) <= 40);
static_assert(sizeof(demo) == sizeof(nile::sampler_core) + demo::seed_offsets.back() * sizeof(nile::element_seeds));

} // namespace
