// P4 (DESIGN §2, §5): a pixel's film positions hit every subpixel cell once (even m: a 2^(m/2)
// square grid; odd m = 2k + 1: 2^(k+1) columns × 2^k rows) and form a (0,m,2)-net, every pass a
// fresh one, with the mean discrepancy of a scrambled net; and film and every element are
// jointly stratified: for every split of the pixel's base-4 digits, j to the film and the rest to
// the element, each film cell of level j holds a set that covers the element's level with the
// remaining 2^(m − 2j) slices. The film cell comes from the high digits of s, an element's slice
// from the low digits of n, so each split is a Hammersley-like product. Through both front ends.
#include "catalogue_sampler.hpp"

#include "nile/baseline/stratified.hpp"

#include "support/discrepancy.hpp"
#include "support/nets.hpp"
#include "support/value_bits.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <vector>

namespace {

using nile::test::catalogue_elements;
using nile::test::catalogue_samples;
using nile::test::cell_of;
using nile::test::front;
using nile::test::sample_table;

/// The rows of pixel (x, y) grouped by their film cell of x_bits × y_bits binary digits.
std::vector<std::vector<std::size_t>> rows_by_film_cell(const sample_table& t, std::uint32_t x, std::uint32_t y,
                                                        int x_bits, int y_bits) {
    std::vector<std::vector<std::size_t>> cells(std::size_t{1} << (x_bits + y_bits));
    for (std::uint64_t s = 0; s < t.per_pixel; ++s) {
        const std::size_t r = t.row(x, y, s);
        cells[cell_of(t.film[r].x, x_bits) << y_bits | cell_of(t.film[r].y, y_bits)].push_back(r);
    }
    return cells;
}

TEST(FilmStratification, EachPixelsFilmPositionsHitEverySubpixelCellOnce) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : nile::test::property_spps) {
            const sample_table& t = catalogue_samples(f, spp);
            const int m = std::countr_zero(spp);
            for (std::uint32_t y = 0; y < t.height; ++y)
                for (std::uint32_t x = 0; x < t.width; ++x)
                    for (const auto& cell : rows_by_film_cell(t, x, y, (m + 1) / 2, m / 2))
                        ASSERT_EQ(cell.size(), 1u) << name(f) << ", spp " << spp << ", pixel " << x << ", " << y;
        }
}

/// The film positions of pixel (x, y), sample by sample, in fixed point.
std::vector<std::array<std::uint32_t, 2>> pixel_film(const sample_table& t, std::uint32_t x, std::uint32_t y) {
    std::vector<std::array<std::uint32_t, 2>> film;
    for (std::uint64_t s = 0; s < t.per_pixel; ++s) film.push_back(nile::test::fixed_of(t.film[t.row(x, y, s)]));
    return film;
}

TEST(FilmStratification, EachPixelsFilmIsAZeroMTwoNetInEveryPass) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : nile::test::property_spps) {
            const int m = std::countr_zero(spp);
            const sample_table& first = catalogue_samples(f, spp);
            const sample_table& second = catalogue_samples(f, spp, 16, 16, spp);
            for (std::uint32_t y = 0; y < first.height; ++y)
                for (std::uint32_t x = 0; x < first.width; ++x) {
                    const auto a = pixel_film(first, x, y), b = pixel_film(second, x, y);
                    ASSERT_TRUE(nile::test::is_dyadic_02_net(a, m))
                        << name(f) << ", spp " << spp << ", pixel " << x << ", " << y;
                    ASSERT_TRUE(nile::test::is_dyadic_02_net(b, m))
                        << name(f) << ", spp " << spp << ", pixel " << x << ", " << y;
                    // A fresh net, not pass 0's again: no sample keeps its position.
                    for (std::uint64_t s = 0; s < spp; ++s)
                        ASSERT_NE(a[s], b[s])
                            << name(f) << ", spp " << spp << ", pixel " << x << ", " << y << ", sample " << s;
                }
        }
}

/// The film's GL2 discrepancy per pixel, mean over a 16 × 16 image's pixels and four seeds, at
/// 64 spp, of a sampler made by make(seed).
template <class Make>
double mean_film_gl2(Make make) {
    constexpr std::uint64_t spp = 64;
    double sum = 0;
    int sets = 0;
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
        const auto sampler = make(seed, spp);
        for (std::uint32_t y = 0; y < 16; ++y)
            for (std::uint32_t x = 0; x < 16; ++x, ++sets) {
                std::vector<std::array<std::uint32_t, 2>> film;
                for (std::uint64_t s = 0; s < spp; ++s) film.push_back(sampler(x, y, s));
                sum += nile::test::gl2_discrepancy(film);
            }
    }
    return sum / sets;
}

// The bound of a scrambled (0,m,2)-net (about 0.0133 at 64 spp); the `stratified` baseline's
// jittered grid, the film before, is the control that the measure tells the two apart (0.031).
TEST(FilmStratification, MeanFilmDiscrepancyAtSixtyFourSppIsANets) {
    const double nile_film = mean_film_gl2([](std::uint64_t seed, std::uint64_t spp) {
        return [s = nile::test::catalogue_sampler{nile::image{16, 16}, seed, nile::samples_per_pixel{spp}}](
                   std::uint32_t x, std::uint32_t y, std::uint64_t i) {
            return nile::test::fixed_of(s.pixel(x, y).sample(i).film());
        };
    });
    const double jittered = mean_film_gl2([](std::uint64_t seed, std::uint64_t spp) {
        return [b = nile::stratified_baseline{nile::image{16, 16}, spp, seed}](std::uint32_t x, std::uint32_t y,
                                                                               std::uint64_t i) {
            const nile::film_fixed f = b.film(x, y, i);
            return std::array<std::uint32_t, 2>{f.x, f.y};
        };
    });
    EXPECT_LE(nile_film, 0.014);
    EXPECT_GE(jittered, 0.025);
}

// Splits at whole base-4 digits of s: j = 1 .. ⌊m/2⌋ to the film (j = 0 is P1). At odd m the
// element's share, m − 2j, is odd and takes the odd-level rule.
//
// Characterised exception, not claimed by DESIGN §5 and not asserted: a split at an odd number of
// binary digits of an even m (film 2^⌈b/2⌉ × 2^⌊b/2⌋ cells, b odd) fails for the 1D elements
// (start1, raw: at spp 16 and b = 3, 201 of 256 pixels miss an interval of level 1), because the
// Z-index scrambles s in base-4 digits: the AGL(2,2) map of the digit that the split cuts mixes
// its film bit into the element's bit, so fixing the film cell does not fix the low bits of n.
// The 2D elements pass there only because an odd level asks for less (two per square).
TEST(FilmStratification, FilmAndEveryElementAreJointlyStratifiedAtEverySplitOfThePixelsDigits) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : nile::test::property_spps) {
            const sample_table& t = catalogue_samples(f, spp);
            nile::test::slice_cache cache{t};
            const int m = std::countr_zero(spp);
            for (int j = 1; 2 * j <= m; ++j)
                for (const auto& e : catalogue_elements) {
                    const std::size_t column = t.column(e.label);
                    for (std::uint32_t y = 0; y < t.height; ++y)
                        for (std::uint32_t x = 0; x < t.width; ++x)
                            for (const auto& cell : rows_by_film_cell(t, x, y, j, j)) {
                                const std::string failure =
                                    nile::test::level_coverage_failure(cache, column, e.slices, cell, m - 2 * j);
                                ASSERT_EQ(failure, "") << name(f) << ", spp " << spp << ", " << e.label << ", pixel "
                                                       << x << ", " << y << ", film level " << j;
                            }
                }
        }
}

} // namespace
