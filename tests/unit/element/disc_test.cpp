#include "nile/element/cmj.hpp"
#include "nile/element/disc.hpp"

#include "support/element_harness.hpp"
#include "support/nets.hpp"
#include "support/static_order.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace {

static_assert(nile::dim_element<nile::element::disc<>>);
static_assert(nile::pixel_sharing<nile::element::disc<>>); // the default base, CMJ: its code once per pixel
static_assert(!nile::pixel_sharing<nile::element::disc<nile::element::start>>);

constexpr std::uint32_t half = 0x80000000u;

/// Square points near every edge, corner and centre line, and random ones.
std::vector<nile::fixed2> square_points() {
    std::vector<nile::fixed2> points;
    const std::array<std::uint32_t, 9> edges{0u, 1u, 2u, half - 2, half - 1, half, half + 1, ~0u - 1, ~0u};
    for (std::uint32_t x : edges)
        for (std::uint32_t y : edges) points.push_back({x, y});
    for (std::uint64_t i = 0; i < 100000; ++i) {
        const std::uint64_t h = nile::mix64(i);
        // Every fourth point lies on or next to a diagonal |a| = |b|, where the wedges meet.
        const auto x = static_cast<std::uint32_t>(h), y = static_cast<std::uint32_t>(h >> 32);
        points.push_back({x, i % 4 == 0 ? (i % 8 == 0 ? x : ~x) + static_cast<std::uint32_t>(i % 3) : y});
    }
    return points;
}

/// pbrt-v4's SampleUniformDiskConcentric in long double.
std::array<long double, 2> reference(nile::fixed2 p) {
    const long double a = static_cast<long double>(p.x) * 0x1p-31L - 1,
                      b = static_cast<long double>(p.y) * 0x1p-31L - 1;
    if (a == 0 && b == 0) return {0, 0};
    const long double quarter_pi = 0.785398163397448309615660845819875721L;
    if (std::fabs(a) > std::fabs(b)) return {a * std::cos(quarter_pi * (b / a)), a * std::sin(quarter_pi * (b / a))};
    const long double phi = 2 * quarter_pi - quarter_pi * (a / b);
    return {b * std::cos(phi), b * std::sin(phi)};
}

TEST(Disc, ConcentricMapMatchesTheFloatingPointFormula) {
    long double worst = 0;
    for (const auto& p : square_points()) {
        const auto d = nile::element::concentric_disc(p);
        const auto r = reference(p);
        worst = std::fmax(worst, std::fmax(std::fabs(d.x - r[0]), std::fabs(d.y - r[1])));
    }
    EXPECT_LT(worst, 0x1p-23L); // the float conversion (2^-24 relative) and the map's 2^-28
}

// Domain: |p| <= 1, and a square half a < 0 (b < 0) maps strictly to x < 0 (y < 0), a = 0 to x = 0,
// a > 0 to x > 0: no point lands on the boundary of a neighbouring quarter disc.
TEST(Disc, PointsStayInTheDiscAndInTheirQuarter) {
    const auto side = [](std::uint32_t u, float coordinate) {
        return u < half ? coordinate < 0.0f : u == half ? coordinate == 0.0f : coordinate > 0.0f;
    };
    for (const auto& p : square_points()) {
        const auto d = nile::element::concentric_disc(p);
        const double x = d.x, y = d.y; // products of floats are exact in double; the sum rounds monotonically
        ASSERT_LE(x * x + y * y, 1.0) << p.x << ", " << p.y;
        ASSERT_TRUE(side(p.x, d.x) && side(p.y, d.y)) << p.x << ", " << p.y << " -> " << d.x << ", " << d.y;
    }
    EXPECT_EQ(nile::element::concentric_disc({half, half}), (nile::value2{0.0f, 0.0f}));
}

TEST(Disc, CosineAndSincAreTightLowerBounds) {
    constexpr std::uint64_t quarter_pi = 3373259426u;
    for (std::uint64_t i = 0; i <= (1u << 18); ++i) {
        const std::uint64_t theta = i == (1u << 18) ? quarter_pi : (quarter_pi * i) >> 18 | (i & 63);
        const long double t = static_cast<long double>(theta) * 0x1p-32L;
        const long double cos = std::cos(t) * 0x1p32L, sinc = (theta == 0 ? 1 : std::sin(t) / t) * 0x1p32L;
        const auto f = nile::element::cos_sinc_q32(theta);
        ASSERT_LE(static_cast<long double>(f.cos), cos) << theta;
        ASSERT_LE(static_cast<long double>(f.sinc), sinc) << theta;
        ASSERT_GT(static_cast<long double>(f.cos), cos - 12) << theta;
        ASSERT_GT(static_cast<long double>(f.sinc), sinc - 12) << theta;
    }
}

// P1 and P2 on the underlying square cells: the disc is the concentric map of start's sample, whose
// cells a pixel's (and an aligned block's) samples take once each; and, read from the disc points
// themselves, each quarter disc gets a quarter of the samples.
TEST(Disc, PixelsAndBlocksHitEverySquareCellOfTheirLevel) {
    for (int m : {0, 1, 2, 3, 4, 5, 6, 8}) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 7};
        const nile::element_context c{m, nile::derive_seed(7, 7)};
        for (std::uint32_t side : {1u, 2u, 4u, 8u}) {
            const int bits = m + 2 * nile::log2_floor(side);
            std::vector<std::array<std::uint32_t, 2>> cells;
            std::array<std::size_t, 4> quarters{};
            for (std::uint32_t v : nile::test::block_v(z, 8, 8, side, 7)) {
                const auto square = nile::element::start{}.sample(v, c);
                const auto d = nile::element::disc<nile::element::start>{}.sample(v, c);
                ASSERT_EQ(d, nile::element::concentric_disc(square));
                cells.push_back({square.x, square.y});
                ++quarters[(d.x < 0.0f ? 0u : 2u) + (d.y < 0.0f ? 0u : 1u)];
            }
            EXPECT_TRUE(nile::test::is_stratified_2d(cells, bits / 2, bits / 2, bits % 2 ? 2 : 1))
                << "m " << m << " side " << side;
            if (bits >= 2) {
                for (std::size_t q : quarters) EXPECT_EQ(q, cells.size() / 4) << "m " << m << " side " << side;
            }
        }
    }
}

// The CMJ base (DESIGN §4's `base`): the disc is the concentric image of the CMJ sample at the same
// dimension and seed, with the pixel's code shared or not, and a pixel's CMJ squares form a
// (0,m,2)-net, so every elementary box's image holds one of the pixel's disc samples.
TEST(Disc, ACmjBaseGivesThePixelTheImageOfANet) {
    const nile::element::disc<> disc{}; // the default base, CMJ
    const nile::element::cmj<> cmj{};
    for (int m : {0, 1, 2, 3, 4, 5, 6, 8}) {
        const nile::zindex z{nile::image{8, 8}, std::uint64_t{1} << m, 3};
        const nile::element_context c{m, nile::derive_seed(3, 2)};
        for (std::uint32_t p = 0; p < 64; ++p) {
            const auto vs = nile::test::pixel_v(z, p % 8, p / 8, 2);
            std::vector<std::array<std::uint32_t, 2>> squares;
            for (std::uint32_t v : vs) {
                const nile::fixed2 square = cmj.sample(v, c);
                ASSERT_EQ(disc.sample(v, c), nile::element::concentric_disc(square));
                ASSERT_EQ(disc.sample(v, c, disc.shared(vs[0], c)), disc.sample(v, c));
                squares.push_back({square.x, square.y});
            }
            ASSERT_TRUE(nile::test::is_dyadic_02_net(squares, m)) << "m " << m << ", pixel " << p;
        }
    }
}

// P5 on the square cells whose images the disc's slices are: every V the check reads must give the
// disc point that is the concentric image of that square point, so the check is of the disc's own
// map and fails if the disc stops being the image of an ordered square.
TEST(Disc, StaticIntervalOrderAtEveryLevel) {
    const nile::element_context c{4, nile::derive_seed(8, 7)};
    std::uint64_t not_the_image = 0;
    const auto square_digits = [&](std::uint32_t v) {
        const nile::fixed2 square = nile::element::start{}.sample(v, c);
        if (nile::element::disc<nile::element::start>{}.sample(v, c) != nile::element::concentric_disc(square))
            ++not_the_image;
        return nile::interleave(square);
    };
    EXPECT_EQ(nile::test::first_static_order_failure(square_digits), "");
    EXPECT_EQ(not_the_image, 0u);
}

// DESIGN §7: integer arithmetic and exact conversions only, so constant evaluation and the
// generated code agree bit for bit, whatever contraction the compiler flags allow.
constexpr std::array<nile::value2, 4> at_compile_time{
    nile::element::concentric_disc({0x12345678u, 0x9abcdef0u}), nile::element::concentric_disc({0u, 0u}),
    nile::element::concentric_disc({~0u, 0x40000000u}), nile::element::concentric_disc({0x80000001u, 0x7fffffffu})};

TEST(Disc, RunTimeAgreesWithConstantEvaluation) {
    volatile std::uint32_t words[8] = {0x12345678u, 0x9abcdef0u, 0u, 0u, ~0u, 0x40000000u, 0x80000001u, 0x7fffffffu};
    for (std::size_t i = 0; i < at_compile_time.size(); ++i)
        EXPECT_EQ(nile::element::concentric_disc({words[2 * i], words[2 * i + 1]}), at_compile_time[i]);
}

} // namespace
