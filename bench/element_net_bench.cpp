// Cost of the table and net elements (include/nile/element/{whitenet,bn}.hpp): one 2D sample per
// iteration from a stream of distinct V's, so the time column is nanoseconds per sample; `start`
// (their default jitter provider, part of every sample) is the reference. The Z-index and SZ
// cost is not included.
#include "nile/element/bn.hpp"
#include "nile/element/start.hpp"
#include "nile/element/whitenet.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>

namespace {

template <class Element>
void sample_values(benchmark::State& state, Element element) {
    std::uint64_t seed = 0x51ed270b9e3779b9ull;
    benchmark::DoNotOptimize(seed); // a run-time seed, as in a sampler
    const nile::element_context context{static_cast<int>(state.range(0)), seed};
    std::uint32_t v = 0x1234567u;
    for (auto _ : state) {
        v += 0x9e3779b9u;
        benchmark::DoNotOptimize(element.sample(v, context));
    }
}

void start(benchmark::State& state) {
    sample_values(state, nile::element::start{});
}
void whitenet(benchmark::State& state) {
    sample_values(state, nile::element::whitenet<>{});
}
void bn(benchmark::State& state) {
    sample_values(state, nile::element::bn<>{});
}

// Argument: log2 spp (whitenet's net has spp points; bn walks log2(spp)/2 + 2 tile levels).
BENCHMARK(start)->Arg(4);
BENCHMARK(whitenet)->Arg(4)->Arg(8)->Arg(16);
BENCHMARK(bn)->Arg(4)->Arg(8)->Arg(16);

} // namespace
