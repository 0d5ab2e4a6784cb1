#include "nile/core/fixed_point.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(FixedPoint, LargestInputStaysBelowOne) {
    EXPECT_EQ(nile::to_unit_float(0xffffffffu), nile::max_unit_float);
    EXPECT_LT(nile::to_unit_float(0xffffffffu), 1.0f);
    EXPECT_EQ(nile::max_unit_float, std::nextafter(1.0f, 0.0f));
    EXPECT_EQ(nile::to_unit_float(0), 0.0f);
}

// Exhaustive over the 2^24 values the float keeps (each with the largest and smallest dropped
// bits): the conversion is exact, monotone, and in the cell of its fixed-point input.
TEST(FixedPoint, ExactMonotoneAndCellPreservingForEvery24BitPrefix) {
    float previous = -1.0f;
    for (std::uint32_t top = 0; top < (1u << 24); ++top) {
        const std::uint32_t low = top << 8, high = low | 0xffu;
        const float f = nile::to_unit_float(low);
        ASSERT_EQ(f, nile::to_unit_float(high));
        ASSERT_GT(f, previous);
        ASSERT_EQ(static_cast<double>(f), static_cast<double>(top) * 0x1p-24);
        // Cell membership at the finest level (2^-24) implies it at every coarser level.
        ASSERT_EQ(static_cast<std::uint32_t>(static_cast<double>(f) * 0x1p24), top);
        previous = f;
    }
}

} // namespace
