#include "nile/element/cmj.hpp"
#include "nile/element/triangle.hpp"

#include "support/element_harness.hpp"
#include "support/nets.hpp"
#include "support/static_order.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace {

static_assert(nile::dim_element<nile::element::triangle<>>);

constexpr int levels = 22; // the depth basu_owen_point follows

/// The Basu–Owen path of a barycentric point, found by descending the subdivision geometrically
/// (independently of the element's bit arithmetic): 22 digits, the first at bits 43–42, or a
/// failure when the point is off the 2^-24 lattice, outside the domain or on any child's edge.
struct path {
    std::uint64_t digits = 0;
    std::string failure;
};

path descend(nile::value2 b) {
    const double d0 = static_cast<double>(b.x) * 0x1p24, d1 = static_cast<double>(b.y) * 0x1p24;
    const auto b0 = static_cast<std::int64_t>(d0), b1 = static_cast<std::int64_t>(d1);
    if (static_cast<double>(b0) != d0 || static_cast<double>(b1) != d1) return {0, "off the 2^-24 lattice"};
    // A sub-triangle: corner point (p0, p1) and signed side (side · sign), in units of 2^-24.
    std::int64_t p0 = 0, p1 = 0, side = std::int64_t{1} << 24, sign = 1;
    if (!(b0 > 0 && b1 > 0 && b0 + b1 < side)) return {0, "outside the open triangle"};
    path out;
    for (int k = 0; k < levels; ++k) {
        const std::int64_t u0 = (b0 - p0) * sign, u1 = (b1 - p1) * sign, half = side / 2;
        if (u0 == half || u1 == half || u0 + u1 == half) return {0, "on an edge at level " + std::to_string(k + 1)};
        std::uint64_t digit = 0;
        if (u0 > half) { // corner A
            digit = 1;
            p0 += sign * half;
        } else if (u1 > half) { // corner B
            digit = 2;
            p1 += sign * half;
        } else if (u0 + u1 < half) { // corner C
            digit = 3;
        } else { // the middle child, inverted
            p0 += sign * half;
            p1 += sign * half;
            sign = -sign;
        }
        side = half;
        out.digits = (out.digits << 2) | digit;
    }
    return out;
}

/// The first 16 digits of the path as a digit string (digits.hpp), as start's digits() gives it.
std::uint32_t path_word(nile::value2 b) {
    return static_cast<std::uint32_t>(descend(b).digits >> (2 * levels - 32));
}

/// The 22-digit path a square point names (x bit, y bit at each depth).
std::uint64_t square_path(nile::fixed2 p) {
    std::uint64_t digits = 0;
    for (int k = 0; k < levels; ++k) digits = (digits << 2) | ((p.x >> (31 - k)) & 1u) << 1 | ((p.y >> (31 - k)) & 1u);
    return digits;
}

TEST(Triangle, TheBasuOwenPointFollowsItsSquarePointsPath) {
    std::vector<nile::fixed2> inputs;
    for (std::uint32_t x : {0u, 1u, 0x7fffffffu, 0x80000000u, 0xaaaaaaaau, 0x55555555u, 0xffffffffu})
        for (std::uint32_t y : {0u, 1u, 0x7fffffffu, 0x80000000u, 0xaaaaaaaau, 0x55555555u, 0xffffffffu})
            inputs.push_back({x, y});
    for (std::uint64_t i = 0; i < 20000; ++i) {
        const std::uint64_t h = nile::mix64(i);
        inputs.push_back({static_cast<std::uint32_t>(h), static_cast<std::uint32_t>(h >> 32)});
    }
    for (const auto& p : inputs) {
        const path found = descend(nile::element::basu_owen_point(p));
        ASSERT_EQ(found.failure, "") << p.x << ", " << p.y;
        ASSERT_EQ(found.digits, square_path(p)) << p.x << ", " << p.y;
    }
}

/// The square points whose paths the triangle's samples of `vs` follow, found from the samples'
/// geometry alone.
template <class Triangle = nile::element::triangle<>>
std::vector<std::array<std::uint32_t, 2>> path_points(const std::vector<std::uint32_t>& vs,
                                                      const nile::element_context& c) {
    std::vector<std::array<std::uint32_t, 2>> points;
    for (std::uint32_t v : vs) {
        const auto p = nile::deinterleave(path_word(Triangle{}.sample(v, c)));
        points.push_back({p.x, p.y});
    }
    return points;
}

// P1 and P2: each sub-triangle of the level with spp (block: 4^i·spp) cells gets one sample; odd
// m = 2k + 1: two per level-k sub-triangle, in different children.
TEST(Triangle, PixelsAndBlocksHitEverySubTriangleOfTheirLevel) {
    const auto holds = [](const std::vector<std::uint32_t>& vs, int m, int bits) {
        return nile::test::is_level_stratified_2d(path_points(vs, {m, nile::derive_seed(6, 6)}), bits);
    };
    EXPECT_EQ(nile::test::first_block_failure({.z_seed = 6, .x0 = 0, .y0 = 8, .dim = 6}, holds), "");
}

// The CMJ base (DESIGN §4's `base`): a pixel's samples follow the paths of a (0,m,2)-net, so every
// elementary box's image under the Basu–Owen map (its union of sub-triangles) holds one of them;
// and the triangle is the map of the CMJ sample at the same dimension and seed.
TEST(Triangle, ACmjBaseGivesThePixelTheImageOfANet) {
    using cmj_triangle = nile::element::triangle<nile::element::cmj<>>;
    static_assert(nile::pixel_sharing<cmj_triangle>);
    for (int m : {0, 1, 2, 3, 4, 5, 6, 8}) {
        const nile::zindex z{nile::image{8, 8}, std::uint64_t{1} << m, 4};
        const nile::element_context c{m, nile::derive_seed(4, 5)};
        for (std::uint32_t p = 0; p < 64; ++p) {
            const auto vs = nile::test::pixel_v(z, p % 8, p / 8, 5);
            for (std::uint32_t v : vs)
                ASSERT_EQ(cmj_triangle{}.sample(v, c),
                          nile::element::basu_owen_point(nile::element::cmj<>{}.sample(v, c)));
            ASSERT_TRUE(nile::test::is_dyadic_02_net(path_points<cmj_triangle>(vs, c), m))
                << "m " << m << ", pixel " << p;
        }
    }
}

// P5: through the geometric descent, the tree of V's intervals maps onto the tree of
// sub-triangles (odd levels: pairs of children) at every level of the 16 digits.
TEST(Triangle, StaticIntervalOrderAtEveryLevel) {
    const nile::element::triangle<> e;
    const nile::element_context c{4, nile::derive_seed(8, 6)};
    EXPECT_EQ(nile::test::first_static_order_failure([&](std::uint32_t v) { return path_word(e.sample(v, c)); }), "");
}

// Domain: for the corners and centre of V's range and the first and last cells of every level,
// the sample lies strictly inside its sub-triangles (descend checks b0, b1 > 0, b0 + b1 < 1 and
// every edge), and the third barycentric, computed in float, is positive.
TEST(Triangle, SamplesStayInsideTheTriangle) {
    const nile::element::triangle<> e;
    for (std::uint64_t seed = 0; seed < 32; ++seed) {
        const nile::element_context c{static_cast<int>(seed % 9), nile::derive_seed(seed, 6)};
        for (int level = 0; level <= 32; ++level) {
            const std::uint32_t inside = level == 32 ? 0u : ~0u >> level;
            for (std::uint32_t v : {0u, inside, ~inside, ~0u, 0x80000000u, 0x55555555u, 0xaaaaaaaau}) {
                const auto b = e.sample(v, c);
                EXPECT_EQ(descend(b).failure, "") << "V " << v;
                EXPECT_GT(1.0f - b.x - b.y, 0.0f) << "V " << v;
            }
        }
    }
}

// DESIGN §7: the map is integer arithmetic and one exact conversion, so the compiler's constant
// evaluation and the generated code agree bit for bit, whatever contraction the flags allow.
constexpr std::array<nile::value2, 4> at_compile_time{
    nile::element::basu_owen_point({0x12345678u, 0x9abcdef0u}), nile::element::basu_owen_point({0u, 0u}),
    nile::element::basu_owen_point({~0u, ~0u}), nile::element::basu_owen_point({0x80000000u, 0x7fffffffu})};

TEST(Triangle, RunTimeAgreesWithConstantEvaluation) {
    volatile std::uint32_t words[8] = {0x12345678u, 0x9abcdef0u, 0u, 0u, ~0u, ~0u, 0x80000000u, 0x7fffffffu};
    for (std::size_t i = 0; i < at_compile_time.size(); ++i)
        EXPECT_EQ(nile::element::basu_owen_point({words[2 * i], words[2 * i + 1]}), at_compile_time[i]);
}

} // namespace
