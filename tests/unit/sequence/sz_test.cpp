#include "nile/sequence/sz.hpp"

#include "nile/core/hash.hpp"
#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

TEST(Sz, SampleEqualsTheMatrixProduct) {
    for (int d = 0; d < nile::sz_dimensions; ++d) {
        const auto& m = nile::sz_matrix(d);
        for (std::uint64_t i = 0; i < 64; ++i) {
            const std::uint64_t n64 = nile::mix64(i * 256 + static_cast<std::uint64_t>(d));
            const std::uint64_t n32 = n64 & 0xffffffffu;
            ASSERT_EQ(nile::sz_sample(n64, d), nile::gf2_apply_index(m, n64)) << "dimension " << d << ", index " << n64;
            ASSERT_EQ(nile::sz_sample(n32, d), nile::gf2_apply_index(m, n32)) << "dimension " << d << ", index " << n32;
        }
        EXPECT_EQ(nile::sz_sample(~std::uint64_t{0}, d), nile::gf2_apply_index(m, ~std::uint64_t{0}));
    }
}

TEST(Sz, OutOfRangeDimensionsThrow) {
    EXPECT_THROW((void)nile::sz_matrix(-1), std::out_of_range);
    EXPECT_THROW((void)nile::sz_matrix(nile::sz_dimensions), std::out_of_range);
    try {
        (void)nile::sz_matrix(300);
    } catch (const std::out_of_range& e) {
        EXPECT_NE(std::string(e.what()).find("300"), std::string::npos) << e.what();
    }
}

// DESIGN §2 through the fast path: an aligned block of 2^k indices above a 64-bit high part runs
// through all 2^k leading-digit values of every dimension, keeps the later digits constant, and
// each pair (2j, 2j+1) forms a dyadic (0,k,2)-net.
TEST(Sz, AlignedBlocksAboveHighBitsStayNets) {
    constexpr int k = 10;
    for (std::uint64_t high : {std::uint64_t{0}, std::uint64_t{0x3a5f9c271d4e2b} << k, ~std::uint64_t{0} << k}) {
        for (int d = 0; d < nile::sz_dimensions; d += 2) {
            std::vector<std::uint32_t> x;
            std::vector<std::array<std::uint32_t, 2>> xy;
            for (std::uint64_t s = 0; s < (1u << k); ++s) {
                const std::uint32_t a = nile::sz_sample(high | s, d), b = nile::sz_sample(high | s, d + 1);
                x.push_back(a);
                xy.push_back({a, b});
                EXPECT_EQ(a << k, nile::sz_sample(high, d) << k);
            }
            EXPECT_TRUE(nile::test::is_stratified_1d(x, k)) << "dimension " << d;
            EXPECT_TRUE(nile::test::is_dyadic_02_net(xy, k)) << "pair " << d << ", high " << high;
        }
    }
}

} // namespace
