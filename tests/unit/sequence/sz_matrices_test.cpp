#include "nile/sequence/sz.hpp"
#include "nile/sequence/sz_matrices.hpp"

#include "support/gf2_nets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace {

using nile::gf2_matrix64;
using column_list = std::vector<std::uint32_t>;

const std::vector<gf2_matrix64>& all_dims() {
    static const std::vector<gf2_matrix64> dims = [] {
        std::vector<gf2_matrix64> v;
        for (int d = 0; d < nile::sz_dimensions; ++d) v.push_back(nile::sz_matrix(d));
        return v;
    }();
    return dims;
}

std::span<const gf2_matrix64> band(int first, int count) {
    return std::span(all_dims()).subspan(static_cast<std::size_t>(first), static_cast<std::size_t>(count));
}

void expect_columns(int dim, std::size_t first, const column_list& expected) {
    const auto& m = nile::sz_matrix(dim);
    for (std::size_t j = 0; j < expected.size(); ++j)
        EXPECT_EQ(m.columns[first + j], expected[j]) << "dimension " << dim << ", column " << first + j;
}

// notes/sequences-and-zindex.md §1.3.
TEST(SzMatrices, Dimensions0To3AreThe4dSz) {
    for (std::size_t j = 0; j < 32; ++j) {
        EXPECT_EQ(nile::sz_matrix(0).columns[j], 0x80000000u >> j);
        EXPECT_EQ(nile::sz_matrix(1).columns[j], nile::gf2_pascal<64>().columns[j]);
    }
    expect_columns(2, 0,
                   {0x80000000, 0xc0000000, 0xe0000000, 0x70000000, 0x48000000, 0x8c000000, 0x9e000000, 0xe7000000,
                    0xc0800000, 0x40c00000, 0x70e00000, 0x90700000, 0x8c480000, 0xc48c0000, 0xe79e0000, 0x79e70000,
                    0x40008000, 0x8000c000, 0x9000e000, 0xe0007000, 0xc4004800, 0x48008c00, 0x79009e00, 0x9e00e700,
                    0x8040c080, 0xc08040c0, 0xe09070e0, 0x70e09070, 0x48c48c48, 0x8c48c48c, 0x9e79e79e, 0xe79e79e7});
    expect_columns(3, 0,
                   {0x80000000, 0x40000000, 0xe0000000, 0x90000000, 0x48000000, 0xc4000000, 0x9e000000, 0x79000000,
                    0xc0800000, 0x80400000, 0x70e00000, 0xe0900000, 0x8c480000, 0x48c40000, 0xe79e0000, 0x9e790000,
                    0x40008000, 0xc0004000, 0x9000e000, 0x70009000, 0xc4004800, 0x8c00c400, 0x79009e00, 0xe7007900,
                    0x8040c080, 0x40c08040, 0xe09070e0, 0x9070e090, 0x48c48c48, 0xc48c48c4, 0x9e79e79e, 0x79e79e79});
}

// notes/sequences-and-zindex.md §1.4, first 8 columns of dimensions 4–15.
TEST(SzMatrices, Dimensions4To15MatchTheRecipeTable) {
    const std::array<column_list, 12> table{{
        {0x80000000, 0x40000000, 0x20000000, 0x10000000, 0x28000000, 0x14000000, 0x62000000, 0xd1000000},
        {0x80000000, 0xc0000000, 0xa0000000, 0xf0000000, 0x28000000, 0x3c000000, 0xca000000, 0x4f000000},
        {0x80000000, 0xc0000000, 0xe0000000, 0x70000000, 0xa8000000, 0xfc000000, 0xbe000000, 0xd7000000},
        {0x80000000, 0x40000000, 0xe0000000, 0x90000000, 0xa8000000, 0x54000000, 0x3e000000, 0x29000000},
        {0x80000000, 0x40000000, 0x20000000, 0x10000000, 0x18000000, 0x34000000, 0xd2000000, 0xb1000000},
        {0x80000000, 0xc0000000, 0xa0000000, 0xf0000000, 0x78000000, 0x9c000000, 0x1a000000, 0x2f000000},
        {0x80000000, 0xc0000000, 0xe0000000, 0x70000000, 0x38000000, 0x1c000000, 0xae000000, 0xf7000000},
        {0x80000000, 0x40000000, 0xe0000000, 0x90000000, 0xd8000000, 0xb4000000, 0xce000000, 0x89000000},
        {0x80000000, 0x40000000, 0x20000000, 0x10000000, 0x38000000, 0x24000000, 0xb2000000, 0x61000000},
        {0x80000000, 0xc0000000, 0xa0000000, 0xf0000000, 0xd8000000, 0x6c000000, 0x7a000000, 0x9f000000},
        {0x80000000, 0xc0000000, 0xe0000000, 0x70000000, 0xd8000000, 0x6c000000, 0x8e000000, 0xc7000000},
        {0x80000000, 0x40000000, 0xe0000000, 0x90000000, 0x38000000, 0x24000000, 0x6e000000, 0xd9000000},
    }};
    for (int d = 4; d < 16; ++d) expect_columns(d, 0, table[static_cast<std::size_t>(d - 4)]);
}

// Columns 32–63 of dimensions 0–3, from the 4D definition written out entry by entry with 2×2
// integer matrices (independent of the construction's field arithmetic): block (i, j) of rows 2i,
// 2i+1 and index bits 2j, 2j+1 is B·σ^(j−i) where i ⊆ j bitwise (Lucas), else 0, with σ = (0, 1,
// α, α²)[r], α = [0 1; 1 1] and B = [1 1; 0 1] for r = 1, 2, else I.
using mat2 = std::array<std::array<int, 2>, 2>;

mat2 times(const mat2& a, const mat2& b) {
    mat2 r{};
    for (std::size_t i = 0; i < 2; ++i)
        for (std::size_t j = 0; j < 2; ++j) r[i][j] = (a[i][0] * b[0][j] + a[i][1] * b[1][j]) % 2;
    return r;
}

std::uint32_t direct_4d_column(int r, int column) {
    constexpr mat2 identity{{{1, 0}, {0, 1}}}, zero{}, alpha{{{0, 1}, {1, 1}}}, p2{{{1, 1}, {0, 1}}};
    const std::array<mat2, 4> sigma{zero, identity, alpha, times(alpha, alpha)};
    const int j = column / 2;
    const auto c = static_cast<std::size_t>(column % 2);
    std::uint32_t word = 0;
    for (int i = 0; i < 16; ++i) {
        if ((i & ~j) != 0) continue;
        mat2 block = identity; // σ^0 = I, also for σ = 0
        for (int e = 0; e < j - i; ++e) block = times(block, sigma[static_cast<std::size_t>(r)]);
        if (r == 1 || r == 2) block = times(p2, block);
        for (std::size_t row = 0; row < 2; ++row)
            if (block[row][c]) word |= 0x80000000u >> (2 * static_cast<std::size_t>(i) + row);
    }
    return word;
}

TEST(SzMatrices, HighColumnsOf4dSzFollowTheDirectFormula) {
    for (int r = 0; r < 4; ++r)
        for (int j = 0; j < 64; ++j)
            EXPECT_EQ(nile::sz_matrix(r).columns[static_cast<std::size_t>(j)], direct_4d_column(r, j))
                << "dimension " << r << ", column " << j;
    // Spelled out, for readers: the identity has nothing there, P repeats with period 32.
    for (std::size_t j = 32; j < 64; ++j) {
        EXPECT_EQ(nile::sz_matrix(0).columns[j], 0u);
        EXPECT_EQ(nile::sz_matrix(1).columns[j], nile::sz_matrix(1).columns[j - 32]);
    }
    expect_columns(2, 32,
                   {0xc0000000, 0x40000000, 0x70000000, 0x90000000, 0x8c000000, 0xc4000000, 0xe7000000, 0x79000000});
}

// Columns 32–63 of dimensions beyond the 4D set, pinned as computed by this construction when it
// was written. What makes them right is checked below, independently of these numbers: every pair
// stays a (0,m,2)-net for m up to 64 (which involves these columns), and the product structure
// is pinned through columns 0–31 by the recipe table.
TEST(SzMatrices, HighColumnsArePinned) {
    expect_columns(4, 32,
                   {0xe0000000, 0x90000000, 0x50000000, 0xf0000000, 0x5e000000, 0xf9000000, 0xc5000000, 0x8f000000,
                    0xc0e00000, 0x80900000, 0x30500000, 0x20f00000, 0x3c5e0000, 0x28f90000, 0xb3c50000, 0x628f0000,
                    0xb000e000, 0x60009000, 0x90005000, 0x7000f000, 0x9b005e00, 0x7600f900, 0xf900c500, 0xa7008f00,
                    0xf0b0c0e0, 0xa0608090, 0x80903050, 0x407020f0, 0x8f9b3c5e, 0x4a7628f9, 0x28f9b3c5, 0x14a7628f});
    expect_columns(17, 32,
                   {0x28000000, 0x3c000000, 0xca000000, 0x4f000000, 0xd2000000, 0x63000000, 0x7c000000, 0x94000000,
                    0xfa280000, 0x5f3c0000, 0xb6ca0000, 0xdb4f0000, 0x4fd20000, 0x85630000, 0x5b7c0000, 0xad940000,
                    0xb5002800, 0xda003c00, 0xed00ca00, 0x76004f00, 0xdb00d200, 0x6d006300, 0x7e007c00, 0x97009400,
                    0x6eb5fa28, 0xb7da5f3c, 0x93edb6ca, 0xe176db4f, 0x76db4fd2, 0x9b6d8563, 0x197e5b7c, 0x2e97ad94});
    expect_columns(255, 32,
                   {0xe7000000, 0x9e000000, 0xaf000000, 0x5a000000, 0xd2000000, 0xb1000000, 0xcd000000, 0x8b000000,
                    0x7fe70000, 0xea9e0000, 0xf1af0000, 0xa35a0000, 0x30d20000, 0x20b10000, 0x60cd0000, 0xd08b0000,
                    0x0300e700, 0x02009e00, 0x0600af00, 0x0d005a00, 0x9a00d200, 0x7500b100, 0x5300cd00, 0xf2008b00,
                    0x43037fe7, 0xc202ea9e, 0x9606f1af, 0x7d0da35a, 0xbe9a30d2, 0x697520b1, 0x8a5360cd, 0x45f2d08b});
}

TEST(SzMatrices, EveryDimensionIsUnitUpperTriangular) {
    for (int d = 0; d < nile::sz_dimensions; ++d)
        EXPECT_TRUE(nile::gf2_is_unit_upper_triangular(nile::sz_matrix(d))) << "dimension " << d;
}

// Paper eq. 13 on the first 32 columns (the truncated high columns also depend on rows 32–63).
TEST(SzMatrices, PascalLinksEveryPair) {
    for (int d = 0; d < nile::sz_dimensions; d += 2)
        EXPECT_EQ(nile::gf2_pascal() * nile::gf2_leading_columns(nile::sz_matrix(d)),
                  nile::gf2_leading_columns(nile::sz_matrix(d + 1)))
            << "pair " << d;
}

TEST(SzMatrices, EveryPairIsADyadic02Sequence) {
    for (int d = 0; d < nile::sz_dimensions; d += 2)
        for (int m = 1; m <= 64; ++m)
            EXPECT_TRUE(nile::test::is_digital_net(band(d, 2), 1, m)) << "pair " << d << ", m " << m;
}

TEST(SzMatrices, EveryQuadrupleIsABase4_04Sequence) {
    for (int d = 0; d < nile::sz_dimensions; d += 4)
        for (int m = 1; m <= 16; ++m)
            EXPECT_TRUE(nile::test::is_digital_net(band(d, 4), 2, m)) << "quadruple " << d << ", m " << m;
}

TEST(SzMatrices, Every16TupleIsABase16_016Sequence) {
    for (int d = 0; d < nile::sz_dimensions; d += 16)
        for (int m = 1; m <= 4; ++m)
            EXPECT_TRUE(nile::test::is_digital_net(band(d, 16), 4, m)) << "band " << d << ", m " << m;
}

TEST(SzMatrices, All256DimensionsAreABase256_0m256Net) {
    for (int m = 1; m <= 2; ++m) EXPECT_TRUE(nile::test::is_digital_net(band(0, 256), 8, m)) << "m " << m;
}

// The net checker can fail: across bands the first 4 columns coincide (notes §1.4), and no three
// dimensions form a base-2 (0,3)-sequence.
TEST(SzMatrices, CrossBandPairsAndTriplesAreNotNets) {
    const std::array<gf2_matrix64, 2> cross{nile::sz_matrix(0), nile::sz_matrix(4)};
    EXPECT_GT(nile::test::digital_t_value(std::span<const gf2_matrix64>(cross), 1, 4), 0);
    bool every_m = true;
    for (int m = 1; m <= 16; ++m) every_m = every_m && nile::test::is_digital_net(band(0, 3), 1, m);
    EXPECT_FALSE(every_m);
}

// The tower's constants follow the documented rule, and GF(256) has no zero divisors (so each
// x² + x + c_L is irreducible).
TEST(SzMatrices, TowerIsAField) {
    using namespace nile::sz_detail;
    EXPECT_EQ(field_c(2), field_mul(1, field_c(1), 2));
    EXPECT_EQ(field_c(3), field_mul(2, field_c(2), 4));
    for (std::uint32_t x = 1; x < 256; ++x)
        for (std::uint32_t y = 1; y < 256; ++y) ASSERT_NE(field_mul(3, x, y), 0u) << x << " * " << y;
}

} // namespace
