// The t-value of the 2D net that the first 2^m points of two base-2 digital sequences form: the
// least t such that for every d1 + d2 = m − t, the first d1 rows of A and the first d2 rows of B,
// restricted to the first m index columns, are linearly independent over GF(2) (Niederreiter's
// criterion; notes/elements.md §3.5). `nile check --lint` reads SZ's pairs with it (DESIGN §3).
#pragma once

#include "nile/core/gf2_matrix.hpp"
#include "nile/core/gf2_row_basis.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

namespace nile {

/// t of the pair (a, b) at 2^m points, 0 ≤ m ≤ 32 (the matrices' rows bound the digits).
template <std::size_t Columns>
constexpr int gf2_pair_t_value(const gf2_matrix<Columns>& a, const gf2_matrix<Columns>& b, int m) noexcept {
    // Rather than test each t's splits anew, one pass per d1: reach[d1] = d1 + the most rows of B
    // that stay independent of A's first d1 rows (or −1 when those are dependent already). Row sets
    // only lose independence as they grow, so m − t (the net's strength) is the largest k with
    // reach[d1] ≥ k for every d1 ≤ k: O(m³) word operations, microseconds at m ≤ 20.
    std::array<int, gf2_rows + 1> reach{};
    for (int d1 = 0; d1 <= m; ++d1) {
        gf2_row_basis basis;
        bool independent = true;
        for (int r = 0; r < d1 && independent; ++r) independent = basis.insert(gf2_row(a, r, m));
        int d2 = 0;
        while (independent && d1 + d2 < m && basis.insert(gf2_row(b, d2, m))) ++d2;
        reach[static_cast<std::size_t>(d1)] = independent ? d1 + d2 : -1;
    }
    int strength = 0;
    int least_reach = reach[0];
    for (int k = 1; k <= m; ++k) {
        least_reach = std::min(least_reach, reach[static_cast<std::size_t>(k)]);
        if (least_reach < k) break;
        strength = k;
    }
    return m - strength;
}

} // namespace nile
