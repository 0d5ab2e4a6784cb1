// Static interval order (DESIGN §4, paper end of §3.4) checked at compile time. A linear element's
// slice of a V-interval of level ℓ is its first ℓ output digits (2D: x and y interleaved, x first,
// as digits.hpp reads them), so the order holds at level ℓ iff those digits depend only on V's
// first ℓ digits (finite-row) and the leading ℓ × ℓ block is invertible (a bijection onto the
// slices); upper-triangularity is not the criterion. Hash-scrambled elements hold it by
// construction (a trait, confirmed by their property tests); table elements walk their own tree.
#pragma once

#include "nile/core/gf2_matrix.hpp"
#include "nile/element/element.hpp"

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace nile {

/// A GF(2)-linear element: `matrix` (1D) or `matrix_x`, `matrix_y` (2D) over V's binary digits,
/// column j = digit j (0 = the first), word bit 31 = the first output digit of the axis.
template <class E>
concept linear_element =
    (E::digit_base == 2 && requires { { E::matrix } -> std::convertible_to<gf2_matrix32>; }) ||
    (E::digit_base == 4 && requires {
        { E::matrix_x } -> std::convertible_to<gf2_matrix32>;
        { E::matrix_y } -> std::convertible_to<gf2_matrix32>;
    });

namespace detail {

/// Row r of a matrix as a word whose bit j is column j (V's digit j).
constexpr std::uint32_t digit_row(const gf2_matrix32& m, int r) noexcept {
    std::uint32_t w = 0;
    for (int j = 0; j < 32; ++j) w |= static_cast<std::uint32_t>(m.at(r, j)) << j;
    return w;
}

/// The element's output digit string, one row per digit (a 2D element's 16 digits per axis).
template <linear_element E>
constexpr std::array<std::uint32_t, 32> output_rows() noexcept {
    std::array<std::uint32_t, 32> rows{};
    for (int i = 0; i < 32; ++i) {
        if constexpr (E::digit_base == 2)
            rows[static_cast<std::size_t>(i)] = digit_row(E::matrix, i);
        else
            rows[static_cast<std::size_t>(i)] = digit_row(i % 2 == 0 ? E::matrix_x : E::matrix_y, i / 2);
    }
    return rows;
}

/// Rank of the first `n` rows restricted to their first `n` columns.
constexpr int leading_rank(std::array<std::uint32_t, 32> rows, int n) noexcept {
    int rank = 0;
    for (int c = 0; c < n; ++c) {
        for (int r = rank; r < n; ++r) {
            auto& row = rows[static_cast<std::size_t>(r)];
            if (!(row >> c & 1u)) continue;
            std::swap(row, rows[static_cast<std::size_t>(rank)]);
            for (int o = 0; o < n; ++o)
                if (o != rank && (rows[static_cast<std::size_t>(o)] >> c & 1u))
                    rows[static_cast<std::size_t>(o)] ^= rows[static_cast<std::size_t>(rank)];
            ++rank;
            break;
        }
    }
    return rank;
}

/// The first binary level ℓ (1..32) at which the digit rows break static order, 0 if none.
constexpr int first_failing_binary_level(const std::array<std::uint32_t, 32>& rows) noexcept {
    for (int level = 1; level <= 32; ++level) {
        const std::uint32_t later_digits = level == 32 ? 0u : ~((1u << level) - 1u);
        for (int i = 0; i < level; ++i)
            if (rows[static_cast<std::size_t>(i)] & later_digits) return level;
        if (leading_rank(rows, level) != level) return level;
    }
    return 0;
}

} // namespace detail

/// The first level at which element E breaks static interval order, 0 if it keeps it at every
/// level, counted in E's own digits: binary levels for a 1D element, base-4 levels for a 2D one,
/// where a break at the half level 2k − 1 (binary) is reported at base-4 level k, the first whole
/// level whose slice tree it spoils. A table element supplies its own walk as
/// `static constexpr int first_order_violation()`, counted the same way.
template <class E>
constexpr int first_order_violation() noexcept {
    if constexpr (E::order == order_proof::by_construction) {
        return 0;
    } else if constexpr (E::order == order_proof::table) {
        return E::first_order_violation();
    } else {
        static_assert(linear_element<E>, "nile: a linear (or violating) element exposes its GF(2) matrices");
        const int bits = detail::first_failing_binary_level(detail::output_rows<E>());
        return E::digit_base == 2 ? bits : (bits + 1) / 2;
    }
}

/// Instantiated with the first failing level of element E bound to SZ dimension Dim: the
/// instantiation is the compile error, and its arguments say which element, where and at which
/// level (e.g. static_order_violation<nile::element::sobol2, 1, 1>).
template <class E, int Dim, int Level>
struct static_order_violation {
    static_assert(Level == 0, "nile: element violates static interval order (DESIGN §4); the template "
                              "arguments are the element, its SZ dimension and the first failing level");
    static constexpr bool reported = true;
};

/// True for an element with static interval order; a compile error naming it otherwise.
template <class E, int Dim>
inline constexpr bool require_static_order = static_order_violation<E, Dim, first_order_violation<E>()>::reported;

} // namespace nile
