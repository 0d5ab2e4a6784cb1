#include "nile/core/gf2_pair_t_value.hpp"

#include "nile/core/hash.hpp"
#include "support/gf2_nets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace {

using nile::gf2_matrix64;

// A unit upper triangular matrix with hashed entries above the diagonal: the pairs of such
// matrices have t-values all over the range, which the fixed matrices below do not.
gf2_matrix64 hashed_unit_upper_triangular(std::uint64_t key) {
    gf2_matrix64 m;
    for (int j = 0; j < 64; ++j) {
        const auto above = static_cast<std::uint32_t>(nile::mix64(key * 64 + static_cast<std::uint64_t>(j)) >> 32);
        const std::uint32_t diagonal = j < 32 ? 0x80000000u >> j : 0u;
        const std::uint32_t rows_above = j < 32 ? ~(~0u >> j) : ~0u; // rows 0 .. j-1
        m.columns[static_cast<std::size_t>(j)] = (above & rows_above) | diagonal;
    }
    return m;
}

// The 64-column identity: index bit j is digit j, for j < 32 (the van der Corput sequence).
gf2_matrix64 identity_64() {
    gf2_matrix64 m;
    for (std::size_t j = 0; j < 32; ++j) m.columns[j] = 0x80000000u >> j;
    return m;
}

// The definition itself, by counting points: the first 2^m points form a (t,m,2)-net iff every
// box [i/2^d1, (i+1)/2^d1) × [j/2^d2, (j+1)/2^d2) with d1 + d2 = m − t holds exactly 2^t of them.
bool is_net_by_counting(const gf2_matrix64& a, const gf2_matrix64& b, int m, int t) {
    const int k = m - t;
    for (int d1 = 0; d1 <= k; ++d1) {
        const int d2 = k - d1;
        std::vector<int> count(std::size_t{1} << k, 0);
        for (std::uint64_t n = 0; n < (std::uint64_t{1} << m); ++n) {
            const std::uint64_t x = d1 == 0 ? 0 : nile::gf2_apply_index(a, n) >> (32 - d1);
            const std::uint64_t y = d2 == 0 ? 0 : nile::gf2_apply_index(b, n) >> (32 - d2);
            ++count[static_cast<std::size_t>((x << d2) | y)];
        }
        for (const int c : count)
            if (c != 1 << t) return false;
    }
    return true;
}

int t_value_by_counting(const gf2_matrix64& a, const gf2_matrix64& b, int m) {
    int t = 0;
    while (!is_net_by_counting(a, b, m, t)) ++t;
    return t;
}

TEST(Gf2PairTValue, EqualsTheCountOfPointsInElementaryBoxes) {
    std::vector<gf2_matrix64> dims{identity_64(), nile::gf2_pascal<64>()};
    for (std::uint64_t key = 1; key <= 6; ++key) dims.push_back(hashed_unit_upper_triangular(key));
    std::array<int, 11> seen{}; // how often each t occurred: the sample must not be all t = 0
    for (std::size_t i = 0; i < dims.size(); ++i)
        for (std::size_t j = 0; j < dims.size(); ++j)
            for (int m = 0; m <= 10; ++m) {
                const int t = nile::gf2_pair_t_value(dims[i], dims[j], m);
                ASSERT_EQ(t, t_value_by_counting(dims[i], dims[j], m)) << "pair " << i << ", " << j << ", m " << m;
                ++seen[static_cast<std::size_t>(t)];
            }
    for (int t = 0; t <= 4; ++t) EXPECT_GT(seen[static_cast<std::size_t>(t)], 0) << "t " << t;
}

TEST(Gf2PairTValue, KnownPairs) {
    const auto identity = identity_64(), pascal = nile::gf2_pascal<64>();
    for (int m = 0; m <= 32; ++m) {
        EXPECT_EQ(nile::gf2_pair_t_value(identity, pascal, m), 0) << "m " << m; // Sobol' dimensions 0 and 1
        EXPECT_EQ(nile::gf2_pair_t_value(identity, identity, m), m == 0 ? 0 : m - 1) << "m " << m; // the diagonal
    }
}

// A second, independent algorithm: the depth-first net check of tests/support over all splits.
TEST(Gf2PairTValue, AgreesWithTheGeneralNetCheck) {
    for (std::uint64_t key = 0; key < 40; ++key) {
        const std::array<gf2_matrix64, 2> pair{hashed_unit_upper_triangular(2 * key + 100),
                                               hashed_unit_upper_triangular(2 * key + 101)};
        for (int m = 1; m <= 20; ++m)
            ASSERT_EQ(nile::gf2_pair_t_value(pair[0], pair[1], m),
                      nile::test::digital_t_value(std::span<const gf2_matrix64>(pair), 1, m))
                << "key " << key << ", m " << m;
    }
}

} // namespace
