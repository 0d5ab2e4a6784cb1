// The composite path every element property test needs: Z-index -> SZ dimension -> V, for the
// samples of one pixel or of an aligned pixel block (DESIGN §2), without any sampler type.
#pragma once

#include "nile/pixel/zindex.hpp"
#include "nile/sequence/sz.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace nile::test {

/// V of SZ dimension `dim` for samples [0, samples) of pixel (x, y).
inline std::vector<std::uint32_t> pixel_v(const zindex& z, std::uint32_t x, std::uint32_t y, int dim,
                                          std::uint64_t samples) {
    std::vector<std::uint32_t> v;
    const auto key = z.pixel(x, y);
    for (std::uint64_t s = 0; s < samples; ++s) v.push_back(sz_sample(z.index(key, s), dim));
    return v;
}

inline std::vector<std::uint32_t> pixel_v(const zindex& z, std::uint32_t x, std::uint32_t y, int dim) {
    return pixel_v(z, x, y, dim, z.spp());
}

/// V of dimension `dim` for every design sample of the side × side pixel block at (x0, y0).
inline std::vector<std::uint32_t> block_v(const zindex& z, std::uint32_t x0, std::uint32_t y0,
                                          std::uint32_t side, int dim) {
    std::vector<std::uint32_t> v;
    for (std::uint32_t y = y0; y < y0 + side; ++y)
        for (std::uint32_t x = x0; x < x0 + side; ++x) {
            const auto p = pixel_v(z, x, y, dim);
            v.insert(v.end(), p.begin(), p.end());
        }
    return v;
}

/// The (V_2j, V_2j+1) pairs of an aligned SZ pair for the samples of a block.
inline std::vector<std::array<std::uint32_t, 2>> block_pair_v(const zindex& z, std::uint32_t x0,
                                                              std::uint32_t y0, std::uint32_t side,
                                                              int first_dim) {
    const auto a = block_v(z, x0, y0, side, first_dim), b = block_v(z, x0, y0, side, first_dim + 1);
    std::vector<std::array<std::uint32_t, 2>> v;
    for (std::size_t i = 0; i < a.size(); ++i) v.push_back({a[i], b[i]});
    return v;
}

} // namespace nile::test
