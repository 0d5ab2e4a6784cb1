#include "nile/element/sobol2.hpp"

#include "nile/element/static_order.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

namespace {

using nile::element::sobol2;

static_assert(sobol2::order == nile::order_proof::violated);
static_assert(sobol2::matrix_x == nile::gf2_identity() && sobol2::matrix_y == nile::gf2_pascal());

TEST(Sobol2, IsIdentityAndPascalOfVsDigits) {
    std::mt19937 rng(3);
    for (int i = 0; i < 4096; ++i) {
        const std::uint32_t v = i < 64 ? 1u << (i % 32) : static_cast<std::uint32_t>(rng());
        const nile::fixed2 p = sobol2{}.sample(v, {4, 1});
        ASSERT_EQ(p.x, v);
        ASSERT_EQ(p.y, nile::gf2_apply_digits(nile::gf2_pascal(), v)) << v;
    }
}

// Why it is rejected: V's last digit already moves the first y digit, so the V-interval [0, 1/4)
// of base-4 level 1 reaches two level-1 quadrants, and the checker's first failing level is 1.
TEST(Sobol2, OneBaseFourIntervalReachesTwoQuadrants) {
    const auto quadrant = [](std::uint32_t v) {
        const nile::fixed2 p = sobol2{}.sample(v, {0, 0});
        return (p.x >> 31) * 2 + (p.y >> 31);
    };
    EXPECT_NE(quadrant(0), quadrant(1));
    static_assert(nile::first_order_violation<sobol2>() == 1);
}

} // namespace
