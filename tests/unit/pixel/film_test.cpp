// The film (DESIGN §2, P4): each sample in its demorton cell, the pixel's positions one scrambled
// (0,m,2)-net, a net per key, and the generalised L2 discrepancy of such a net.
#include "nile/pixel/film.hpp"

#include "support/discrepancy.hpp"
#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace {

using points2 = std::vector<std::array<std::uint32_t, 2>>;

points2 pixel_film(int m, std::uint64_t net_key) {
    points2 points;
    for (std::uint64_t s = 0; s < (std::uint64_t{1} << m); ++s) {
        const auto f = nile::film_position(s, m, net_key);
        points.push_back({f.x, f.y});
    }
    return points;
}

constexpr std::uint64_t keys[] = {0, 1, 0x9e3779b97f4a7c15ull, ~0ull, 12345};

TEST(Film, EachSampleLiesInItsDemortonCell) {
    for (int m = 0; m <= 12; ++m)
        for (std::uint64_t key : keys) {
            const auto points = pixel_film(m, key);
            const int x_bits = (m + 1) / 2, y_bits = m / 2;
            for (std::uint64_t s = 0; s < points.size(); ++s) {
                const nile::morton_point cell = nile::morton_decode(s);
                ASSERT_EQ(nile::test::leading_digits(points[s][0], x_bits), cell.x) << "m = " << m << ", s = " << s;
                ASSERT_EQ(nile::test::leading_digits(points[s][1], y_bits), cell.y) << "m = " << m << ", s = " << s;
            }
        }
}

TEST(Film, EachPixelsFilmIsAZeroMTwoNetForEveryM) {
    for (int m = 0; m <= 12; ++m)
        for (std::uint64_t key : keys) EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_film(m, key), m)) << "m = " << m;
}

TEST(Film, TheLargestSppIsANetToo) {
    EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_film(20, 77), 20));
}

// The scramble is keyed: another pixel or pass (another key) gets another net, cell for cell.
TEST(Film, EveryKeyGetsItsOwnNet) {
    for (int m : {2, 5, 8}) {
        const auto a = pixel_film(m, 3), b = pixel_film(m, 4);
        std::size_t same = 0;
        for (std::size_t s = 0; s < a.size(); ++s) same += a[s] == b[s];
        EXPECT_EQ(same, 0u) << "m = " << m;
    }
}

// The digits below m are hashed, not left at the net's zeros or shared by the samples.
TEST(Film, DigitsBelowTheNetAreHashed) {
    const int m = 6;
    const auto points = pixel_film(m, 21);
    std::set<std::uint32_t> low_x, low_y;
    for (const auto& p : points) {
        low_x.insert(p[0] & (~0u >> m));
        low_y.insert(p[1] & (~0u >> m));
    }
    EXPECT_EQ(low_x.size(), points.size());
    EXPECT_EQ(low_y.size(), points.size());
}

// A scrambled (0,m,2)-net's generalised L2 discrepancy, mean over many keys, against the
// jittered grid the film was before (about 0.031 at 64 spp): the bound is 0.014.
TEST(Film, MeanGeneralisedL2DiscrepancyAtSixtyFourSpp) {
    double sum = 0;
    constexpr int nets = 256;
    for (std::uint64_t key = 0; key < nets; ++key) sum += nile::test::gl2_discrepancy(pixel_film(6, nile::mix64(key)));
    EXPECT_LE(sum / nets, 0.014);
}

} // namespace
