#include "nile/sequence/sobol.hpp"

#include "nile/core/hash.hpp"
#include "support/gf2_nets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>

namespace {

using nile::gf2_matrix64;
using joe_kuo = boost::random::detail::qrng_tables::sobol;

TEST(Sobol, TableSize) {
    EXPECT_EQ(nile::sobol_dimensions, 3667);
}

// Direction numbers by hand: v_k = m_k / 2^(k+1) with, for x^s + a_1 x^(s-1) + ... + 1,
// m_k = m_(k-s) ^ (m_(k-s) << s) ^ XOR a_i (m_(k-i) << i).
//  dim 2, x^2 + x + 1, m = 1, 3:  m_2 = 1^4^6 = 3, m_3 = 3^12^6 = 9, m_4 = 3^12^18 = 29,
//         m_5 = 9^36^58 = 23, m_6 = 29^116^46 = 71, m_7 = 23^92^142 = 197   (notes/elements.md §3.1)
//  dim 3, x^3 + x + 1, m = 1, 3, 1:  m_3 = 1^8^12 = 5, m_4 = 3^24^4 = 31, m_5 = 1^8^20 = 29,
//         m_6 = 5^40^124 = 81, m_7 = 31^248^116 = 147
TEST(Sobol, FirstDimensionsMatchJoeKuo) {
    const auto& i = nile::sobol_matrix(0);
    const auto& p = nile::sobol_matrix(1);
    for (std::size_t j = 0; j < 32; ++j) {
        EXPECT_EQ(i.columns[j], 0x80000000u >> j);
        EXPECT_EQ(i.columns[32 + j], 0u);
    }
    EXPECT_EQ(p, nile::gf2_pascal<64>());
    const std::array<std::uint32_t, 8> dim2{0x80000000, 0xc0000000, 0x60000000, 0x90000000,
                                            0xe8000000, 0x5c000000, 0x8e000000, 0xc5000000};
    const std::array<std::uint32_t, 8> dim3{0x80000000, 0xc0000000, 0x20000000, 0x50000000,
                                            0xf8000000, 0x74000000, 0xa2000000, 0x93000000};
    for (std::size_t j = 0; j < 8; ++j) {
        EXPECT_EQ(nile::sobol_matrix(2).columns[j], dim2[j]) << "column " << j;
        EXPECT_EQ(nile::sobol_matrix(3).columns[j], dim3[j]) << "column " << j;
    }
}

// The recurrence in terms of the 32-digit columns themselves, v_k = v_(k-s) ^ (v_(k-s) >> s) ^
// XOR a_i v_(k-i), is exact after truncation (digit r of v_k needs only digits <= r); it pins
// the continuation to columns 32–63 for every dimension.
TEST(Sobol, ColumnsFollowTheDirectionRecurrence) {
    for (int d = 1; d < nile::sobol_dimensions; ++d) {
        const auto n = static_cast<std::size_t>(d - 1);
        const unsigned poly = joe_kuo::polynomial(n);
        const int s = nile::log2_floor(poly);
        const auto& c = nile::sobol_matrix(d).columns;
        for (int k = 0; k < s; ++k)
            ASSERT_EQ(c[static_cast<std::size_t>(k)], std::uint32_t(joe_kuo::minit(n, static_cast<std::size_t>(k)))
                                                          << (31 - k))
                << "dimension " << d << ", column " << k;
        for (int k = s; k < 64; ++k) {
            const std::uint32_t back = c[static_cast<std::size_t>(k - s)];
            std::uint32_t v = back ^ (back >> s);
            for (int i = 1; i < s; ++i)
                if ((poly >> (s - i)) & 1u) v ^= c[static_cast<std::size_t>(k - i)];
            ASSERT_EQ(c[static_cast<std::size_t>(k)], v) << "dimension " << d << ", column " << k;
        }
    }
}

TEST(Sobol, EveryDimensionIsUnitUpperTriangular) {
    for (int d = 0; d < nile::sobol_dimensions; ++d)
        ASSERT_TRUE(nile::gf2_is_unit_upper_triangular(nile::sobol_matrix(d))) << "dimension " << d;
}

TEST(Sobol, FirstPairIsA02SequenceAndThirdDimensionAddsT1) {
    const std::array<gf2_matrix64, 3> dims{nile::sobol_matrix(0), nile::sobol_matrix(1), nile::sobol_matrix(2)};
    const std::span<const gf2_matrix64> all(dims);
    for (int m = 1; m <= 64; ++m) EXPECT_TRUE(nile::test::is_digital_net(all.first(2), 1, m)) << "m " << m;
    for (int m = 2; m <= 16; ++m) EXPECT_EQ(nile::test::digital_t_value(all, 1, m), 1) << "m " << m;
}

TEST(Sobol, SampleEqualsTheMatrixProduct) {
    for (int d : {0, 1, 2, 3, 100, nile::sobol_dimensions - 1})
        for (std::uint64_t i = 0; i < 64; ++i) {
            const std::uint64_t n = nile::mix64(i);
            EXPECT_EQ(nile::sobol_sample(n, d), nile::gf2_apply_index(nile::sobol_matrix(d), n));
            EXPECT_EQ(nile::sobol_sample(n & 0xffffffffu, d),
                      nile::gf2_apply_index(nile::sobol_matrix(d), n & 0xffffffffu));
        }
}

TEST(Sobol, OutOfRangeDimensionsThrow) {
    EXPECT_THROW((void)nile::sobol_matrix(-1), std::out_of_range);
    EXPECT_THROW((void)nile::sobol_matrix(nile::sobol_dimensions), std::out_of_range);
}

} // namespace
