// Cost of the batch path (pixel_handle::batch and its fills): each pixel's samples of a subspace at
// once, beside the scalar figures of sampler_bench.cpp (the same image, specs and pixel order). Its
// own program: in one translation unit with the scalar benchmarks, the batch code's inlining
// changes how g++ inlines theirs (the unit's growth limit), which would change their figures.
#include "fig1_spec.hpp"
#include "nile/sampler/sampler.hpp"
#include "pixels.hpp"

#include <benchmark/benchmark.h>

#include <span>
#include <vector>

namespace {

using nile::bench::next_pixel;
using nile::bench::side;

// typed/sweep of sampler_bench.cpp through the batch path: each pixel's samples a batch at a time,
// the batch's film and each subspace filled from positions found once.
template <nile::fixed_string Spec, std::uint64_t Spp, std::size_t Subspaces>
void typed_sweep_batch(benchmark::State& state) {
    const nile::sampler<Spec> s{nile::image{side, side}, 1};
    constexpr std::size_t batch = Spp < 64 ? Spp : 64;
    auto next = next_pixel(s);
    std::vector<nile::value2> film(batch), values(batch * Subspaces);
    for (auto _ : state) {
        const auto px = next();
        for (std::uint64_t first = 0; first < Spp; first += batch) {
            const auto b = px.batch(first, batch);
            b.fill_film(film);
            for (std::size_t k = 0; k < Subspaces; ++k)
                b.template fill<"s">(k, std::span{values}.subspan(k * batch, batch));
            benchmark::DoNotOptimize(film.data());
            benchmark::DoNotOptimize(values.data());
            benchmark::ClobberMemory();
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(Spp * (Subspaces + 1)));
}

#define NILE_SWEEP_BATCH(d, spp, last)                                                                                 \
    BENCHMARK(typed_sweep_batch<NILE_SWEEP_SPEC(spp, last), spp, d - 1>)->Name("typed/sweep_batch/D" #d "/spp" #spp);
NILE_SWEEP_CELLS(NILE_SWEEP_BATCH)

// The composite through the batch path: a pixel's film and eight subspaces, 16 samples each.
void typed_fig1_batch(benchmark::State& state) {
    const nile::sampler<nile::bench::fig1_spec> s{nile::image{state.range(0), state.range(1)}};
    auto next = next_pixel(s);
    std::vector<nile::value2> film(16), a(16), b(16), c(16), d(16), e(16), g(16), h(16);
    std::vector<nile::value1> time(16);
    for (auto _ : state) {
        const auto px = next();
        const auto batch = px.batch(0, 16);
        batch.fill_film(film);
        batch.fill<"a">(a), batch.fill<"b">(b), batch.fill<"c">(c), batch.fill<"d">(d);
        batch.fill<"e">(e), batch.fill<"time">(time), batch.fill<"g">(g), batch.fill<"h">(h);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * 16);
}
BENCHMARK(typed_fig1_batch)->Name("typed/fig1_composite_batch")->Args({side, side})->Args({1920, 1080});

} // namespace
