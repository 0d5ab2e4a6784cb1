// The composite path every element property test needs: Z-index -> SZ dimension -> V, for the
// samples of one pixel or of an aligned pixel block (DESIGN §2), without any sampler type; and the
// walk over the aligned blocks that P1 and P2 are checked on.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/element/element.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/sequence/sz.hpp"

#include <array>
#include <cstdint>
#include <string>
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
inline std::vector<std::uint32_t> block_v(const zindex& z, std::uint32_t x0, std::uint32_t y0, std::uint32_t side,
                                          int dim) {
    std::vector<std::uint32_t> v;
    for (std::uint32_t y = y0; y < y0 + side; ++y)
        for (std::uint32_t x = x0; x < x0 + side; ++x) {
            const auto p = pixel_v(z, x, y, dim);
            v.insert(v.end(), p.begin(), p.end());
        }
    return v;
}

/// The (V_2j, V_2j+1) pairs of an aligned SZ pair for the samples of a block.
inline std::vector<std::array<std::uint32_t, 2>> block_pair_v(const zindex& z, std::uint32_t x0, std::uint32_t y0,
                                                              std::uint32_t side, int first_dim) {
    const auto a = block_v(z, x0, y0, side, first_dim), b = block_v(z, x0, y0, side, first_dim + 1);
    std::vector<std::array<std::uint32_t, 2>> v;
    for (std::size_t i = 0; i < a.size(); ++i) v.push_back({a[i], b[i]});
    return v;
}

/// The fixed-point square points a 2D element gives for `vs`.
template <class Element>
std::vector<std::array<std::uint32_t, 2>> sample_points(const Element& e, const std::vector<std::uint32_t>& vs,
                                                        const element_context& c) {
    std::vector<std::array<std::uint32_t, 2>> p;
    for (std::uint32_t v : vs) {
        const auto f = e.sample(v, c);
        p.push_back({f.x, f.y});
    }
    return p;
}

/// The aligned blocks P1 and P2 are checked on (DESIGN §5): for every m in `ms`, the blocks of side
/// 1, 2, 4, ..., max_side at (x0, y0) of an image_side × image_side image at 2^m spp (Z-index seed
/// `z_seed`), in SZ dimension `dim`. The defaults are the walk most element tests share.
struct block_walk {
    std::uint64_t z_seed;
    std::uint32_t x0, y0;
    int dim;
    std::vector<int> ms{0, 1, 2, 3, 4, 5, 6, 8};
    std::uint32_t image_side = 16, max_side = 8;
};

/// "" when holds(V of the block's samples, m, bits) is true for every block of `walk`, where
/// bits = m + 2·log2(side) is the binary level the block's 2^bits samples fill; otherwise the m and
/// side of the first block where it is not.
template <class Holds>
std::string first_block_failure(const block_walk& walk, Holds holds) {
    for (int m : walk.ms) {
        const zindex z{image{walk.image_side, walk.image_side}, std::uint64_t{1} << m, walk.z_seed};
        for (std::uint32_t side = 1; side <= walk.max_side; side *= 2)
            if (!holds(block_v(z, walk.x0, walk.y0, side, walk.dim), m, m + 2 * log2_floor(side)))
                return "m " + std::to_string(m) + " side " + std::to_string(side);
    }
    return "";
}

} // namespace nile::test
