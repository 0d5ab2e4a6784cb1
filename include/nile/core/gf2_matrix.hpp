// Constexpr GF(2) generator matrices with 32 rows and 32 or 64 columns.
// Storage follows DESIGN §2: column word C[j] belongs to index bit j (LSB = 0); bit 31 of a word is
// row 0, the first output digit. Evaluating a sequence is `V = XOR of C[j] over set bits j of n`.
#pragma once

#include "nile/core/bits.hpp"

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace nile {

inline constexpr int gf2_rows = 32;

template <std::size_t Columns>
struct gf2_matrix {
    static_assert(Columns == 32 || Columns == 64, "nile::gf2_matrix has 32 or 64 columns");
    static constexpr std::size_t columns_count = Columns;
    std::array<std::uint32_t, Columns> columns{};

    /// Entry (row, column) as 0 or 1.
    constexpr int at(int row, int column) const noexcept {
        return static_cast<int>((columns[static_cast<std::size_t>(column)] >> (31 - row)) & 1u);
    }
    constexpr void set(int row, int column, int bit) noexcept {
        auto& word = columns[static_cast<std::size_t>(column)];
        const std::uint32_t mask = 1u << (31 - row);
        word = bit ? (word | mask) : (word & ~mask);
    }
    friend constexpr bool operator==(const gf2_matrix&, const gf2_matrix&) = default;
};

using gf2_matrix32 = gf2_matrix<32>;
using gf2_matrix64 = gf2_matrix<64>;

constexpr gf2_matrix32 gf2_identity() noexcept {
    gf2_matrix32 m;
    for (int j = 0; j < 32; ++j) m.columns[static_cast<std::size_t>(j)] = 1u << (31 - j);
    return m;
}

/// The binary Pascal matrix P (Sobol' dimension 1): entry (r, j) = C(j, r) mod 2, which by Lucas'
/// theorem is 1 iff the bits of r are a subset of the bits of j.
template <std::size_t Columns = 32>
constexpr gf2_matrix<Columns> gf2_pascal() noexcept {
    gf2_matrix<Columns> m;
    for (int j = 0; j < static_cast<int>(Columns); ++j)
        for (int r = 0; r < 32; ++r) m.set(r, j, (r & ~j) == 0);
    return m;
}

/// V = C · n: the XOR of the columns selected by the set bits of the index (branch-free).
template <std::size_t Columns>
constexpr std::uint32_t gf2_apply_index(const gf2_matrix<Columns>& m, std::uint64_t index) noexcept {
    std::uint32_t v = 0;
    for (std::size_t j = 0; j < Columns; ++j) v ^= m.columns[j] & (0u - static_cast<std::uint32_t>((index >> j) & 1u));
    return v;
}

/// V = C · n for the columns of C at `columns` (one per index bit up to n's highest set bit): one
/// XOR per set bit, the fewer the sparser the index. How a sequence is evaluated where it has no
/// byte tables: Sobol' dimensions past them, SZ on a GPU (sequence/device_sequence.hpp).
constexpr std::uint32_t gf2_apply_set_bits(const std::uint32_t* columns, std::uint64_t index) noexcept {
    std::uint32_t v = 0;
    for (; index != 0; index &= index - 1) v ^= columns[std::countr_zero(index)];
    return v;
}

/// A · x where x is a 32-digit vector stored MSB-first like the matrix's own output words
/// (component r = bit 31 - r). Used to compose matrices: (A·B).C[j] = A · B.C[j].
constexpr std::uint32_t gf2_apply_digits(const gf2_matrix32& a, std::uint32_t digits) noexcept {
    return gf2_apply_index(a, reverse_bits(digits));
}

/// Matrix product A · B (32×32 times 32×N).
template <std::size_t Columns>
constexpr gf2_matrix<Columns> operator*(const gf2_matrix32& a, const gf2_matrix<Columns>& b) noexcept {
    gf2_matrix<Columns> r;
    for (std::size_t j = 0; j < Columns; ++j) r.columns[j] = gf2_apply_digits(a, b.columns[j]);
    return r;
}

/// Rank of the sub-matrix made of the first `rows` rows and the first `cols` columns.
template <std::size_t Columns>
constexpr int gf2_rank(const gf2_matrix<Columns>& m, int rows = 32, int cols = static_cast<int>(Columns)) noexcept {
    // XOR basis of the truncated column words, keyed by their leading bit.
    std::array<std::uint32_t, 32> basis{};
    const std::uint32_t row_mask = rows >= 32 ? ~0u : ~(~0u >> rows);
    int rank = 0;
    for (int j = 0; j < cols; ++j) {
        std::uint32_t w = m.columns[static_cast<std::size_t>(j)] & row_mask;
        for (int b = 31; b >= 0 && w != 0; --b) {
            if (!((w >> b) & 1u)) continue;
            auto& slot = basis[static_cast<std::size_t>(b)];
            if (slot == 0) {
                slot = w;
                ++rank;
                w = 0;
            } else {
                w ^= slot;
            }
        }
    }
    return rank;
}

/// Row r depends only on index bits j >= r (entries below the diagonal are zero).
template <std::size_t Columns>
constexpr bool gf2_is_upper_triangular(const gf2_matrix<Columns>& m) noexcept {
    for (int j = 0; j < 32; ++j)
        for (int r = j + 1; r < 32; ++r)
            if (m.at(r, j)) return false;
    return true;
}

template <std::size_t Columns>
constexpr bool gf2_is_unit_upper_triangular(const gf2_matrix<Columns>& m) noexcept {
    if (!gf2_is_upper_triangular(m)) return false;
    for (int d = 0; d < 32; ++d)
        if (!m.at(d, d)) return false;
    return true;
}

/// The inverse of a 32×32 matrix; `invertible` is false (and `inverse` unspecified) when singular.
struct gf2_inverse_result {
    gf2_matrix32 inverse;
    bool invertible;
};

constexpr gf2_inverse_result gf2_inverse(const gf2_matrix32& m) noexcept {
    // Gauss–Jordan on rows: row r of A as a word whose bit j is column j, augmented with I.
    std::array<std::uint32_t, 32> a{}, inv{};
    for (int r = 0; r < 32; ++r) {
        for (int j = 0; j < 32; ++j) a[static_cast<std::size_t>(r)] |= static_cast<std::uint32_t>(m.at(r, j)) << j;
        inv[static_cast<std::size_t>(r)] = 1u << r;
    }
    for (int c = 0; c < 32; ++c) {
        int pivot = -1;
        for (int r = c; r < 32 && pivot < 0; ++r)
            if ((a[static_cast<std::size_t>(r)] >> c) & 1u) pivot = r;
        if (pivot < 0) return {gf2_matrix32{}, false};
        std::swap(a[static_cast<std::size_t>(c)], a[static_cast<std::size_t>(pivot)]);
        std::swap(inv[static_cast<std::size_t>(c)], inv[static_cast<std::size_t>(pivot)]);
        for (int r = 0; r < 32; ++r) {
            if (r != c && ((a[static_cast<std::size_t>(r)] >> c) & 1u)) {
                a[static_cast<std::size_t>(r)] ^= a[static_cast<std::size_t>(c)];
                inv[static_cast<std::size_t>(r)] ^= inv[static_cast<std::size_t>(c)];
            }
        }
    }
    gf2_matrix32 out;
    for (int r = 0; r < 32; ++r)
        for (int j = 0; j < 32; ++j) out.set(r, j, static_cast<int>((inv[static_cast<std::size_t>(r)] >> j) & 1u));
    return {out, true};
}

/// The first 32 columns of a 64-column matrix.
constexpr gf2_matrix32 gf2_leading_columns(const gf2_matrix64& m) noexcept {
    gf2_matrix32 r;
    for (std::size_t j = 0; j < 32; ++j) r.columns[j] = m.columns[j];
    return r;
}

} // namespace nile
