// P4 (DESIGN §2, §5): a pixel's film positions hit every subpixel cell once (even m: a 2^(m/2)
// square grid; odd m = 2k + 1: 2^(k+1) columns × 2^k rows), and film and every element are
// jointly stratified: for every split of the pixel's base-4 digits, j to the film and the rest to
// the element, each film cell of level j holds a set that covers the element's level with the
// remaining 2^(m − 2j) slices. The film cell comes from the high digits of s, an element's slice
// from the low digits of n, so each split is a Hammersley-like product. Through both front ends.
#include "catalogue_sampler.hpp"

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
                                const std::string failure = nile::test::level_coverage_failure(cache, column, e.slices, cell, m - 2 * j);
                                ASSERT_EQ(failure, "") << name(f) << ", spp " << spp << ", " << e.label << ", pixel "
                                                       << x << ", " << y << ", film level " << j;
                            }
                }
        }
}

} // namespace
