// What the sampler benchmarks (sampler_bench.cpp, batch_bench.cpp) share: the image they render
// and its pixels in the order a renderer visits them, and the specs of the sweep over spec sizes.
#pragma once

#include <cstdint>

namespace nile::bench {

inline constexpr std::uint32_t side = 64;

/// The image's pixels in scanline order, over and over: one per benchmark iteration.
template <class Sampler>
auto next_pixel(const Sampler& s) {
    return [&s, width = std::uint64_t{s.frame().width}, pixels = std::uint64_t{s.frame().width} * s.frame().height,
            pixel = std::uint64_t{0}]() mutable {
        const auto px = s.pixel(static_cast<std::uint32_t>(pixel % width), static_cast<std::uint32_t>(pixel / width));
        pixel = pixel + 1 == pixels ? 0 : pixel + 1;
        return px;
    };
}

} // namespace nile::bench

// The sweep's spec at `spp` with D - 1 = last + 1 `start` subspaces s[0..last] (the film is the
// D-th 2D request of a sample).
#define NILE_SWEEP_SPEC(spp, last) "sampler sweep { spp " #spp "; dims 0.." #last " = start as s; }"

// The sweep's cells, X(D, spp, last) for D = 2, 8, 16, 64 at 16 and 256 spp.
#define NILE_SWEEP_CELLS(X)                                                                                            \
    X(2, 16, 0) X(8, 16, 6) X(16, 16, 14) X(64, 16, 62) X(2, 256, 0) X(8, 256, 6) X(16, 256, 14) X(64, 256, 62)
