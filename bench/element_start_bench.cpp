// Cost of the StART elements (start, start1, triangle, disc): one sample per iteration, cycling
// through one pixel's V values (256 spp, SZ dimension 0), so the time column is nanoseconds per
// sample amortised over a pixel; V comes precomputed, so the Z-index and SZ cost are excluded
// except in the row that says so. The exact variants are the per-node-hash scramblers the fast
// ones replace, with everything else equal.
#include "nile/element/disc.hpp"
#include "nile/element/start.hpp"
#include "nile/element/start1.hpp"
#include "nile/element/triangle.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/scramble/owen.hpp"
#include "nile/scramble/owen4.hpp"
#include "nile/sequence/sz.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

namespace {

constexpr std::uint64_t spp = 256;

/// start with the exact base-4 scramble: one mix64 per digit (owen4.hpp), the same jitter.
struct start_exact {
    constexpr nile::fixed2 sample(std::uint32_t v, const nile::element_context& c) const noexcept {
        const nile::fixed2 cell =
            nile::deinterleave(nile::owen4_scrambler{c.seed, nile::agl2_maps::half_preserving}(v));
        const std::uint64_t below = nile::mix64(c.seed ^ v);
        return {cell.x | static_cast<std::uint32_t>(below & 0xffffu),
                cell.y | static_cast<std::uint32_t>((below >> 16) & 0xffffu)};
    }
};

/// start1 with the exact base-2 scramble: one mix64 per bit (owen.hpp).
struct start1_exact {
    constexpr nile::fixed1 sample(std::uint32_t v, const nile::element_context& c) const noexcept {
        return {nile::owen_scrambler{c.seed}(v)};
    }
};

const nile::zindex& frame() {
    static const nile::zindex z{nile::image{1920, 1080}, spp, 7};
    return z;
}

std::vector<std::uint32_t> pixel_values() {
    std::vector<std::uint32_t> v;
    const auto key = frame().pixel(613, 419);
    for (std::uint64_t s = 0; s < spp; ++s) v.push_back(nile::sz_sample(frame().index(key, s), 0));
    return v;
}

nile::element_context opaque_context() {
    std::uint64_t seed = nile::derive_seed(7, 0);
    benchmark::DoNotOptimize(seed); // a run-time seed, as in a sampler
    return {8, seed};
}

template <class Element>
void sample_pixel(benchmark::State& state) {
    const auto values = pixel_values();
    const auto c = opaque_context();
    const Element element{};
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(nile::to_value(element.sample(values[i], c)));
        i = (i + 1) % spp;
    }
}

/// start with the Z-index (the pixel key cached, as a pixel handle may) and SZ dimension 0 included.
void sample_pixel_with_index(benchmark::State& state) {
    const auto key = frame().pixel(613, 419);
    const auto c = opaque_context();
    std::uint64_t s = 0;
    for (auto _ : state) {
        const std::uint32_t v = nile::sz_sample(frame().index(key, s), 0);
        benchmark::DoNotOptimize(nile::to_value(nile::element::start{}.sample(v, c)));
        s = (s + 1) % spp;
    }
}

BENCHMARK_TEMPLATE(sample_pixel, nile::element::start);
BENCHMARK_TEMPLATE(sample_pixel, start_exact);
BENCHMARK_TEMPLATE(sample_pixel, nile::element::start1);
BENCHMARK_TEMPLATE(sample_pixel, start1_exact);
BENCHMARK_TEMPLATE(sample_pixel, nile::element::triangle<>);
BENCHMARK_TEMPLATE(sample_pixel, nile::element::disc<>);
BENCHMARK(sample_pixel_with_index);

} // namespace
