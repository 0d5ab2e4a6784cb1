// Cost of one 2D sample (two values of a pair of dimensions) of each baseline, and of the
// Z-indexing unit alone. Pixels of a 1024 x 1024 image at 16 spp, visited pixel by pixel as a
// renderer does.
#include "nile/baseline/by_name.hpp"
#include "nile/pixel/zindex.hpp"

#include <benchmark/benchmark.h>

namespace {

constexpr std::uint32_t side = 1024;
constexpr std::uint64_t spp = 16;

template <class B>
void two_d_sample(benchmark::State& state, const B& b) {
    std::uint64_t i = 0;
    for (auto _ : state) {
        const auto pixel = i / spp;
        const auto x = static_cast<std::uint32_t>(pixel % side), y = static_cast<std::uint32_t>((pixel / side) % side);
        const std::uint64_t s = i % spp;
        benchmark::DoNotOptimize(b.value(x, y, s, 2));
        benchmark::DoNotOptimize(b.value(x, y, s, 3));
        ++i;
    }
    state.SetItemsProcessed(state.iterations());
}

void register_baselines() {
    for (auto name : nile::baseline_names) {
        const auto any = nile::make_baseline(name, nile::image{side, side}, spp, 1);
        benchmark::RegisterBenchmark(("baseline_2d/" + std::string{name}).c_str(), [any](benchmark::State& state) {
            std::visit([&](const auto& b) { two_d_sample(state, b); }, any);
        });
    }
}

void zindex_index(benchmark::State& state) {
    const nile::zindex z{nile::image{side, side}, spp, 1};
    std::uint64_t i = 0;
    for (auto _ : state) {
        const auto pixel = i / spp;
        benchmark::DoNotOptimize(z.index(static_cast<std::uint32_t>(pixel % side),
                                         static_cast<std::uint32_t>((pixel / side) % side), i % spp));
        ++i;
    }
}
BENCHMARK(zindex_index);

// With the pixel key computed once per pixel, as a pixel handle does.
void zindex_index_per_pixel_key(benchmark::State& state) {
    const nile::zindex z{nile::image{side, side}, spp, 1};
    std::uint64_t pixel = 0;
    for (auto _ : state) {
        const auto key =
            z.pixel(static_cast<std::uint32_t>(pixel % side), static_cast<std::uint32_t>((pixel / side) % side));
        for (std::uint64_t s = 0; s < spp; ++s) benchmark::DoNotOptimize(z.index(key, s));
        ++pixel;
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(spp));
}
BENCHMARK(zindex_index_per_pixel_key);

const int registered = (register_baselines(), 0);

} // namespace
