#include "nile/baseline/by_name.hpp"

#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace {

using points2 = std::vector<std::array<std::uint32_t, 2>>;

template <class B>
points2 pixel_pair(const B& b, std::uint32_t x, std::uint32_t y, std::uint64_t spp, int d) {
    points2 p;
    for (std::uint64_t s = 0; s < spp; ++s) p.push_back({b.value(x, y, s, d), b.value(x, y, s, d + 1)});
    return p;
}

template <class B>
points2 pixel_film(const B& b, std::uint32_t x, std::uint32_t y, std::uint64_t spp) {
    points2 p;
    for (std::uint64_t s = 0; s < spp; ++s) {
        const auto f = b.film(x, y, s);
        p.push_back({f.x, f.y});
    }
    return p;
}

// Pixels to check in a 6 x 5 image (padded to 8 x 8): corners, interior, the last row and column.
constexpr std::array<std::array<std::uint32_t, 2>, 4> probe_pixels{{{0, 0}, {5, 4}, {3, 2}, {5, 0}}};

class BaselineBySpp : public ::testing::TestWithParam<int> {
protected:
    int m() const { return GetParam(); }
    std::uint64_t spp() const { return std::uint64_t{1} << GetParam(); }
    nile::image img{6, 5};
};

TEST_P(BaselineBySpp, ZSobolEvery2DRequestIsAPerPixelNet) {
    const nile::zsobol_baseline b{img, spp(), 3};
    for (auto [x, y] : probe_pixels) {
        EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_film(b, x, y, spp()), m()));
        for (int d : {0, 2, 4, 10})
            EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_pair(b, x, y, spp(), d), m())) << "request " << d;
    }
}

TEST_P(BaselineBySpp, PaddedSobolEvery2DRequestIsAPerPixelNet) {
    const nile::padded_sobol_baseline b{img, spp(), 4};
    for (auto [x, y] : probe_pixels) {
        EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_film(b, x, y, spp()), m()));
        for (int d : {0, 2, 4, 10})
            EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_pair(b, x, y, spp(), d), m())) << "request " << d;
    }
}

TEST_P(BaselineBySpp, ZszEveryPairIsAPerPixelNet) {
    const nile::zsz_baseline b{img, spp(), 5};
    for (auto [x, y] : probe_pixels)
        for (int d : {0, 2, 4, 6, 14, 16, 100, 254})
            EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_pair(b, x, y, spp(), d), m())) << "pair " << d;
}

TEST_P(BaselineBySpp, GlobalSobolPixelDimensionsAreAPerPixelNet) {
    const nile::global_sobol_baseline b{img, spp(), 6};
    for (auto [x, y] : probe_pixels) EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_film(b, x, y, spp()), m()));
}

TEST_P(BaselineBySpp, OwenSobolFilmIsStillAPerPixelNet) {
    const nile::global_sobol_baseline b{img, spp(), 6, nile::film_scramble::owen};
    for (auto [x, y] : probe_pixels) EXPECT_TRUE(nile::test::is_dyadic_02_net(pixel_film(b, x, y, spp()), m()));
}

TEST_P(BaselineBySpp, StratifiedRequestsHitEveryCellOfTheirGrid) {
    const nile::stratified_baseline b{img, spp(), 7};
    for (auto [x, y] : probe_pixels) {
        EXPECT_TRUE(nile::test::is_stratified_2d(pixel_film(b, x, y, spp()), (m() + 1) / 2, m() / 2));
        EXPECT_TRUE(nile::test::is_stratified_2d(pixel_pair(b, x, y, spp(), 2), (m() + 1) / 2, m() / 2));
    }
}

INSTANTIATE_TEST_SUITE_P(Log2Spp2To10, BaselineBySpp, ::testing::Range(2, 11));

TEST(Baselines, GlobalSobolIndexLandsInItsPixelAndBlock) {
    const nile::global_sobol_baseline b{nile::image{16, 16}, 8, 0};
    for (std::uint32_t y = 0; y < 16; ++y)
        for (std::uint32_t x = 0; x < 16; ++x)
            for (std::uint64_t k = 0; k < 8; ++k) {
                const auto i = b.index(x, y, k);
                ASSERT_EQ(i >> 8, k);
                ASSERT_EQ(nile::sobol_sample(i, 0) >> 28, x);
                ASSERT_EQ(nile::sobol_sample(i, 1) >> 28, y);
            }
}

// Values are a pure function of (pixel, sample, dimension): any call order gives the same values.
// owensobol randomises only the film's digits below the pixel: the same indices, so the same
// values in every other dimension; a film that changes with the seed, where sobol's never does.
TEST(Baselines, OwenSobolDiffersFromSobolInItsFilmAlone) {
    const nile::image img{6, 5};
    const nile::global_sobol_baseline plain7{img, 16, 7}, plain8{img, 16, 8};
    const nile::global_sobol_baseline owen7{img, 16, 7, nile::film_scramble::owen},
        owen8{img, 16, 8, nile::film_scramble::owen};
    int films_differing = 0, plain_films_differing = 0;
    for (auto [x, y] : probe_pixels)
        for (std::uint64_t s = 0; s < 32; ++s) {
            ASSERT_EQ(owen7.index(x, y, s), plain7.index(x, y, s));
            for (int d : {0, 1, 5, 40}) ASSERT_EQ(owen7.value(x, y, s, d), plain7.value(x, y, s, d));
            const auto a = owen7.film(x, y, s), b = owen8.film(x, y, s), p = plain7.film(x, y, s),
                       q = plain8.film(x, y, s);
            films_differing += a.x != b.x && a.y != b.y;
            plain_films_differing += p.x != q.x || p.y != q.y;
        }
    EXPECT_EQ(plain_films_differing, 0);
    EXPECT_GE(films_differing, 120); // of 128: a 32-bit scramble leaves an axis unchanged rarely
}

TEST(Baselines, ValuesDoNotDependOnCallOrder) {
    const nile::image img{5, 3};
    for (auto name : nile::baseline_names) {
        const auto any = nile::make_baseline(name, img, 8, 42);
        struct call {
            std::uint32_t x, y;
            std::uint64_t s;
            int d;
        };
        std::vector<call> calls;
        for (std::uint32_t y = 0; y < 3; ++y)
            for (std::uint32_t x = 0; x < 5; ++x)
                for (std::uint64_t s = 0; s < 16; ++s)
                    for (int d = -1; d < 6; ++d) calls.push_back({x, y, s, d});
        auto evaluate = [&](const call& c) {
            return std::visit(
                [&](const auto& b) {
                    if (c.d < 0) {
                        const auto f = b.film(c.x, c.y, c.s);
                        return (std::uint64_t{f.x} << 32) | f.y;
                    }
                    return std::uint64_t{b.value(c.x, c.y, c.s, c.d)};
                },
                any);
        };
        std::vector<std::uint64_t> forward;
        for (const auto& c : calls) forward.push_back(evaluate(c));
        std::vector<std::size_t> order(calls.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::shuffle(order.begin(), order.end(), std::mt19937{7});
        for (std::size_t i : order) ASSERT_EQ(evaluate(calls[i]), forward[i]) << name;
        // And a fresh sampler with the same arguments agrees with the first.
        const auto again = nile::make_baseline(name, img, 8, 42);
        EXPECT_EQ(again.index(), any.index());
    }
}

TEST(Baselines, BadInputIsAnError) {
    const nile::image img{4, 4};
    for (auto name : nile::baseline_names) {
        EXPECT_THROW((void)nile::make_baseline(name, img, 6, 0), std::invalid_argument) << name;
        EXPECT_THROW((void)nile::make_baseline(name, img, 0, 0), std::invalid_argument) << name;
        const auto b = nile::make_baseline(name, img, 4, 0);
        std::visit(
            [&](const auto& s) {
                EXPECT_THROW((void)s.value(4, 0, 0, 0), std::out_of_range) << name;
                EXPECT_THROW((void)s.value(0, 0, 0, -1), std::out_of_range) << name;
            },
            b);
    }
    EXPECT_THROW((void)nile::make_baseline("halton", img, 4, 0), std::invalid_argument);
    const nile::zsz_baseline zsz{img, 4, 0};
    EXPECT_NO_THROW((void)zsz.value(0, 0, 0, 255));
    EXPECT_THROW((void)zsz.value(0, 0, 0, 256), std::out_of_range);
    const nile::global_sobol_baseline sobol{img, 4, 0};
    EXPECT_THROW((void)sobol.value(0, 0, 0, sobol.max_dimensions()), std::out_of_range);
}

} // namespace
