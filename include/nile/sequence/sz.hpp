// The SZ sequence: cached generator matrices (construction in sz_matrices.hpp) and the fast
// evaluation V_d = SZ_d · n of DESIGN §2 for 64-bit indices.
#pragma once

#include "nile/core/gf2_matrix.hpp"
#include "nile/sequence/byte_tables.hpp"
#include "nile/sequence/sz_matrices.hpp"

#include <array>
#include <cassert>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace nile {

namespace sz_detail {

// Built at first use (about 1 ms) rather than as a constexpr table: evaluating the construction
// at compile time takes g++ 12 about 28 s for all 256 dimensions, in every including translation unit.
struct matrix_table {
    std::array<gf2_matrix64, sz_dimensions> dims;
    matrix_table() noexcept { sz_build_matrices(dims); }
};

inline const matrix_table& matrices() noexcept {
    static const matrix_table table;
    return table;
}

// Evaluation by byte tables. Measured on a 2-core AMD EPYC VM (bench/sequence_bench.cpp: 256
// consecutive indices of one pixel, 8 dimensions; time per value, docs/BENCHMARKS.md): byte tables
// 1.6 ns for 32-bit and 2.8 ns for 64-bit indices; the diagonal-factoring shift-mask program
// 6.8 ns for the low 32 bits alone (12 steps per dimension); the branch-free 64-column loop 37 ns.
// Caching each dimension's high part per pixel would bring a value to 0.1 ns, but the tables
// already meet the budget of 4 ns, so no such API yet. The price is 2 MiB for all 256 dimensions,
// built at first use (about 5 ms).
inline const gf2_byte_tables<sz_dimensions>& tables() noexcept {
    static const gf2_byte_tables<sz_dimensions> table{
        [](std::size_t d) -> const gf2_matrix64& { return matrices().dims[d]; }};  // built in place
    return table;
}

} // namespace sz_detail

/// Generator matrix of SZ dimension `dim` (32 rows, 64 index columns). Dimensions 0–3 are the
/// paper's; 4–255 are nile's construction with the same properties (see sz_matrices.hpp).
inline const gf2_matrix64& sz_matrix(int dim) {
    if (dim < 0 || dim >= sz_dimensions)
        throw std::out_of_range("nile::sz_matrix: dimension " + std::to_string(dim) +
                                " is outside the SZ sequence's [0, " + std::to_string(sz_dimensions) + ")");
    return sz_detail::matrices().dims[static_cast<std::size_t>(dim)];
}

/// V = SZ_dim · index as a 32-bit fixed-point fraction; equals gf2_apply_index(sz_matrix(dim), index).
/// The unchecked hot path: dim must be in [0, sz_dimensions) (asserted in debug builds). Its callers
/// check first: the samplers when their spec is checked, the baselines in value(); sz_matrix is
/// the checked accessor.
inline std::uint32_t sz_sample(std::uint64_t index, int dim) noexcept {
    assert(dim >= 0 && dim < sz_dimensions);
    return sz_detail::tables().apply(index, static_cast<std::size_t>(dim));
}

} // namespace nile
