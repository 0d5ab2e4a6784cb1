// Cost of the linear elements (raw, o2 on one dimension and on a pair, sobol2): one sample per
// iteration from a stream of distinct V's, so the time column is nanoseconds per sample. The SZ
// evaluation and the Z-index that produce V are not included (bench/sequence_bench.cpp has them).
#include "nile/element/o2.hpp"
#include "nile/element/raw.hpp"
#include "nile/element/sobol2.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>

namespace {

/// A run-time context, as a sampler passes it (its seed is not a compile-time constant).
nile::element_context context() {
    std::uint64_t seed = nile::derive_seed(7, 3);
    benchmark::DoNotOptimize(seed);
    return {4, seed};
}

template <class Element>
void dim_samples(benchmark::State& state) {
    const Element e{};
    const nile::element_context c = context();
    std::uint32_t v = 0x1234567u;
    for (auto _ : state) {
        v += 0x9e3779b9u;
        benchmark::DoNotOptimize(e.sample(v, c));
    }
}

void o2_pair_samples(benchmark::State& state) {
    const nile::element::o2 e{};
    const nile::element_context c = context();
    std::uint32_t v0 = 0x1234567u, v1 = 0x89abcdefu;
    for (auto _ : state) {
        v0 += 0x9e3779b9u;
        v1 += 0x7f4a7c15u;
        benchmark::DoNotOptimize(e.sample(v0, v1, c));
    }
}

/// o2's matrices alone, without the output scramble.
void o2_unscrambled(benchmark::State& state) {
    std::uint32_t v = 0x1234567u;
    for (auto _ : state) {
        v += 0x9e3779b9u;
        benchmark::DoNotOptimize(nile::element::o2::unscrambled(v));
    }
}

BENCHMARK_TEMPLATE(dim_samples, nile::element::raw);
BENCHMARK_TEMPLATE(dim_samples, nile::element::o2);
BENCHMARK(o2_pair_samples);
BENCHMARK(o2_unscrambled);
BENCHMARK_TEMPLATE(dim_samples, nile::element::sobol2);

} // namespace
