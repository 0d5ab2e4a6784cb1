// Byte-table evaluation of 64-column GF(2) generator matrices: V = C · n as one table load and one
// XOR per byte of n up to its last non-zero one. The fast path of sz_sample and sobol_sample
// (bench/sequence_bench.cpp has the numbers).
#pragma once

#include "nile/core/gf2_matrix.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace nile {

/// For each of `Dims` matrices, entry [k][b] = the matrix applied to byte value b at index bits
/// 8k..8k+7: 8 KiB per matrix. Within a pixel the high index bytes are constant, so a pixel
/// touches about 1.5 KiB of each matrix's table. Large: keep instances in static storage.
template <std::size_t Dims>
class gf2_byte_tables {
public:
    /// `matrix(d)` gives the matrix of dimension d.
    template <class MatrixOf>
    explicit gf2_byte_tables(MatrixOf matrix) noexcept {
        for (std::size_t d = 0; d < Dims; ++d) {
            const gf2_matrix64& m = matrix(d);
            for (std::size_t k = 0; k < 8; ++k) {
                auto& t = tables_[d][k];
                t[0] = 0;
                // Entries [2^h, 2^(h+1)) are entries [0, 2^h) plus column 8k + h.
                for (std::size_t h = 0; h < 8; ++h)
                    for (std::size_t b = 0; b < (std::size_t{1} << h); ++b)
                        t[(std::size_t{1} << h) + b] = t[b] ^ m.columns[8 * k + h];
            }
        }
    }

    /// gf2_apply_index(matrix(dim), index); dim < Dims. Zero bytes add nothing, so the loop stops
    /// at the index's last non-zero byte: a 1920 x 1080 image at 16 spp has 4-byte indices, and
    /// the samples of nearly every pixel share the trip count (their index bytes above the lowest
    /// are the pixel's), so the branch predicts.
    std::uint32_t apply(std::uint64_t index, std::size_t dim) const noexcept {
        const auto& t = tables_[dim];
        std::uint32_t v = 0;
        for (std::size_t k = 0; index != 0; ++k, index >>= 8) v ^= t[k][index & 0xffu];
        return v;
    }

private:
    std::array<std::array<std::array<std::uint32_t, 256>, 8>, Dims> tables_;
};

} // namespace nile
