// Static interval order (DESIGN §4, paper end of §3.4) checked at compile time. A linear element's
// slice of a V-interval of level ℓ is its first ℓ output digits (2D: x and y interleaved, x first,
// as digits.hpp reads them), so the order holds at level ℓ iff those digits depend only on V's
// first ℓ digits (finite-row) and the leading ℓ × ℓ block is invertible (a bijection onto the
// slices); upper-triangularity is not the criterion. Hash-scrambled elements hold it by
// construction (a trait, confirmed by their property tests); table elements walk their own tree.
#pragma once

#include "nile/core/gf2_matrix.hpp"
#include "nile/element/element.hpp"

#include <concepts>
#include <cstddef>
#include <cstdint>

namespace nile {

/// A GF(2)-linear element: `matrix` (1D) or `matrix_x`, `matrix_y` (2D) over V's binary digits,
/// column j = digit j (0 = the first), word bit 31 = the first output digit of the axis.
template <class E>
concept linear_element = (E::digit_base == 2 &&
                          requires {
                              { E::matrix } -> std::convertible_to<gf2_matrix32>;
                          }) ||
                         (E::digit_base == 4 && requires {
                             { E::matrix_x } -> std::convertible_to<gf2_matrix32>;
                             { E::matrix_y } -> std::convertible_to<gf2_matrix32>;
                         });

namespace detail {

/// The element's output digit string as one matrix over V's digits: row i = output digit i (a 2D
/// element's axes interleaved, x first, as digits.hpp's interleave writes a point), column j =
/// V's digit j.
template <linear_element E>
constexpr gf2_matrix32 output_digits() noexcept {
    if constexpr (E::digit_base == 2) {
        return E::matrix;
    } else {
        gf2_matrix32 out;
        for (std::size_t j = 0; j < 32; ++j)
            out.columns[j] = interleave({E::matrix_x.columns[j], E::matrix_y.columns[j]});
        return out;
    }
}

/// The first binary level ℓ (1..32) at which the output digits break static order, 0 if none:
/// a digit before ℓ reads a V digit from ℓ on (not finite-row), or the leading ℓ × ℓ block is
/// singular (not a bijection onto the slices).
constexpr int first_failing_binary_level(const gf2_matrix32& digits) noexcept {
    for (int level = 1; level <= 32; ++level) {
        for (int j = level; j < 32; ++j)
            if (leading_bits(digits.columns[static_cast<std::size_t>(j)], level) != 0) return level;
        if (gf2_rank(digits, level, level) != level) return level;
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
        const int bits = detail::first_failing_binary_level(detail::output_digits<E>());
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
