// Hard cases through the samplers: the bit budget exactly full with deep nesting and one
// digit over, spp 1 and 2^20, odd log2 spp, SZ dimension 255, and 65536 × 65536 images up to the
// last pass the 64-bit Z-index holds. Each runs through the typed and the dynamic sampler, which
// must agree bit for bit, and checks what the sampler promises there (DESIGN §2, §5), not only
// that nothing throws.
#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"

#include "support/nets.hpp"
#include "support/value_bits.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace {

using nile::test::fixed_of;
using nile::test::is_stratified_1d;
using nile::test::is_stratified_2d;

void expect_in_unit_square(nile::value2 v) {
    EXPECT_GE(v.x, 0.0f);
    EXPECT_LT(v.x, 1.0f);
    EXPECT_GE(v.y, 0.0f);
    EXPECT_LT(v.y, 1.0f);
}

/// Every sample of `pixel` of both samplers: bit-identical film and subspaces (the dynamic one
/// holds the list of subspaces).
template <class Typed>
void expect_typed_equals_dynamic(const Typed& typed, const nile::dynamic_sampler& dynamic, std::uint32_t x,
                                 std::uint32_t y, std::uint64_t first, std::uint64_t count) {
    const auto entries = nile::list_subspaces(dynamic.plan());
    const auto tp = typed.pixel(x, y);
    const auto dp = dynamic.pixel(x, y);
    for (std::uint64_t s = first; s < first + count; ++s) {
        const auto a = tp.sample(s);
        const auto b = dp.sample(s);
        ASSERT_EQ(a.index(), b.index()) << x << "," << y << " sample " << s;
        ASSERT_EQ(nile::test::value_bits(a.film()), nile::test::value_bits(b.film()))
            << x << "," << y << " sample " << s;
        for (const auto& e : entries)
            ASSERT_EQ(nile::test::value_bits(a.get(e)), nile::test::value_bits(b.get(e)))
                << e.label << " at " << x << "," << y << " sample " << s;
    }
}

// Deep nesting with the bit budget exactly full at spp 4096 (m = 12): CMJ's 6 order digits and
// 6 code digits, its jitter bn(16)'s 2 design digits and bn's jitter whitenet(16)'s 2 fill the 16
// base-4 digits of V (spec/check.hpp: order + design digits of an element and its providers).
constexpr char full_budget_text[] = R"nile(sampler full {
  spp 4096;
  dim 0 = cmj {
    order = jg { order = start; };
    sequence = start;
    jitter = bn(resolution = 16) { jitter = whitenet(points = 16) { jitter = start; }; };
  } as deep;
  dim 1 = start as plain;
})nile";
using full_budget = nile::sampler<full_budget_text>;

TEST(SamplerHardCases, DeepNestingWithTheBitBudgetExactlyFullSamplesAndStratifies) {
    const nile::image img{3, 2};
    const full_budget typed{img, 5};
    const nile::dynamic_sampler dynamic{nile::load_text(full_budget_text), img, 5};
    ASSERT_EQ(typed.spp(), 4096u);
    // P1 at the deepest level the budget allows: CMJ's 4096 samples per pixel hit each of the
    // 64 × 64 cells once, for a pixel inside the image and the last one.
    for (const auto& [x, y] : {std::array<std::uint32_t, 2>{0, 0}, std::array<std::uint32_t, 2>{2, 1}}) {
        std::vector<std::array<std::uint32_t, 2>> deep;
        const auto px = typed.pixel(x, y);
        for (std::uint64_t s = 0; s < 4096; ++s) {
            const nile::value2 v = px.sample(s).get<"deep">();
            expect_in_unit_square(v);
            deep.push_back(fixed_of(v));
        }
        EXPECT_TRUE(is_stratified_2d(deep, 6, 6)) << x << "," << y;
        expect_typed_equals_dynamic(typed, dynamic, x, y, 0, 64);
        expect_typed_equals_dynamic(typed, dynamic, x, y, 4090, 12); // into the second pass
    }
}

TEST(SamplerHardCases, OneDigitOverTheBitBudgetIsAnError) {
    // spp 8192 (m = 13): 7 order + 7 code digits + 2 + 2 = 18 > 16.
    EXPECT_THROW((full_budget{nile::image{2, 2}, 0, nile::samples_per_pixel{8192}}), std::invalid_argument);
    EXPECT_THROW(
        (nile::dynamic_sampler{nile::load_text(full_budget_text), nile::image{2, 2}, 0, nile::samples_per_pixel{8192}}),
        std::invalid_argument);
    // Written into the spec, it is the spec error at the binding.
    std::string over = full_budget_text;
    over.replace(over.find("spp 4096"), 8, "spp 8192");
    try {
        (void)nile::load_text(over, "over.nile");
        FAIL() << "a spec over the bit budget loaded";
    } catch (const nile::spec_error& e) {
        EXPECT_EQ(e.code(), nile::spec::errc::bit_budget_exceeded);
        EXPECT_EQ(e.line(), 3u);
        EXPECT_EQ(e.column(), 3u);
    }
    // A smaller spp leaves room: the same spec at spp 2048 is fine.
    EXPECT_NO_THROW((full_budget{nile::image{2, 2}, 0, nile::samples_per_pixel{2048}}));
}

constexpr char extremes_text[] = R"nile(sampler extremes {
  spp 1;
  dim 0 = start as a;
  dim 1 = start1 as t;
  dim 2 = jg as j;
  dims 4, 5 = o2 as p;
})nile";
using extremes = nile::sampler<extremes_text>;

TEST(SamplerHardCases, OneSamplePerPixelStratifiesAlignedBlocks) {
    // With spp 1 a pixel is one sample: the structure shows across pixels (P2), each aligned 4 × 4
    // block of a 9 × 9 image (padded to 16 × 16) covering the 4 × 4 cells of `a` and the 16
    // intervals of `t` once.
    const nile::image img{9, 9};
    const extremes typed{img, 3};
    const nile::dynamic_sampler dynamic{nile::load_text(extremes_text), img, 3};
    ASSERT_EQ(typed.spp(), 1u);
    for (std::uint32_t by = 0; by + 4 <= 9; by += 4)
        for (std::uint32_t bx = 0; bx + 4 <= 9; bx += 4) {
            std::vector<std::array<std::uint32_t, 2>> a;
            std::vector<std::uint32_t> t;
            for (std::uint32_t y = by; y < by + 4; ++y)
                for (std::uint32_t x = bx; x < bx + 4; ++x) {
                    const auto smp = typed.pixel(x, y).sample(0);
                    expect_in_unit_square(smp.film());
                    a.push_back(fixed_of(smp.get<"a">()));
                    t.push_back(fixed_of(smp.get<"t">()));
                }
            EXPECT_TRUE(is_stratified_2d(a, 2, 2)) << "block " << bx << "," << by;
            EXPECT_TRUE(is_stratified_1d(t, 4)) << "block " << bx << "," << by;
        }
    for (std::uint32_t y = 0; y < 9; y += 4)
        for (std::uint32_t x = 0; x < 9; x += 4) expect_typed_equals_dynamic(typed, dynamic, x, y, 0, 3);
    expect_typed_equals_dynamic(typed, dynamic, 8, 8, 0, 3);
}

TEST(SamplerHardCases, TwoToTheTwentySamplesPerPixel) {
    // The largest design spp (m = 20): one pixel's 2^20 samples hit each of the 1024 × 1024 cells
    // of `a` and of the film once (the film as a (0,20,2)-net), and each of the 2^20 intervals of
    // `t` once.
    constexpr std::uint64_t spp = std::uint64_t{1} << 20;
    const nile::image img{5, 3};
    const extremes typed{img, 8, nile::samples_per_pixel{spp}};
    const nile::dynamic_sampler dynamic{nile::load_text(extremes_text), img, 8, nile::samples_per_pixel{spp}};
    ASSERT_EQ(typed.spp(), spp);
    std::vector<std::array<std::uint32_t, 2>> a, film;
    std::vector<std::uint32_t> t;
    a.reserve(spp);
    film.reserve(spp);
    t.reserve(spp);
    const auto px = typed.pixel(4, 2);
    for (std::uint64_t s = 0; s < spp; ++s) {
        const auto smp = px.sample(s);
        a.push_back(fixed_of(smp.get<"a">()));
        film.push_back(fixed_of(smp.film()));
        t.push_back(fixed_of(smp.get<"t">()));
    }
    EXPECT_TRUE(is_stratified_2d(a, 10, 10));
    EXPECT_TRUE(is_stratified_2d(film, 10, 10));
    EXPECT_TRUE(nile::test::is_dyadic_02_net(film, 20));
    EXPECT_TRUE(is_stratified_1d(t, 20));
    expect_typed_equals_dynamic(typed, dynamic, 4, 2, 0, 100);
    expect_typed_equals_dynamic(typed, dynamic, 4, 2, spp - 50, 100); // across the pass border
    expect_typed_equals_dynamic(typed, dynamic, 0, 0, spp / 2, 10);
}

TEST(SamplerHardCases, OddLogTwoSppFollowsTheOddLevelRule) {
    // DESIGN §5 at m = 2k + 1: each base-4 level-k cell of a 2D element gets two samples, in
    // different level-(k + 1) cells; a 1D element is stratified at level m; the film has
    // 2^(k+1) columns × 2^k rows, one sample each.
    for (const std::uint64_t spp : {2u, 8u, 32u, 512u}) {
        SCOPED_TRACE(spp);
        const int m = std::countr_zero(spp), k = m / 2;
        const nile::image img{3, 3};
        const extremes typed{img, 21, nile::samples_per_pixel{spp}};
        const nile::dynamic_sampler dynamic{nile::load_text(extremes_text), img, 21, nile::samples_per_pixel{spp}};
        for (std::uint32_t y = 0; y < 3; ++y)
            for (std::uint32_t x = 0; x < 3; ++x) {
                std::vector<std::array<std::uint32_t, 2>> a, j, film;
                std::vector<std::uint32_t> t;
                const auto px = typed.pixel(x, y);
                for (std::uint64_t s = 0; s < spp; ++s) {
                    const auto smp = px.sample(s);
                    a.push_back(fixed_of(smp.get<"a">()));
                    j.push_back(fixed_of(smp.get<"j">()));
                    film.push_back(fixed_of(smp.film()));
                    t.push_back(fixed_of(smp.get<"t">()));
                }
                for (const auto* set : {&a, &j}) {
                    EXPECT_TRUE(is_stratified_2d(*set, k, k, 2)) << x << "," << y;
                    for (std::size_t c : nile::test::cell_counts(*set, k + 1, k + 1)) EXPECT_LE(c, 1u) << x << "," << y;
                }
                EXPECT_TRUE(is_stratified_1d(t, m)) << x << "," << y;
                EXPECT_TRUE(is_stratified_2d(film, k + 1, k)) << x << "," << y;
                EXPECT_TRUE(nile::test::is_dyadic_02_net(film, m)) << x << "," << y;
                expect_typed_equals_dynamic(typed, dynamic, x, y, 0, 2 * spp);
            }
    }
}

constexpr char last_dimension_text[] = R"nile(sampler top {
  spp 16;
  dim 255 = start as last;
  dims 252, 253 = o2 as pair;
  dim 254 = start1 as t;
})nile";
using last_dimension = nile::sampler<last_dimension_text>;

TEST(SamplerHardCases, SzDimensionTwoFiftyFiveSamplesAndStratifies) {
    const nile::image img{4, 4};
    const last_dimension typed{img, 2};
    const nile::dynamic_sampler dynamic{nile::load_text(last_dimension_text), img, 2};
    for (std::uint32_t y = 0; y < 4; ++y)
        for (std::uint32_t x = 0; x < 4; ++x) {
            std::vector<std::array<std::uint32_t, 2>> last;
            std::vector<std::uint32_t> t;
            for (std::uint64_t s = 0; s < 16; ++s) {
                const auto smp = typed.pixel(x, y).sample(s);
                last.push_back(fixed_of(smp.get<"last">()));
                t.push_back(fixed_of(smp.get<"t">()));
                const nile::value3 p = smp.get<"pair">();
                EXPECT_LT(p.z, 1.0f);
            }
            EXPECT_TRUE(is_stratified_2d(last, 2, 2)) << x << "," << y;
            EXPECT_TRUE(is_stratified_1d(t, 4)) << x << "," << y;
            expect_typed_equals_dynamic(typed, dynamic, x, y, 0, 32);
        }
    // Dimension 256 does not exist in SZ.
    EXPECT_THROW((void)nile::load_text("sampler s { dim 256 = start; }"), nile::spec_error);
}

TEST(SamplerHardCases, LargestImageSpotPixelsUpToTheLastPass) {
    // 65536 × 65536 pixels: R = 2^16, so a pass has 32 + m bits of index. Spot pixels (corners, an
    // interior one) are stratified per pixel and get distinct 64-bit indices; at spp 2^20 the last
    // pass the index holds is 2^12 - 1, and the next sample is an error.
    const nile::image img{65536, 65536};
    const extremes typed{img, 4, nile::samples_per_pixel{16}};
    const nile::dynamic_sampler dynamic{nile::load_text(extremes_text), img, 4, nile::samples_per_pixel{16}};
    std::set<std::uint64_t> indices;
    for (const auto& [x, y] : {std::array<std::uint32_t, 2>{0, 0}, std::array<std::uint32_t, 2>{65535, 0},
                               std::array<std::uint32_t, 2>{0, 65535}, std::array<std::uint32_t, 2>{65535, 65535},
                               std::array<std::uint32_t, 2>{12345, 54321}}) {
        std::vector<std::array<std::uint32_t, 2>> a, film;
        for (std::uint64_t s = 0; s < 16; ++s) {
            const auto smp = typed.pixel(x, y).sample(s);
            a.push_back(fixed_of(smp.get<"a">()));
            film.push_back(fixed_of(smp.film()));
            EXPECT_TRUE(indices.insert(smp.index()).second);
        }
        EXPECT_TRUE(is_stratified_2d(a, 2, 2)) << x << "," << y;
        EXPECT_TRUE(is_stratified_2d(film, 2, 2)) << x << "," << y;
        expect_typed_equals_dynamic(typed, dynamic, x, y, 0, 32);
    }
    EXPECT_GE(*indices.rbegin(), std::uint64_t{1} << 32); // the codes need more than 32 bits

    constexpr std::uint64_t spp = std::uint64_t{1} << 20, last_pass = (std::uint64_t{1} << 12) - 1;
    const extremes deepest{img, 4, nile::samples_per_pixel{spp}};
    const nile::dynamic_sampler deepest_dynamic{nile::load_text(extremes_text), img, 4, nile::samples_per_pixel{spp}};
    const auto corner = deepest.pixel(65535, 65535);
    EXPECT_EQ(corner.sample(last_pass * spp).index() >> 52, last_pass);
    expect_typed_equals_dynamic(deepest, deepest_dynamic, 65535, 65535, (last_pass + 1) * spp - 8, 8);
    EXPECT_THROW((void)corner.sample((last_pass + 1) * spp), std::out_of_range);
    EXPECT_THROW((void)deepest_dynamic.pixel(65535, 65535).sample((last_pass + 1) * spp), std::out_of_range);
    EXPECT_THROW((void)deepest.pixel(65536, 0), std::out_of_range);
}

} // namespace
