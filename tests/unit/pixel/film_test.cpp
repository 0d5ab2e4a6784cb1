#include "nile/pixel/film.hpp"

#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

std::vector<std::array<std::uint32_t, 2>> pixel_film(int m, std::uint64_t key_base) {
    std::vector<std::array<std::uint32_t, 2>> points;
    for (std::uint64_t s = 0; s < (std::uint64_t{1} << m); ++s) {
        const auto f = nile::film_position(s, m, key_base + s);
        points.push_back({f.x, f.y});
    }
    return points;
}

TEST(Film, EachSubpixelCellOnceForEvenAndOddLog2Spp) {
    for (int m = 0; m <= 12; ++m) {
        const auto points = pixel_film(m, 1000u * static_cast<unsigned>(m));
        EXPECT_TRUE(nile::test::is_stratified_2d(points, (m + 1) / 2, m / 2)) << "m = " << m;
    }
}

TEST(Film, CoarseCellsComeFromTheHighDigitsOfTheSample) {
    // The first 2^(m-2f) samples (s's top 2f bits zero) share one coarse film cell of level f.
    const int m = 8;
    const auto points = pixel_film(m, 99);
    for (std::uint64_t s = 0; s < 16; ++s) {
        EXPECT_EQ(points[s][0] >> 30, 0u);
        EXPECT_EQ(points[s][1] >> 30, 0u);
    }
}

TEST(Film, JitterDiffersBetweenSamplesOfTheSameCell) {
    const auto a = nile::film_position(3, 4, 1), b = nile::film_position(3, 4, 2);
    EXPECT_EQ(a.x >> 30, b.x >> 30);
    EXPECT_NE(a.x, b.x);
    EXPECT_NE(a.y, b.y);
}

} // namespace
