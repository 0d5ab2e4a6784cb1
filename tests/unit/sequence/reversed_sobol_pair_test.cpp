// reversed_sobol_pair (sequence/reversed_sobol_pair.hpp): SZ dimensions 0 and 1 on the low 32
// index bits, bit-reversed, computed without tables, as the padded dimensions read them.
#include "nile/sequence/reversed_sobol_pair.hpp"

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/sequence/sz.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

void expect_pair_at(std::uint32_t index) {
    const nile::reversed_pair v = nile::reversed_sobol_pair(index);
    ASSERT_EQ(nile::reverse_bits(v.x), nile::sz_sample(index, 0)) << "index " << index;
    ASSERT_EQ(nile::reverse_bits(v.y), nile::sz_sample(index, 1)) << "index " << index;
}

TEST(ReversedSobolPair, EqualsSzDimensionsZeroAndOneOnTheLow32Bits) {
    for (std::uint32_t i = 0; i < (1u << 16); ++i) expect_pair_at(i);
    for (std::uint64_t i = 0; i < (1u << 16); ++i) expect_pair_at(static_cast<std::uint32_t>(nile::mix64(i)));
    expect_pair_at(~0u);
}

// Every single index bit, so that each column of both matrices is checked on its own.
TEST(ReversedSobolPair, EveryColumn) {
    for (int b = 0; b < 32; ++b) expect_pair_at(1u << b);
}

static_assert(nile::reversed_sobol_pair(1).y == 1u, "index 1 is the point (1/2, 1/2)");
static_assert(nile::reversed_sobol_pair(2).y == 3u, "index 2 is (1/4, 3/4): Pascal's column 1 is binary 11");

} // namespace
