#include "nile/pixel/zindex.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <vector>

namespace {

using nile::pixel_order;
using nile::zindex;

std::vector<std::uint64_t> all_codes(const zindex& z, std::uint64_t samples) {
    std::vector<std::uint64_t> codes;
    for (std::uint32_t y = 0; y < z.frame().height; ++y)
        for (std::uint32_t x = 0; x < z.frame().width; ++x) {
            const auto key = z.pixel(x, y);
            for (std::uint64_t s = 0; s < samples; ++s) codes.push_back(z.index(key, s));
        }
    return codes;
}

class ZIndexBySpp : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(ZIndexBySpp, BijectiveOntoTheIndexRangeForSquarePowerOfTwoImages) {
    for (auto order : {pixel_order::zorder, pixel_order::morton}) {
        const zindex z{nile::image{16, 16}, GetParam(), 7, order};
        auto codes = all_codes(z, z.spp());
        std::sort(codes.begin(), codes.end());
        for (std::size_t i = 0; i < codes.size(); ++i) ASSERT_EQ(codes[i], i);
    }
}

TEST_P(ZIndexBySpp, EachAlignedPixelBlockGetsOneAlignedIndexBlock) {
    const zindex z{nile::image{32, 32}, GetParam(), 3};
    const int m = z.log2_spp();
    for (int i = 0; i <= 5; ++i) {
        const std::uint32_t side = 1u << i;
        std::set<std::uint64_t> blocks;
        for (std::uint32_t by = 0; by < 32; by += side)
            for (std::uint32_t bx = 0; bx < 32; bx += side) {
                std::set<std::uint64_t> block_of_this;
                for (std::uint32_t y = by; y < by + side; ++y)
                    for (std::uint32_t x = bx; x < bx + side; ++x)
                        for (std::uint64_t s = 0; s < z.spp(); ++s)
                            block_of_this.insert(z.index(x, y, s) >> (m + 2 * i));
                ASSERT_EQ(block_of_this.size(), 1u) << "block side " << side << " at " << bx << "," << by;
                blocks.insert(*block_of_this.begin());
            }
        EXPECT_EQ(blocks.size(), (32u / side) * (32u / side)) << "block side " << side;
    }
}

TEST_P(ZIndexBySpp, PassesContinueIntoFreshBlocksWithoutRepeats) {
    const zindex z{nile::image{8, 8}, GetParam(), 11};
    const std::uint64_t passes = 3;
    auto codes = all_codes(z, passes * z.spp());
    std::set<std::uint64_t> unique(codes.begin(), codes.end());
    EXPECT_EQ(unique.size(), codes.size());
    // Each pass is its own scramble: within pass k a pixel's samples form one aligned block of
    // the k-th range of 2^(2r+m) codes.
    for (std::uint64_t s = 0; s < passes * z.spp(); ++s) {
        const auto n = z.index(5, 2, s);
        EXPECT_EQ(n >> z.pass_bits(), s / z.spp());
        EXPECT_EQ(n >> z.log2_spp(), z.index(5, 2, s - s % z.spp()) >> z.log2_spp());
    }
}

// A pixel key keeps the scramble of its pass-0 samples' top bits; the index of a pixel and sample
// alone scrambles every digit itself. Both must give every sample the same index, in every pass.
TEST_P(ZIndexBySpp, APixelKeyGivesEverySampleTheIndexComputedWithoutIt) {
    for (auto order : {pixel_order::zorder, pixel_order::morton}) {
        const zindex z{nile::image{7, 5}, GetParam(), 13, order};
        for (std::uint32_t y = 0; y < 5; ++y)
            for (std::uint32_t x = 0; x < 7; ++x) {
                const auto key = z.pixel(x, y);
                for (std::uint64_t s = 0; s < 3 * z.spp(); ++s)
                    ASSERT_EQ(z.index(key, s), z.index(x, y, s)) << "pixel " << x << "," << y << " sample " << s;
            }
    }
}

INSTANTIATE_TEST_SUITE_P(EvenAndOddLog2Spp, ZIndexBySpp, ::testing::Values(1u, 2u, 4u, 8u, 16u, 32u, 128u, 256u));

TEST(ZIndex, InjectiveForNonPowerOfTwoSizes) {
    for (auto size : {std::array<int, 2>{13, 7}, {1, 9}, {9, 1}, {1, 1}, {5, 33}}) {
        const zindex z{nile::image{size[0], size[1]}, 8, 1};
        auto codes = all_codes(z, 8);
        std::set<std::uint64_t> unique(codes.begin(), codes.end());
        EXPECT_EQ(unique.size(), codes.size());
        const std::uint64_t r = std::uint64_t{1} << z.log2_resolution();
        EXPECT_LT(*unique.rbegin(), r * r * 8);
        EXPECT_GE(r, static_cast<std::uint64_t>(std::max(size[0], size[1])));
        EXPECT_LT(r / 2, static_cast<std::uint64_t>(std::max(size[0], size[1])));
    }
}

// The shuffled quad-tree permutes the four children of each node differently: across the 2x2 pixel
// quads of a 64x64 image, the order of their four index blocks takes many of the 24 permutations,
// while plain Morton order always takes the same one.
TEST(ZIndex, ShuffledOrderVariesTheChildOrderPerNode) {
    for (auto order : {pixel_order::zorder, pixel_order::morton}) {
        const zindex z{nile::image{64, 64}, 4, 5, order};
        std::set<std::array<std::uint64_t, 4>> orders;
        for (std::uint32_t y = 0; y < 64; y += 2)
            for (std::uint32_t x = 0; x < 64; x += 2) {
                std::array<std::uint64_t, 4> child{};
                for (std::uint32_t c = 0; c < 4; ++c)
                    child[c] = (z.index(x + (c & 1), y + (c >> 1), 0) >> z.log2_spp()) & 3u;
                orders.insert(child);
            }
        if (order == pixel_order::zorder)
            EXPECT_EQ(orders.size(), 24u);
        else
            EXPECT_EQ(orders.size(), 1u);
    }
}

TEST(ZIndex, SeedChangesTheAssignmentButNotTheStructure) {
    const zindex a{nile::image{16, 16}, 4, 1}, b{nile::image{16, 16}, 4, 2};
    int differ = 0;
    for (std::uint32_t y = 0; y < 16; ++y)
        for (std::uint32_t x = 0; x < 16; ++x) differ += a.index(x, y, 0) != b.index(x, y, 0);
    EXPECT_GT(differ, 200);
}

TEST(ZIndex, LargestImageAndSppUseSixtyFourBitCodes) {
    const zindex z{nile::image{65536, 65536}, std::uint64_t{1} << 20, 9};
    EXPECT_EQ(z.pass_bits(), 52);
    std::set<std::uint64_t> seen;
    for (auto p : {std::array<std::uint32_t, 2>{0, 0}, {65535, 65535}, {65535, 0}, {0, 65535}, {40000, 12345}}) {
        const auto key = z.pixel(p[0], p[1]);
        const auto block = z.index(key, 0) >> 20;
        for (std::uint64_t s :
             {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{777777}, (std::uint64_t{1} << 20) - 1}) {
            const auto n = z.index(key, s);
            EXPECT_LT(n, std::uint64_t{1} << 52);
            EXPECT_EQ(n >> 20, block);
            EXPECT_TRUE(seen.insert(n).second);
        }
        // The last pass that fits: pass 2^12 - 1 lands in the top bits, pass 2^12 does not exist.
        const std::uint64_t last = (std::uint64_t{1} << 32) - 1;
        EXPECT_EQ(z.index(key, last) >> 52, (std::uint64_t{1} << 12) - 1);
        EXPECT_THROW((void)z.index(key, last + 1), std::out_of_range);
    }
    EXPECT_GE(z.index(1, 1, std::uint64_t{1} << 31), std::uint64_t{1} << 63);
}

TEST(ZIndex, BadInputIsAnError) {
    EXPECT_THROW((zindex{nile::image{4, 4}, 0, 0}), std::invalid_argument);
    EXPECT_THROW((zindex{nile::image{4, 4}, 12, 0}), std::invalid_argument);
    EXPECT_THROW((zindex{nile::image{4, 4}, (1u << 20) * 2, 0}), std::invalid_argument);
    EXPECT_THROW((nile::image{0, 4}), std::invalid_argument);
    EXPECT_THROW((nile::image{4, 65537}), std::invalid_argument);
    EXPECT_THROW((nile::image{-1, 4}), std::invalid_argument);
    EXPECT_THROW((nile::image{std::uint64_t{1} << 32, 4}), std::invalid_argument);
    const zindex z{nile::image{640, 480}, 16, 0};
    EXPECT_THROW((void)z.pixel(640, 0), std::out_of_range);
    EXPECT_THROW((void)z.pixel(0, 480), std::out_of_range);
    EXPECT_NO_THROW((void)z.pixel(639, 479));
}

TEST(ZIndex, OneByOneImageHasOnlySampleDigits) {
    const zindex z{nile::image{1, 1}, 1, 0};
    EXPECT_EQ(z.pass_bits(), 0);
    for (std::uint64_t s : {0ull, 1ull, 12345ull, ~0ull}) EXPECT_EQ(z.index(0, 0, s), s);
}

} // namespace
