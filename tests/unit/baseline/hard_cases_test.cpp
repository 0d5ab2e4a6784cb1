// Hard cases for the baselines and the Z-indexing unit behind them (DESIGN §2, §5): degenerate and
// non-power-of-two images, the largest image and spp, spp 1 and 2, passes beyond spp, indices
// beyond 2^32 and up to the top of the 64-bit range, and SZ dimension 255. The properties checked
// are the ones each baseline claims (per-pixel nets, film stratification), so a wrap, an overflow
// or a dropped bit at a limit fails a net count.
#include "nile/baseline/by_name.hpp"
#include "nile/core/fixed_point.hpp"

#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace {

using points2 = std::vector<std::array<std::uint32_t, 2>>;
using nile::test::is_dyadic_02_net;
using nile::test::is_stratified_2d;

template <class B>
points2 pair_of(const B& b, std::uint32_t x, std::uint32_t y, std::uint64_t first, std::uint64_t count, int d) {
    points2 p;
    for (std::uint64_t s = first; s < first + count; ++s) p.push_back({b.value(x, y, s, d), b.value(x, y, s, d + 1)});
    return p;
}

template <class B>
points2 film_of(const B& b, std::uint32_t x, std::uint32_t y, std::uint64_t first, std::uint64_t count) {
    points2 p;
    for (std::uint64_t s = first; s < first + count; ++s) {
        const auto f = b.film(x, y, s);
        p.push_back({f.x, f.y});
    }
    return p;
}

// What each baseline claims per pixel and pass: the film pair is a (0,m,2)-net (stratified: every
// cell of its grid) and, except for the global Sobol' sampler, so is every 2D request.
void expect_pixel_structure(const nile::any_baseline& any, std::uint32_t x, std::uint32_t y, std::uint64_t spp,
                            std::uint64_t pass, const std::string& what) {
    const int m = nile::log2_floor(spp);
    const std::uint64_t first = pass * spp;
    std::visit(
        [&](const auto& b) {
            using B = std::decay_t<decltype(b)>;
            if constexpr (std::is_same_v<B, nile::independent_baseline>) {
                // White noise: only that the values are there and distinct.
                std::set<std::uint32_t> seen;
                for (std::uint64_t s = first; s < first + spp; ++s) seen.insert(b.value(x, y, s, 0));
                EXPECT_EQ(seen.size(), spp) << what;
            } else if constexpr (std::is_same_v<B, nile::stratified_baseline>) {
                EXPECT_TRUE(is_stratified_2d(film_of(b, x, y, first, spp), (m + 1) / 2, m / 2)) << what;
                EXPECT_TRUE(is_stratified_2d(pair_of(b, x, y, first, spp, 2), (m + 1) / 2, m / 2)) << what;
            } else if constexpr (std::is_same_v<B, nile::global_sobol_baseline>) {
                EXPECT_TRUE(is_dyadic_02_net(film_of(b, x, y, first, spp), m)) << what;
            } else if constexpr (std::is_same_v<B, nile::zsz_baseline>) {
                for (int d : {0, 2, 16, 254})
                    EXPECT_TRUE(is_dyadic_02_net(pair_of(b, x, y, first, spp, d), m)) << what << ", pair " << d;
                EXPECT_TRUE(is_stratified_2d(film_of(b, x, y, first, spp), (m + 1) / 2, m / 2)) << what;
            } else {
                EXPECT_TRUE(is_dyadic_02_net(film_of(b, x, y, first, spp), m)) << what;
                for (int d : {0, 6})
                    EXPECT_TRUE(is_dyadic_02_net(pair_of(b, x, y, first, spp, d), m)) << what << ", request " << d;
            }
        },
        any);
}

std::string label(std::string_view name, std::uint32_t w, std::uint32_t h, std::uint32_t x, std::uint32_t y,
                  std::uint64_t spp, std::uint64_t pass) {
    return std::string{name} + " " + std::to_string(w) + "x" + std::to_string(h) + " pixel (" + std::to_string(x) +
           "," + std::to_string(y) + ") spp " + std::to_string(spp) + " pass " + std::to_string(pass);
}

// 1 x 1, 1 x N, N x 1 (N a power of two and not), up to 65536 long; spp 1, 2 (odd log2) and 16;
// the first, last and a middle pixel; passes 0 to 2.
TEST(HardCases, DegenerateAndNonPowerOfTwoImagesKeepEveryPixelStructure) {
    const std::array<std::array<std::uint32_t, 2>, 7> sizes{
        {{1, 1}, {1, 7}, {7, 1}, {1, 65536}, {65536, 1}, {65535, 3}, {3, 65535}}};
    for (auto name : nile::baseline_names)
        for (auto [w, h] : sizes)
            for (std::uint64_t spp : {1u, 2u, 16u}) {
                const auto any = nile::make_baseline(name, nile::image{w, h}, spp, 77);
                for (auto [x, y] : {std::array<std::uint32_t, 2>{0, 0}, {w - 1, h - 1}, {w / 2, h / 2}})
                    for (std::uint64_t pass = 0; pass < 3; ++pass)
                        expect_pixel_structure(any, x, y, spp, pass, label(name, w, h, x, y, spp, pass));
            }
}

// The spot pixels of the largest image, at the first pass and at passes far beyond spp.
TEST(HardCases, LargestImageSpotPixelsAtHighPasses) {
    const nile::image img{65536, 65536};
    for (auto name : nile::baseline_names)
        for (std::uint64_t spp : {4u, 32u}) {
            const auto any = nile::make_baseline(name, img, spp, 5);
            for (auto [x, y] :
                 {std::array<std::uint32_t, 2>{0, 0}, {65535, 65535}, {65535, 0}, {0, 65535}, {32768, 32767}})
                for (std::uint64_t pass :
                     {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{1000}, std::uint64_t{100000}})
                    expect_pixel_structure(any, x, y, spp, pass, label(name, 65536, 65536, x, y, spp, pass));
        }
}

// At 65536 x 65536 and spp 16 a pass has 36 bits, so the last of the 2^28 passes puts the index at
// or above 2^63: the Z-indexed SZ baseline still gives each pixel a net in every pair up to
// dimension 255, and the sample after it is an error, not a wrapped index.
TEST(HardCases, ZszAtTheTopOfTheSixtyFourBitIndex) {
    const nile::image img{65536, 65536};
    const nile::zsz_baseline b{img, 16, 3};
    const nile::zindex z{img, 16, 3};
    const std::uint64_t last_pass = (std::uint64_t{1} << 28) - 1;
    for (auto [x, y] : {std::array<std::uint32_t, 2>{65535, 65535}, {0, 0}, {12345, 54321}}) {
        EXPECT_GE(z.index(x, y, last_pass * 16), std::uint64_t{1} << 63);
        expect_pixel_structure(nile::any_baseline{b}, x, y, 16, last_pass, "zsz last pass");
        EXPECT_TRUE(is_dyadic_02_net(pair_of(b, x, y, last_pass * 16, 16, 254), 4));
        // Just beyond 2^32 samples: pass 2^28 - 2^24 .. , codes between 2^32 and 2^63.
        const std::uint64_t mid_pass = std::uint64_t{1} << 24;
        EXPECT_GT(z.index(x, y, mid_pass * 16), std::uint64_t{1} << 32);
        expect_pixel_structure(nile::any_baseline{b}, x, y, 16, mid_pass, "zsz pass 2^24");
        EXPECT_THROW((void)b.value(x, y, (last_pass + 1) * 16, 0), std::out_of_range);
        EXPECT_THROW((void)b.film(x, y, (last_pass + 1) * 16), std::out_of_range);
    }
    // The same pass of two pixels never shares an index (no wrap at the top).
    std::set<std::uint64_t> codes;
    for (std::uint32_t x : {0u, 1u, 65534u, 65535u})
        for (std::uint64_t s = 0; s < 16; ++s) EXPECT_TRUE(codes.insert(z.index(x, 65535, last_pass * 16 + s)).second);
}

// The global Sobol' index of a 65536 x 65536 image has 32 pixel bits under the sample number, so
// every sample but the first is beyond 2^32; the last sample that fits is 2^32 - 1.
TEST(HardCases, GlobalSobolLargestImageIndicesBeyondTwoToThe32) {
    const nile::global_sobol_baseline b{nile::image{65536, 65536}, 16, 1};
    for (auto [x, y] : {std::array<std::uint32_t, 2>{65535, 65535}, {1, 65534}}) {
        for (std::uint64_t s : {std::uint64_t{1}, std::uint64_t{16}, (std::uint64_t{1} << 32) - 1}) {
            const std::uint64_t i = b.index(x, y, s);
            EXPECT_EQ(i >> 32, s);
            EXPECT_EQ(nile::sobol_sample(i, 0) >> 16, x);
            EXPECT_EQ(nile::sobol_sample(i, 1) >> 16, y);
        }
        EXPECT_TRUE(is_dyadic_02_net(film_of(b, x, y, (std::uint64_t{1} << 32) - 16, 16), 4));
        EXPECT_THROW((void)b.index(x, y, std::uint64_t{1} << 32), std::out_of_range);
    }
}

// spp 2^20, the largest design spp, in one corner pixel of the largest image: the Z-index gives the
// pixel one aligned block of 2^20 codes, so the pair (254, 255) is a (0,20,2)-net and the film hits
// each of the 2^10 x 2^10 subpixel cells once, as the point of a (0,20,2)-net. (The baseline's values are these SZ values under a
// fast Owen scramble per dimension, which keeps nets; checked on the first 1024 samples.)
TEST(HardCases, ZszLargestSppInTheCornerOfTheLargestImage) {
    constexpr std::uint64_t spp = std::uint64_t{1} << 20;
    const nile::image img{65536, 65536};
    const nile::zindex z{img, spp, 8};
    const nile::zsz_baseline b{img, spp, 8};
    const auto key = z.pixel(65535, 65535);
    points2 pair, film;
    for (std::uint64_t s = 0; s < spp; ++s) {
        const std::uint64_t n = z.index(key, s);
        pair.push_back({nile::sz_sample(n, 254), nile::sz_sample(n, 255)});
        const auto f = nile::film_position(s, 20, nile::film_net_key(nile::film_seed(8), n >> 20));
        film.push_back({f.x, f.y});
    }
    EXPECT_TRUE(is_dyadic_02_net(pair, 20));
    EXPECT_TRUE(is_stratified_2d(film, 10, 10));
    EXPECT_TRUE(is_dyadic_02_net(film, 20));
    for (std::uint64_t s = 0; s < 1024; ++s)
        for (int d : {254, 255}) {
            const nile::fast_owen_scrambler scramble{
                static_cast<std::uint32_t>(nile::derive_seed(8, static_cast<std::uint64_t>(d)))};
            ASSERT_EQ(b.value(65535, 65535, s, d), scramble(pair[s][static_cast<std::size_t>(d - 254)])) << s;
        }
    // The last pass that fits (2^12 passes of 52 bits) and the first that does not.
    EXPECT_NO_THROW((void)b.value(65535, 65535, (std::uint64_t{1} << 32) - 1, 255));
    EXPECT_THROW((void)b.value(65535, 65535, std::uint64_t{1} << 32, 255), std::out_of_range);
}

// spp 1 and 2: the samples of an aligned 2^i x 2^i pixel block of the Z-indexed SZ baseline form a
// net in every pair, for each pass (the block property P2 at its smallest spp, even and odd m).
TEST(HardCases, ZszSmallSppBlocksAreNets) {
    for (std::uint64_t spp : {1u, 2u}) {
        const nile::zsz_baseline b{nile::image{8, 8}, spp, 13};
        const int m = nile::log2_floor(spp);
        for (std::uint64_t pass = 0; pass < 3; ++pass)
            for (std::uint32_t block : {2u, 4u, 8u})
                for (std::uint32_t by = 0; by < 8; by += block)
                    for (std::uint32_t bx = 0; bx < 8; bx += block)
                        for (int d : {0, 254}) {
                            points2 p;
                            for (std::uint32_t y = by; y < by + block; ++y)
                                for (std::uint32_t x = bx; x < bx + block; ++x) {
                                    const auto q = pair_of(b, x, y, pass * spp, spp, d);
                                    p.insert(p.end(), q.begin(), q.end());
                                }
                            EXPECT_TRUE(is_dyadic_02_net(p, 2 * nile::log2_floor(block) + m))
                                << "spp " << spp << " pass " << pass << " block " << block << " at (" << bx << "," << by
                                << ") pair " << d;
                        }
    }
}

// Passes beyond spp continue into fresh samples: no (film, d0, d1) triple repeats across 6 passes
// of a pixel, for every baseline.
TEST(HardCases, PassesBeyondSppNeverRepeatASample) {
    for (auto name : nile::baseline_names) {
        const auto any = nile::make_baseline(name, nile::image{9, 4}, 8, 21);
        std::visit(
            [&](const auto& b) {
                std::set<std::array<std::uint32_t, 4>> seen;
                for (std::uint64_t s = 0; s < 6 * 8; ++s) {
                    const auto f = b.film(8, 3, s);
                    EXPECT_TRUE(seen.insert({f.x, f.y, b.value(8, 3, s, 0), b.value(8, 3, s, 1)}).second)
                        << name << " sample " << s;
                }
            },
            any);
    }
}

// Every value a user receives from any baseline at the limits is a float in [0, 1).
TEST(HardCases, FloatsAtTheLimitsStayBelowOne) {
    for (auto name : nile::baseline_names) {
        const auto any =
            nile::make_baseline(name, nile::image{65536, 65536}, std::uint64_t{1} << 20, ~std::uint64_t{0});
        std::visit(
            [&](const auto& b) {
                for (std::uint64_t s : {std::uint64_t{0}, std::uint64_t{1} << 19, (std::uint64_t{1} << 20) - 1}) {
                    const auto f = b.film(65535, 65535, s);
                    EXPECT_LT(nile::to_unit_float(f.x), 1.0f);
                    EXPECT_LT(nile::to_unit_float(f.y), 1.0f);
                    for (int d : {0, 1, 254, 255})
                        EXPECT_LT(nile::to_unit_float(b.value(65535, 65535, s, d)), 1.0f) << name;
                }
            },
            any);
    }
}

} // namespace
