// Row spaces over GF(2): a matrix row restricted to its leading index columns as one word, and an
// echelon basis that tells whether a row depends on those added before. They are the rank tests
// behind the (t,m,s)-net criterion of digital sequences (notes/elements.md §3.5).
#pragma once

#include "nile/core/gf2_matrix.hpp"

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace nile {

/// Row `row` of `m` restricted to its first `cols` columns, as a word with bit j = column j.
template <std::size_t Columns>
constexpr std::uint64_t gf2_row(const gf2_matrix<Columns>& m, int row, int cols) noexcept {
    std::uint64_t w = 0;
    for (int j = 0; j < cols; ++j) w |= std::uint64_t(m.at(row, j)) << j;
    return w;
}

/// A GF(2) row space under construction, kept as an echelon basis keyed by each row's top bit.
class gf2_row_basis {
public:
    /// Adds a row; false when it depends on the rows added before.
    constexpr bool insert(std::uint64_t w) noexcept {
        while (w != 0) {
            auto& slot = pivot_[static_cast<std::size_t>(63 - std::countl_zero(w))];
            if (slot == 0) {
                slot = w;
                return true;
            }
            w ^= slot;
        }
        return false;
    }

private:
    std::array<std::uint64_t, 64> pivot_{};
};

} // namespace nile
