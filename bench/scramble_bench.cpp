// Cost of the scramblers (include/nile/scramble/): one scrambled value per iteration, so the time
// column is nanoseconds per value. Values are independent (throughput, as when a sampler scrambles
// many dimensions or pixels); the seed is a run-time value, fixed over the run.
#include "nile/scramble/fast_owen.hpp"
#include "nile/scramble/fast_owen4.hpp"
#include "nile/scramble/owen.hpp"
#include "nile/scramble/owen4.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>

namespace {

/// The loop's own cost: the value stream without a scramble.
struct no_scramble {
    std::uint32_t seed;
    constexpr std::uint32_t operator()(std::uint32_t v) const noexcept { return v; }
};

/// Vegdahl's base-4 hash alone, to show what the top-digit fix of fast_owen4_scrambler costs.
struct fast_owen4_without_top_fix {
    std::uint32_t seed;
    constexpr std::uint32_t operator()(std::uint32_t v) const noexcept {
        return nile::reverse_bits(nile::fast_owen4_reversed(nile::reverse_bits(v), seed));
    }
};

/// Scrambles a stream of distinct values (a Weyl sequence) one at a time; every result is kept.
template <class Scrambler>
void scramble_values(benchmark::State& state) {
    auto seed = static_cast<decltype(Scrambler::seed)>(0x51ed270b9e3779b9ull);
    benchmark::DoNotOptimize(seed);
    const Scrambler scramble{seed};
    std::uint32_t v = 0x1234567u;
    for (auto _ : state) {
        v += 0x9e3779b9u;
        benchmark::DoNotOptimize(scramble(v));
    }
}

BENCHMARK_TEMPLATE(scramble_values, no_scramble);
BENCHMARK_TEMPLATE(scramble_values, nile::owen_scrambler);
BENCHMARK_TEMPLATE(scramble_values, nile::fast_owen_scrambler);
BENCHMARK_TEMPLATE(scramble_values, nile::owen4_scrambler);
BENCHMARK_TEMPLATE(scramble_values, nile::fast_owen4_scrambler);
BENCHMARK_TEMPLATE(scramble_values, fast_owen4_without_top_fix);

} // namespace
