#include "nile/core/bits.hpp"

#include <gtest/gtest.h>

namespace {

TEST(Bits, ReverseIsAnInvolutionAndMovesTheLsbToTheMsb) {
    EXPECT_EQ(nile::reverse_bits(std::uint32_t{1}), 0x80000000u);
    EXPECT_EQ(nile::reverse_bits(std::uint32_t{0x12345678}), 0x1e6a2c48u);
    EXPECT_EQ(nile::reverse_bits(std::uint64_t{1}), 0x8000000000000000ull);
    EXPECT_EQ(nile::reverse_bits(std::uint64_t{0x00000000000000f1ull}), 0x8f00000000000000ull);
    for (std::uint32_t v : {0u, 1u, 0xdeadbeefu, 0xffffffffu, 0x80000001u})
        EXPECT_EQ(nile::reverse_bits(nile::reverse_bits(v)), v);
}

// Every stage of reverse_bits moves bits without combining them (disjoint masks, a byte swap), so it
// is linear over GF(2): sending each single bit to its mirror position proves it for every input.
TEST(Bits, ReverseSendsEveryBitToItsMirror) {
    for (int i = 0; i < 32; ++i)
        EXPECT_EQ(nile::reverse_bits(std::uint32_t{1} << i), std::uint32_t{1} << (31 - i)) << i;
    static_assert(nile::reverse_bits(std::uint32_t{0x12345678}) == 0x1e6a2c48u, "usable in constant expressions");
}

// The shuffle only moves bits (linear over GF(2)), so the image of every single bit proves it:
// bit k to the even bit 2k, bit 16 + k to the odd bit 2k + 1.
TEST(Bits, OuterShuffleSendsTheLowHalfToEvenBitsAndTheHighHalfToOddBits) {
    for (int k = 0; k < 16; ++k) {
        EXPECT_EQ(nile::outer_shuffle(std::uint32_t{1} << k), std::uint32_t{1} << (2 * k)) << k;
        EXPECT_EQ(nile::outer_shuffle(std::uint32_t{1} << (16 + k)), std::uint32_t{1} << (2 * k + 1)) << k;
    }
}

TEST(Bits, MortonPutsXOnEvenBitsAndYOnOddBits) {
    EXPECT_EQ(nile::morton_encode(1, 0), 1u);
    EXPECT_EQ(nile::morton_encode(0, 1), 2u);
    EXPECT_EQ(nile::morton_encode(3, 5), 0b100111u); // x=011, y=101 -> y2x2 y1x1 y0x0 = 10 01 11
    EXPECT_EQ(nile::morton_encode(0xffffffffu, 0), 0x5555555555555555ull);
    EXPECT_EQ(nile::morton_encode(0, 0xffffffffu), 0xaaaaaaaaaaaaaaaaull);
}

TEST(Bits, MortonDecodeInvertsEncodeOverA256Grid) {
    for (std::uint32_t y = 0; y < 256; ++y)
        for (std::uint32_t x = 0; x < 256; ++x) {
            const auto code = nile::morton_encode(x, y);
            ASSERT_LT(code, 65536u);
            ASSERT_EQ(nile::morton_decode(code), (nile::morton_point{x, y}));
        }
    EXPECT_EQ(nile::morton_decode(nile::morton_encode(65535, 40000)), (nile::morton_point{65535, 40000}));
    EXPECT_EQ(nile::morton_decode(~0ull), (nile::morton_point{0xffffffffu, 0xffffffffu}));
}

TEST(Bits, PowersOfTwoAndLogarithms) {
    EXPECT_TRUE(nile::is_power_of_two(1));
    EXPECT_TRUE(nile::is_power_of_two(1u << 20));
    EXPECT_FALSE(nile::is_power_of_two(0));
    EXPECT_FALSE(nile::is_power_of_two(12));
    EXPECT_EQ(nile::log2_floor(1), 0);
    EXPECT_EQ(nile::log2_floor(1023), 9);
    EXPECT_EQ(nile::log2_ceil(1), 0);
    EXPECT_EQ(nile::log2_ceil(640), 10);
    EXPECT_EQ(nile::log2_ceil(1024), 10);
    EXPECT_EQ(nile::popcount(0xf0f0ull), 8);
    EXPECT_EQ(nile::low_mask(0), 0u);
    EXPECT_EQ(nile::low_mask(64), ~0ull);
}

} // namespace
