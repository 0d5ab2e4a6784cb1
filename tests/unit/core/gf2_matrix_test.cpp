#include "nile/core/gf2_matrix.hpp"

#include <gtest/gtest.h>

namespace {

using nile::gf2_matrix32;

TEST(Gf2Matrix, IdentityEvaluatesToTheRadicalInverse) {
    constexpr auto id = nile::gf2_identity();
    EXPECT_EQ(nile::gf2_apply_index(id, 1), 0x80000000u);
    EXPECT_EQ(nile::gf2_apply_index(id, 6), 0x60000000u);
    EXPECT_EQ(nile::gf2_apply_index(id, 0x12345678), nile::reverse_bits(0x12345678u));
}

TEST(Gf2Matrix, PascalIsAnInvolutionWithKnownColumns) {
    constexpr auto p = nile::gf2_pascal();
    EXPECT_EQ(p.columns[0], 0x80000000u);
    EXPECT_EQ(p.columns[1], 0xc0000000u);
    EXPECT_EQ(p.columns[2], 0xa0000000u);
    EXPECT_EQ(p.columns[3], 0xf0000000u);
    EXPECT_EQ(p.columns[31], 0xffffffffu);
    static_assert(p * p == nile::gf2_identity(), "P^2 = I over GF(2)");
    EXPECT_TRUE(nile::gf2_is_unit_upper_triangular(p));
}

TEST(Gf2Matrix, ProductMatchesComposedEvaluation) {
    constexpr auto p = nile::gf2_pascal();
    gf2_matrix32 a;
    for (int j = 0; j < 32; ++j)
        a.columns[static_cast<std::size_t>(j)] = 0x9e3779b9u * static_cast<std::uint32_t>(j + 1) ^ 0x7f4a7c15u;
    const auto pa = p * a;
    for (std::uint64_t n : {1ull, 5ull, 0xdeadbeefull, 0xffffffffull})
        EXPECT_EQ(nile::gf2_apply_index(pa, n), nile::gf2_apply_digits(p, nile::gf2_apply_index(a, n)));
}

TEST(Gf2Matrix, RankOfLeadingBlocks) {
    constexpr auto p = nile::gf2_pascal();
    EXPECT_EQ(nile::gf2_rank(p), 32);
    EXPECT_EQ(nile::gf2_rank(nile::gf2_identity(), 5, 5), 5);
    EXPECT_EQ(nile::gf2_rank(nile::gf2_identity(), 5, 3), 3);
    EXPECT_EQ(nile::gf2_rank(gf2_matrix32{}), 0);
    gf2_matrix32 twin; // two equal columns: rank 1
    twin.columns[0] = twin.columns[1] = 0x80000001u;
    EXPECT_EQ(nile::gf2_rank(twin), 1);
    // Row restriction: P's first row is all ones, so 1 row of P has rank 1 over any columns.
    EXPECT_EQ(nile::gf2_rank(p, 1, 32), 1);
}

TEST(Gf2Matrix, InverseOfPascalIsPascalAndSingularIsReported) {
    constexpr auto p = nile::gf2_pascal();
    constexpr auto inv = nile::gf2_inverse(p);
    static_assert(inv.invertible);
    EXPECT_EQ(inv.inverse, p);
    gf2_matrix32 a = nile::gf2_identity();
    a.columns[9] = a.columns[3]; // now singular
    EXPECT_FALSE(nile::gf2_inverse(a).invertible);
    gf2_matrix32 b = nile::gf2_identity();
    b.columns[20] ^= 0xffff0000u;
    const auto binv = nile::gf2_inverse(b);
    ASSERT_TRUE(binv.invertible);
    EXPECT_EQ(binv.inverse * b, nile::gf2_identity());
    EXPECT_EQ(b * binv.inverse, nile::gf2_identity());
}

TEST(Gf2Matrix, TriangularityDetectsEntriesBelowTheDiagonal) {
    auto m = nile::gf2_identity();
    EXPECT_TRUE(nile::gf2_is_unit_upper_triangular(m));
    m.set(3, 2, 1); // row 3 depends on index bit 2 < 3
    EXPECT_FALSE(nile::gf2_is_upper_triangular(m));
    auto z = nile::gf2_identity();
    z.set(4, 4, 0);
    EXPECT_TRUE(nile::gf2_is_upper_triangular(z));
    EXPECT_FALSE(nile::gf2_is_unit_upper_triangular(z));
}

TEST(Gf2Matrix, SixtyFourColumnsEvaluateHighIndexBits) {
    nile::gf2_matrix64 m;
    m.columns[0] = 0x80000000u;
    m.columns[40] = 0x0000ffffu;
    EXPECT_EQ(nile::gf2_apply_index(m, (1ull << 40) | 1u), 0x8000ffffu);
    EXPECT_EQ(nile::gf2_leading_columns(m).columns[0], 0x80000000u);
}

} // namespace
