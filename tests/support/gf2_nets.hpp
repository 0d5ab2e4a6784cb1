// Rank-based (t,m,s)-net checks of digital sequences over GF(2), in any base 2^k (notes/elements.md
// §3.5): the first 2^(k·m) points form a (t,m,s)-net in base 2^k iff, for every split of m − t
// digits over the s dimensions, the stacked leading rows have full rank over the first k·m columns.
#pragma once

#include "nile/core/gf2_matrix.hpp"
#include "nile/core/gf2_row_basis.hpp"

#include <algorithm>
#include <cstdint>
#include <span>

namespace nile::test {

namespace detail {

// Depth-first over the digit splits: dimension i takes d of the remaining digits (its first k·d
// rows). A dependent row fails every split that contains it, so the search stops there. Digits
// beyond the matrices' 32 rows are unknown: a split that needs them is checked on the rows that
// exist (a dependency there already fails it).
template <std::size_t Columns>
bool all_splits_independent(std::span<const gf2_matrix<Columns>> dims, std::size_t i, int k, int cols, int remaining,
                            gf2_row_basis basis) {
    const int digits = std::min(remaining, gf2_rows / k);
    const bool last = i + 1 == dims.size();
    for (int d = 0; d <= digits; ++d) {
        if (d > 0)
            for (int r = k * (d - 1); r < k * d; ++r)
                if (!basis.insert(gf2_row(dims[i], r, cols))) return false;
        if (!last && !all_splits_independent(dims, i + 1, k, cols, remaining - d, basis)) return false;
    }
    return true;
}

} // namespace detail

/// Whether the points [0, 2^(k·m)) of the digital sequence with generator matrices `dims` form a
/// (t, m, s)-net in base 2^k (s = dims.size(), k·m ≤ Columns). Splits that would need more than
/// 32/k digits in one dimension are beyond the matrices' precision and not checked.
template <std::size_t Columns>
bool is_digital_net(std::span<const gf2_matrix<Columns>> dims, int k, int m, int t = 0) {
    return detail::all_splits_independent(dims, 0, k, k * m, m - t, gf2_row_basis{});
}

/// The smallest t for which is_digital_net holds.
template <std::size_t Columns>
int digital_t_value(std::span<const gf2_matrix<Columns>> dims, int k, int m) {
    int t = 0;
    while (!is_digital_net(dims, k, m, t)) ++t;
    return t;
}

} // namespace nile::test
