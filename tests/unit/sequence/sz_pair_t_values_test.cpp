// The t-values of every pair of SZ dimensions in 0..63 at 2^m points, m ≤ 12, held to the table of
// docs/REFERENCE.md ("Where to put coupled subspaces") and DESIGN §3 (column sharing in SZ). The
// classes are read off the dimensions' indices alone; the t-values come from the matrices.
#include "nile/core/gf2_pair_t_value.hpp"
#include "nile/sequence/sz.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace {

constexpr int max_m = 12;
constexpr int tested_dimensions = 64;

enum class pair_class : std::size_t {
    aligned_pair,      // (2j, 2j + 1)
    same_quadruple,    // the other pairs of an aligned quadruple
    multiples_of_16,   // (16i, 16j)
    cross_band,        // (k, 16j + k), k mod 16 ≠ 0
    same_residue_mod4, // equal residue mod 4 in different quadruples, not cross-band
    other,
    count
};

pair_class classify(int a, int b) {
    if (a / 2 == b / 2) return pair_class::aligned_pair;
    if (a / 4 == b / 4) return pair_class::same_quadruple;
    if (a % 16 == b % 16) return a % 16 == 0 ? pair_class::multiples_of_16 : pair_class::cross_band;
    if (a % 4 == b % 4) return pair_class::same_residue_mod4;
    return pair_class::other;
}

// The documented table: the worst t of each class at m = 1 .. 12, and up to which m every pair of
// the class has exactly that t (0: the worst is a bound only).
struct class_row {
    std::string_view name;
    std::array<int, max_m> worst;
    int exact_through;
};

constexpr std::array<class_row, static_cast<std::size_t>(pair_class::count)> table{{
    {"aligned pair", {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 12},
    {"same quadruple", {0, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 1}, 0},
    {"multiples of 16", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 12},
    {"cross-band (k, 16j + k)", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 3}, 8},
    {"equal residue mod 4", {0, 1, 2, 3, 4, 5, 6, 1, 2, 3, 4, 5}, 4},
    {"other", {0, 1, 2, 1, 2, 3, 3, 3, 4, 5, 6, 7}, 0},
}};

int t_value(int a, int b, int m) {
    return nile::gf2_pair_t_value(nile::sz_matrix(a), nile::sz_matrix(b), m);
}

TEST(SzPairTValues, MatchTheDocumentedTable) {
    std::array<std::array<int, max_m>, table.size()> worst_seen{};
    for (int a = 0; a < tested_dimensions; ++a)
        for (int b = a + 1; b < tested_dimensions; ++b) {
            const auto c = static_cast<std::size_t>(classify(a, b));
            for (int m = 1; m <= max_m; ++m) {
                const auto i = static_cast<std::size_t>(m - 1);
                const int t = t_value(a, b, m);
                if (m <= table[c].exact_through)
                    EXPECT_EQ(t, table[c].worst[i]) << table[c].name << " (" << a << ", " << b << "), m " << m;
                else
                    EXPECT_LE(t, table[c].worst[i]) << table[c].name << " (" << a << ", " << b << "), m " << m;
                worst_seen[c][i] = std::max(worst_seen[c][i], t);
            }
        }
    // The bounds are attained: the table says how bad each class gets, not merely a limit.
    for (std::size_t c = 0; c < table.size(); ++c)
        for (int m = 1; m <= max_m; ++m)
            EXPECT_EQ(worst_seen[c][static_cast<std::size_t>(m - 1)], table[c].worst[static_cast<std::size_t>(m - 1)])
                << table[c].name << ", m " << m;
}

// The premise of `nile check --lint` (DESIGN §3): at 256 points, t ≥ m/2 exactly on the cross-band
// pairs (k, 16j + k), where t = 7; every other pair has t ≤ 3.
TEST(SzPairTValues, At256PointsOnlyCrossBandPairsReachHalfOfM) {
    constexpr int m = 8;
    for (int a = 0; a < nile::sz_dimensions; ++a)
        for (int b = a + 1; b < nile::sz_dimensions; ++b) {
            const int t = t_value(a, b, m);
            if (a % 16 == b % 16)
                EXPECT_EQ(t, 7) << "(" << a << ", " << b << ")";
            else
                EXPECT_LE(t, 3) << "(" << a << ", " << b << ")";
        }
}

} // namespace
