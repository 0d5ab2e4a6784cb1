// Cost of the grid elements (jg, cmj) with their default StART providers, next to start itself:
// one sample per iteration, cycling through one pixel's V values (SZ dimension 1), so the time
// column is nanoseconds per sample amortised over a pixel. The argument is log2 spp (odd: JG's
// Bayer digit, CMJ's rectangular strata). V comes precomputed, so the Z-index and SZ cost are
// excluded except in the rows that say so.
#include "nile/element/cmj.hpp"
#include "nile/element/jg.hpp"
#include "nile/element/start.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/sequence/sz.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

namespace {

constexpr int dimension = 1;

nile::zindex frame(int log2_spp) {
    return {nile::image{1920, 1080}, std::uint64_t{1} << log2_spp, 7};
}

nile::element_context opaque_context(int log2_spp) {
    std::uint64_t seed = nile::derive_seed(7, dimension);
    benchmark::DoNotOptimize(seed); // a run-time seed, as in a sampler
    return {log2_spp, seed};
}

template <class Element>
void sample_pixel(benchmark::State& state) {
    const int log2_spp = static_cast<int>(state.range(0));
    const auto z = frame(log2_spp);
    const auto key = z.pixel(613, 419);
    std::vector<std::uint32_t> values;
    for (std::uint64_t s = 0; s < z.spp(); ++s) values.push_back(nile::sz_sample(z.index(key, s), dimension));
    const auto c = opaque_context(log2_spp);
    const Element element{};
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(nile::to_value(element.sample(values[i], c)));
        i = (i + 1) % values.size();
    }
}

/// With the Z-index (the pixel key cached, as a pixel handle may) and SZ dimension 1 included.
template <class Element>
void sample_pixel_with_index(benchmark::State& state) {
    const int log2_spp = static_cast<int>(state.range(0));
    const auto z = frame(log2_spp);
    const auto key = z.pixel(613, 419);
    const auto c = opaque_context(log2_spp);
    const Element element{};
    std::uint64_t s = 0;
    for (auto _ : state) {
        const std::uint32_t v = nile::sz_sample(z.index(key, s), dimension);
        benchmark::DoNotOptimize(nile::to_value(element.sample(v, c)));
        s = (s + 1) % z.spp();
    }
}

BENCHMARK_TEMPLATE(sample_pixel, nile::element::start)->Arg(4);
BENCHMARK_TEMPLATE(sample_pixel, nile::element::jg<>)->Arg(4)->Arg(5)->Arg(8);
BENCHMARK_TEMPLATE(sample_pixel, nile::element::cmj<>)->Arg(4)->Arg(5)->Arg(8);
BENCHMARK_TEMPLATE(sample_pixel_with_index, nile::element::jg<>)->Arg(4);
BENCHMARK_TEMPLATE(sample_pixel_with_index, nile::element::cmj<>)->Arg(4);

} // namespace
