// The Sobol' sequence with Joe–Kuo directions ("new-joe-kuo-6.21201", as shipped by Boost.Random in
// boost/random/detail/sobol_table.hpp): generator matrices with 64 index columns, and evaluation.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/gf2_matrix.hpp"
#include "nile/sequence/byte_tables.hpp"
#include "nile/sequence/sequence.hpp"

#include <boost/random/detail/sobol_table.hpp>

#include <array>
#include <cassert>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace nile {

namespace sobol_detail {
using joe_kuo = boost::random::detail::qrng_tables::sobol;
} // namespace sobol_detail

/// Dimensions in Boost's table (3667); dimension 0 is the van der Corput sequence (I).
inline constexpr int sobol_dimensions = static_cast<int>(sobol_detail::joe_kuo::max_dimension);

namespace sobol_detail {

// Column k is the direction number v_k = m_k / 2^(k+1), m_k odd and below 2^(k+1). For a primitive
// polynomial x^s + a_1 x^(s-1) + ... + a_(s-1) x + 1 the table gives m_0..m_(s-1), and
//   m_k = m_(k-s) ^ (m_(k-s) << s) ^ XOR_(i=1..s-1) a_i (m_(k-i) << i)
// continues them; run in 64-bit integers it gives all 64 columns exactly (bits ≥ 32 included, as
// pbrt-v4's 52-column tables do), and each column keeps its first 32 digits.
inline gf2_matrix64 build_matrix(int dim) noexcept {
    gf2_matrix64 out;
    std::array<std::uint64_t, 64> m{};
    if (dim == 0) {
        m.fill(1);
    } else {
        const auto n = static_cast<std::size_t>(dim - 1);
        const unsigned poly = joe_kuo::polynomial(n); // bit i = coefficient of x^i
        const int s = log2_floor(poly);
        for (int k = 0; k < 64; ++k) {
            const auto uk = static_cast<std::size_t>(k);
            if (k < s) {
                m[uk] = joe_kuo::minit(n, uk);
                continue;
            }
            const std::uint64_t back = m[uk - static_cast<std::size_t>(s)];
            std::uint64_t v = back ^ (back << s);
            for (int i = 1; i < s; ++i)
                if ((poly >> (s - i)) & 1u) v ^= m[uk - static_cast<std::size_t>(i)] << i;
            m[uk] = v;
        }
    }
    for (std::size_t k = 0; k < 64; ++k) out.columns[k] = static_cast<std::uint32_t>((m[k] << (63 - k)) >> 32);
    return out;
}

// Built at first use (about 4 ms): Boost's table is not constexpr, and 3667 matrices are 0.9 MiB.
struct matrix_table {
    std::array<gf2_matrix64, sobol_dimensions> dims;
    matrix_table() noexcept {
        for (std::size_t d = 0; d < dims.size(); ++d) dims[d] = build_matrix(static_cast<int>(d));
    }
};

inline const matrix_table& matrices() noexcept {
    static const matrix_table table; // in static storage, built in place
    return table;
}

// Evaluation: byte tables (as SZ's, 8 KiB per dimension) for the first 256 dimensions, the ones
// samplers draw from; beyond them a loop over the set index bits, which needs no memory beyond the
// matrices. bench/sequence_bench.cpp measures both beside a branch-free 64-column loop
// (docs/BENCHMARKS.md).
inline constexpr std::size_t tabled_dimensions = 256;

inline const gf2_byte_tables<tabled_dimensions>& tables() noexcept {
    static const gf2_byte_tables<tabled_dimensions> table{
        [](std::size_t d) -> const gf2_matrix64& { return matrices().dims[d]; }}; // built in place
    return table;
}

} // namespace sobol_detail

/// The byte tables of Sobol' dimensions [0, sobol_tabled_dimensions), the ones sobol_sample
/// evaluates by table, for callers that look them up once per sampler (sampler_core).
inline constexpr std::size_t sobol_tabled_dimensions = sobol_detail::tabled_dimensions;
inline const gf2_byte_tables<sobol_tabled_dimensions>& sobol_byte_tables() noexcept {
    return sobol_detail::tables();
}

/// Generator matrix of Sobol' dimension `dim` (32 rows, 64 index columns).
inline const gf2_matrix64& sobol_matrix(int dim) {
    if (dim < 0 || dim >= sobol_dimensions)
        throw std::out_of_range("nile::sobol_matrix: dimension " + std::to_string(dim) +
                                " is outside the Sobol' table's [0, " + std::to_string(sobol_dimensions) + ")");
    return sobol_detail::matrices().dims[static_cast<std::size_t>(dim)];
}

/// V = Sobol'_dim · index as a 32-bit fixed-point fraction. The unchecked hot path, as sz_sample:
/// dim must be in [0, sobol_dimensions) (asserted in debug builds); sobol_matrix is the checked
/// accessor.
inline std::uint32_t sobol_sample(std::uint64_t index, int dim) noexcept {
    assert(dim >= 0 && dim < sobol_dimensions);
    const auto d = static_cast<std::size_t>(dim);
    if (d < sobol_detail::tabled_dimensions) return sobol_detail::tables().apply(index, d);
    return gf2_apply_set_bits(sobol_detail::matrices().dims[d].columns.data(), index);
}

static_assert(sobol_tabled_dimensions == sequence_tabled_dimensions);

template <>
struct sequence_of<sequence_kind::sobol> {
    static sequence_tables tables() noexcept { return {&sobol_byte_tables(), &sobol_sample}; }
};

} // namespace nile
