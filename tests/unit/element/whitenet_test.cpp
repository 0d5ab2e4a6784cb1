#include "nile/element/cmj.hpp"
#include "nile/element/whitenet.hpp"

#include "support/element_harness.hpp"
#include "support/nets.hpp"

#include "support/static_order.hpp"

#include <gtest/gtest.h>

#include <set>

namespace {

using points2 = std::vector<std::array<std::uint32_t, 2>>;
using nile::element::whitenet;

static_assert(nile::digit_map<whitenet<>>);

/// The net of 2^m points given by a flag word (bit k·2^(m−1) + block is flag(k, block)), read
/// cell by cell from stratification k0 = m/2 (cells of m − k0 x bits and k0 y bits).
points2 net_from_flags(int m, std::uint64_t flags) {
    const int k0 = m / 2;
    points2 net;
    for (std::uint32_t cell = 0; cell < (1u << m); ++cell) {
        std::uint32_t x = cell >> k0, y = cell & ((1u << k0) - 1u);
        nile::element::dyadic_net_point(m, k0, x, y, [&](int k, std::uint32_t block) {
            return static_cast<std::uint32_t>(flags >> ((k << (m - 1)) + static_cast<int>(block))) & 1u;
        });
        net.push_back({x << (32 - m), y << (32 - m)});
    }
    return net;
}

// Every flag vector gives a dyadic net, and different flag vectors give different nets: the flags
// parametrise the 16 nets of m = 2 and the 4096 of m = 3 one to one (Ahmed and Wonka's counts).
TEST(Whitenet, EveryFlagVectorGivesADistinctNet) {
    for (int m : {2, 3}) {
        const int flag_bits = m << (m - 1);
        std::set<points2> nets;
        for (std::uint64_t flags = 0; flags < (std::uint64_t{1} << flag_bits); ++flags) {
            points2 net = net_from_flags(m, flags);
            ASSERT_TRUE(nile::test::is_dyadic_02_net(net, m)) << "m " << m << " flags " << flags;
            std::sort(net.begin(), net.end());
            nets.insert(net);
        }
        EXPECT_EQ(nets.size(), std::size_t{1} << flag_bits) << "m " << m;
    }
}

/// The element's points for every order cell and design code: net `code` is entry `code` of the
/// result, each a list over the cells.
std::vector<points2> netset(const whitenet<>& e, const nile::element_context& c, int m) {
    std::vector<points2> nets(std::size_t{1} << m);
    for (std::uint32_t code = 0; code < (1u << m); ++code)
        for (std::uint32_t cell = 0; cell < (1u << m); ++cell) {
            const auto f = e.sample((cell << (32 - m)) | (code << (32 - 2 * m)), c);
            nets[code].push_back({f.x, f.y});
        }
    return nets;
}

// Each design code selects a net, and the 2^m nets of a netset partition the 2^m × 2^m grid.
TEST(Whitenet, NetsetsAreNetsThatPartitionTheGrid) {
    for (std::uint32_t points : {4u, 16u, 64u, 256u}) {
        const int m = nile::log2_floor(points);
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            const whitenet<> e{points, seed};
            points2 all;
            for (const points2& net : netset(e, {4, 99}, m)) {
                ASSERT_TRUE(nile::test::is_dyadic_02_net(net, m)) << "points " << points;
                all.insert(all.end(), net.begin(), net.end());
            }
            EXPECT_TRUE(nile::test::is_stratified_2d(all, m, m)) << "points " << points;
        }
    }
}

// The seed parameter and the element's own seed both choose other nets.
TEST(Whitenet, SeedsChooseOtherNets) {
    const auto net = [](std::uint64_t param, std::uint64_t own) {
        points2 p = netset(whitenet<>{16, param}, {4, own}, 4)[0];
        for (auto& q : p) q = {q[0] >> 28, q[1] >> 28};
        return p;
    };
    EXPECT_NE(net(1, 5), net(2, 5));
    EXPECT_NE(net(1, 5), net(1, 6));
    EXPECT_EQ(net(1, 5), net(1, 5));
}

// P1 and P2 for spp 1..256, with the default net size (spp) and a fixed 16-point net; at spp =
// points a pixel's samples are one whole net.
TEST(Whitenet, PixelsAndBlocksHitEverySliceOfTheirLevel) {
    const nile::test::block_walk blocks{
        .z_seed = 3, .x0 = 4, .y0 = 0, .dim = 4, .ms = {0, 1, 2, 3, 4, 5, 6, 7, 8}, .image_side = 8, .max_side = 4};
    for (std::uint32_t points : {0u, 16u}) {
        const whitenet<> e{points, 7};
        const auto holds = [&e, points](const std::vector<std::uint32_t>& vs, int m, int bits) {
            const points2 p = nile::test::sample_points(e, vs, {m, nile::derive_seed(3, 4)});
            const bool whole_net = bits == m && m % 2 == 0 && (points == 0 || points == (1u << m)); // a pixel
            return nile::test::is_level_stratified_2d(p, bits) && (!whole_net || nile::test::is_dyadic_02_net(p, m));
        };
        EXPECT_EQ(nile::test::first_block_failure(blocks, holds), "") << "points " << points;
    }
}

// P5 at every level, through the order digits, the design digits (below the net's resolution,
// where the flag complements must move the point to each sub-quadrant once) and the jitter: the
// image of each V-interval of level ℓ lies in one level-ℓ slice, bijectively and nested (the odd-
// level rule as in start_test.cpp).
TEST(Whitenet, StaticIntervalOrderAtEveryLevel) {
    for (std::uint32_t points : {4u, 16u, 64u}) {
        const whitenet<> e{points, 11};
        const nile::element_context c{4, 77};
        const int levels = 2 * nile::log2_floor(points) + 4;
        const auto digits = [&](std::uint32_t v) { return e.digits(v, c); };
        EXPECT_EQ(nile::test::first_static_order_failure(digits, levels, levels), "") << "points " << points;
    }
}

// The same at every spp, with the net's size following the spp (points = 0, as the catalogue
// sampler binds it) or fixed at the largest size tried elsewhere, and with a jitter provider that
// is not StART.
TEST(Whitenet, StaticIntervalOrderAtEverySppAndWithANestedJitter) {
    const auto context = [](int m) { return nile::element_context{m, nile::derive_seed(6, 4)}; };
    EXPECT_EQ(nile::test::first_static_order_failure_up_to_m(whitenet<>{0, 5}, context, 9), "") << "points = spp";
    EXPECT_EQ(nile::test::first_static_order_failure_up_to_m(whitenet<>{256, 5}, context, 8), "") << "points 256";
    const whitenet<nile::element::cmj<>> nested{0, 5};
    EXPECT_EQ(nile::test::first_static_order_failure_up_to_m(nested, context, 8), "") << "cmj jitter";
}

TEST(Whitenet, SampleAgreesWithDigitsAndStaysBelowOne) {
    const whitenet<> e{16, 3};
    const nile::element_context c{4, 21};
    for (std::uint32_t v = 0; v < 4096; ++v) {
        const std::uint32_t w = (v * 0x9e3779b9u) ^ (v << 20);
        ASSERT_EQ(nile::interleave(e.sample(w, c)), e.digits(w, c));
    }
    const auto f = nile::to_value(e.sample(0xffffffffu, c));
    EXPECT_LT(f.x, 1.0f);
    EXPECT_LT(f.y, 1.0f);
}

TEST(Whitenet, PointsMustBeAPowerOfFour) {
    EXPECT_THROW(whitenet<>{8}, std::invalid_argument);
    EXPECT_THROW(whitenet<>{1u << 18}, std::invalid_argument);
    EXPECT_NO_THROW(whitenet<>{1u << 16});
    EXPECT_EQ(whitenet<>{}.log2_points({3, 0}), 4);
    EXPECT_EQ(whitenet<>{}.log2_points({20, 0}), 16);
}

} // namespace
