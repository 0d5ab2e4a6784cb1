// P1 and P2 (DESIGN §5) through the samplers: the spp = 2^m samples of each pixel, and the
// 4^i·2^m samples of each aligned 2^i × 2^i pixel block, hit every slice of each element's level
// with that many slices exactly once (2D, odd level 2k + 1: each level-k slice twice, in
// different level-(k + 1) slices). Checked for every catalogue element but sobol2, with default
// and nested providers, at spp 1 to 256, for every aligned block of a 16 × 16 image (and of a
// non-power-of-two image, and in the second pass), through the typed and the dynamic sampler.
#include "catalogue_sampler.hpp"

#include "support/value_bits.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

namespace {

using nile::test::catalogue_elements;
using nile::test::catalogue_samples;
using nile::test::domain;
using nile::test::front;
using nile::test::sample_table;

/// Every element of `t` covers its level on every aligned block of every side up to 16 that lies
/// inside the image; stops at an element's first failure so that a break reports one line each.
void expect_every_block_covers_its_level(const sample_table& t, const std::string& what) {
    const int m = std::countr_zero(t.per_pixel);
    nile::test::slice_cache cache{t};
    for (const auto& e : catalogue_elements) {
        const std::size_t column = t.column(e.label);
        for (std::uint32_t side = 1; side <= 16 && side <= t.width && side <= t.height; side *= 2) {
            const int level = m + 2 * std::countr_zero(side);
            const std::string failure = nile::test::first_failing_block(t, side, [&](const auto& rows) {
                return nile::test::level_coverage_failure(cache, column, e.slices, rows, level);
            });
            EXPECT_EQ(failure, "") << what << ", spp " << t.per_pixel << ", " << e.label;
            if (!failure.empty()) break;
        }
    }
}

TEST(PixelAndBlockStratification, EveryElementCoversItsLevelInEveryPixelAndAlignedBlock) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : nile::test::property_spps)
            expect_every_block_covers_its_level(catalogue_samples(f, spp), name(f));
}

// R = 16 pads the 12 × 10 image; every aligned block inside the image still gets an aligned block
// of indices.
TEST(PixelAndBlockStratification, HoldsInANonPowerOfTwoImage) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : {2u, 16u})
            expect_every_block_covers_its_level(catalogue_samples(f, spp, 12, 10), name(f));
}

// Samples past spp continue into a fresh block of indices per pixel (DESIGN §2): the second pass
// is stratified like the first.
TEST(PixelAndBlockStratification, HoldsInTheSecondPass) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : {4u, 32u})
            expect_every_block_covers_its_level(catalogue_samples(f, spp, 16, 16, spp),
                                                std::string{name(f)} + " pass 1");
}

// The two front ends compute every value through sampler_core, so they agree bit for bit on every
// configuration the property tests use (or a property could hold for one and not the other).
TEST(PixelAndBlockStratification, TypedAndDynamicSamplersGiveTheSameSamples) {
    for (std::uint64_t spp : nile::test::property_spps) {
        const sample_table &a = catalogue_samples(front::typed, spp), &b = catalogue_samples(front::dynamic, spp);
        ASSERT_EQ(a.index, b.index) << "spp " << spp;
        ASSERT_EQ(nile::test::value_bits(a.film), nile::test::value_bits(b.film)) << "spp " << spp;
        for (std::size_t i = 0; i < a.subspaces.size(); ++i)
            ASSERT_EQ(nile::test::value_bits(a.values[i]), nile::test::value_bits(b.values[i])) << a.subspaces[i].label;
    }
}

// DESIGN §5: values lie in their element's domain; square values in [0, 1), never 1.0.
TEST(PixelAndBlockStratification, ValuesLieInTheirElementsDomain) {
    const sample_table& t = catalogue_samples(front::typed, 256);
    const auto unit = [](float v) { return v >= 0.0f && v < 1.0f; };
    for (const auto& e : catalogue_elements) {
        const std::size_t column = t.column(e.label);
        for (const nile::any_value& v : t.values[column]) {
            switch (e.slices) {
            case domain::interval: ASSERT_TRUE(unit(std::get<nile::value1>(v).x)) << e.label; break;
            case domain::square: {
                const auto p = std::get<nile::value2>(v);
                ASSERT_TRUE(unit(p.x) && unit(p.y)) << e.label << " " << p.x << ", " << p.y;
                break;
            }
            case domain::triangle: {
                const auto p = std::get<nile::value2>(v);
                ASSERT_TRUE(p.x > 0.0f && p.y > 0.0f && 1.0f - p.x - p.y > 0.0f)
                    << e.label << " " << p.x << ", " << p.y;
                break;
            }
            case domain::disc: {
                const auto p = std::get<nile::value2>(v);
                ASSERT_LE(std::hypot(double{p.x}, double{p.y}), 1.0) << e.label;
                break;
            }
            }
        }
    }
    for (const auto& f : t.film) ASSERT_TRUE(unit(f.x) && unit(f.y));
    for (const nile::any_value& v : t.values[t.column("one_three")]) {
        const auto p = std::get<nile::value3>(v);
        ASSERT_TRUE(unit(p.x) && unit(p.y) && unit(p.z));
    }
}

} // namespace
