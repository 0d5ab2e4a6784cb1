// The SZ sequence: cached generator matrices (construction in sz_matrices.hpp) and the fast
// evaluation V_d = SZ_d · n of DESIGN §2 for 64-bit indices.
#pragma once

#include "nile/core/device.hpp"
#include "nile/core/gf2_matrix.hpp"
#include "nile/sequence/byte_tables.hpp"
#include "nile/sequence/sequence.hpp"
#include "nile/sequence/sz_matrices.hpp"
#if defined(__CUDACC__) // what sz_sample evaluates on a GPU
#include "nile/sequence/device_sequence.hpp"
#endif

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

// Evaluation by byte tables, chosen over a diagonal-factoring shift-mask program and a branch-free
// 64-column loop, which bench/sequence_bench.cpp measures beside them (docs/BENCHMARKS.md has the
// figures: the tables are several times faster and meet the budget of 4 ns per value). The
// samplers also keep each pixel's high part per dimension (sampler_core.hpp). The price is 2 MiB
// for all 256 dimensions, built at first use (about 5 ms; a sampler's construction is one).
inline const gf2_byte_tables<sz_dimensions>& tables() noexcept {
    static const gf2_byte_tables<sz_dimensions> table{
        [](std::size_t d) -> const gf2_matrix64& { return matrices().dims[d]; }}; // built in place
    return table;
}

} // namespace sz_detail

/// The byte tables sz_sample evaluates with, for callers that look them up once per sampler
/// rather than on every value (sampler_core).
inline const gf2_byte_tables<sz_dimensions>& sz_byte_tables() noexcept {
    return sz_detail::tables();
}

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
/// the checked accessor. On a GPU, from the matrices' columns (device_sequence.hpp).
NILE_HOST_DEVICE inline std::uint32_t sz_sample(std::uint64_t index, int dim) noexcept {
    assert(dim >= 0 && dim < sz_dimensions);
#if defined(__CUDA_ARCH__)
    return sz_sample_by_columns(index, static_cast<std::size_t>(dim));
#else
    return sz_detail::tables().apply(index, static_cast<std::size_t>(dim));
#endif
}

static_assert(static_cast<std::size_t>(sz_dimensions) == sequence_tabled_dimensions);

template <>
struct sequence_of<sequence_kind::sz> {
    static sequence_tables tables() noexcept { return {&sz_byte_tables(), nullptr}; }
};

} // namespace nile
