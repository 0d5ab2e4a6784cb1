// Cost of samplers: one subspace sample per element, typed against dynamic (the sample handle's
// Z-index included, amortised over a pixel whose key is computed once), and a full composite
// sample of the Fig. 1 sampler (film plus eight elements). 64 x 64 pixels at 16 spp (and the
// composite at 1920 x 1080 too), visited pixel by pixel as a renderer does.
#include "fig1_spec.hpp"
#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"
#include "nile/sampler/sequential.hpp"
#include "pixels.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using nile::bench::next_pixel;
using nile::bench::side;

#define NILE_ONE_ELEMENT_SPEC(element) "sampler one { spp 16; dim 0 = " element " as e; }"

template <class Sampler, class Get>
void per_sample(benchmark::State& state, const Sampler& s, Get get) {
    auto next = next_pixel(s);
    for (auto _ : state) {
        const auto px = next();
        for (std::uint64_t i = 0; i < 16; ++i) get(px.sample(i));
    }
    state.SetItemsProcessed(state.iterations() * 16);
}

template <nile::fixed_string Spec>
void typed_element(benchmark::State& state) {
    const nile::sampler<Spec> s{nile::image{side, side}, 1};
    per_sample(state, s, [](const auto& smp) { benchmark::DoNotOptimize(smp.template get<"e">()); });
}

void dynamic_element(benchmark::State& state, const char* spec) {
    const nile::dynamic_sampler s{nile::load_text(spec), nile::image{side, side}, 1};
    const auto entry = nile::list_subspaces(s.plan()).front();
    per_sample(state, s, [&](const auto& smp) { benchmark::DoNotOptimize(smp.get(entry)); });
}

#define NILE_ELEMENT_BENCHMARKS(name, element)                                                                         \
    BENCHMARK(typed_element<NILE_ONE_ELEMENT_SPEC(element)>)->Name("typed/" name);                                     \
    BENCHMARK_CAPTURE(dynamic_element, name, NILE_ONE_ELEMENT_SPEC(element))->Name("dynamic/" name);

NILE_ELEMENT_BENCHMARKS("raw", "raw")
NILE_ELEMENT_BENCHMARKS("start1", "start1")
NILE_ELEMENT_BENCHMARKS("start", "start")
NILE_ELEMENT_BENCHMARKS("jg", "jg")
NILE_ELEMENT_BENCHMARKS("cmj", "cmj")
NILE_ELEMENT_BENCHMARKS("bn", "bn")
NILE_ELEMENT_BENCHMARKS("whitenet", "whitenet")
NILE_ELEMENT_BENCHMARKS("triangle", "triangle")
NILE_ELEMENT_BENCHMARKS("disc", "disc")
NILE_ELEMENT_BENCHMARKS("o2", "o2")

// Only the sample handle (the Z-index of each sample): the part every subspace shares.
void typed_index_only(benchmark::State& state) {
    const nile::sampler<NILE_ONE_ELEMENT_SPEC("start")> s{nile::image{side, side}, 1};
    per_sample(state, s, [](const auto& smp) { benchmark::DoNotOptimize(smp.index()); });
}
BENCHMARK(typed_index_only)->Name("typed/index_only");

// The film position alone, on top of the sample handle: its cost is the difference to index_only.
void typed_film(benchmark::State& state) {
    const nile::sampler<NILE_ONE_ELEMENT_SPEC("start")> s{nile::image{side, side}, 1};
    per_sample(state, s, [](const auto& smp) {
        // The index kept too: the film alone skips the Z-index in a pixel's first pass.
        benchmark::DoNotOptimize(smp.index());
        benchmark::DoNotOptimize(smp.film());
    });
}
BENCHMARK(typed_film)->Name("typed/film");

// Two padded dimensions past the spec (sampler/padded.hpp), on top of the sample handle.
void typed_padded2(benchmark::State& state) {
    const nile::sampler<NILE_ONE_ELEMENT_SPEC("start")> s{nile::image{side, side}, 1};
    per_sample(state, s, [](const auto& smp) { benchmark::DoNotOptimize(smp.template padded<2>(0x9e3779b9)); });
}
BENCHMARK(typed_padded2)->Name("typed/padded2");

// The sequential adapter (sampler/sequential.hpp) on the same spec: the film and one 2D request
// (the spec's start), per sample; compare typed/film plus typed/start.
void typed_sequential(benchmark::State& state) {
    const nile::sampler<NILE_ONE_ELEMENT_SPEC("start")> s{nile::image{side, side}, 1};
    nile::sequential seq{s};
    std::uint32_t p = 0;
    for (auto _ : state) {
        const std::uint32_t x = p % side, y = (p / side) % side;
        ++p;
        for (std::uint64_t i = 0; i < 16; ++i) {
            seq.start_pixel_sample(x, y, i);
            benchmark::DoNotOptimize(seq.get_pixel_2d());
            benchmark::DoNotOptimize(seq.get_2d());
        }
    }
    state.SetItemsProcessed(state.iterations() * 16);
}
BENCHMARK(typed_sequential)->Name("typed/sequential_film_and_2d");

// The sequence's cost grows with the index's bytes (sequence/byte_tables.hpp), so the composite
// runs at two image sizes: 64 x 64 (2-byte indices) and 1920 x 1080 (4-byte indices).
void typed_fig1(benchmark::State& state) {
    const nile::sampler<nile::bench::fig1_spec> s{nile::image{state.range(0), state.range(1)}};
    per_sample(state, s, [](const auto& smp) {
        benchmark::DoNotOptimize(smp.film());
        benchmark::DoNotOptimize(smp.template get<"a">());
        benchmark::DoNotOptimize(smp.template get<"b">());
        benchmark::DoNotOptimize(smp.template get<"c">());
        benchmark::DoNotOptimize(smp.template get<"d">());
        benchmark::DoNotOptimize(smp.template get<"e">());
        benchmark::DoNotOptimize(smp.template get<"time">());
        benchmark::DoNotOptimize(smp.template get<"g">());
        benchmark::DoNotOptimize(smp.template get<"h">());
    });
}
BENCHMARK(typed_fig1)->Name("typed/fig1_composite")->Args({side, side})->Args({1920, 1080});

void dynamic_fig1(benchmark::State& state) {
    const nile::dynamic_sampler s{nile::load_text(nile::bench::fig1_spec), nile::image{state.range(0), state.range(1)}};
    const auto entries = nile::list_subspaces(s.plan());
    per_sample(state, s, [&](const auto& smp) {
        benchmark::DoNotOptimize(smp.film());
        for (const auto& e : entries) benchmark::DoNotOptimize(smp.get(e));
    });
}
BENCHMARK(dynamic_fig1)->Name("dynamic/fig1_composite")->Args({side, side})->Args({1920, 1080});

// The cost per 2D request as a spec grows (D 2D requests per sample: the film and D - 1 `start`
// subspaces, an array over SZ dimensions 0..D-2), at 16 and 256 spp: each iteration is one
// pixel's samples, and items are 2D requests, so 1 / items_per_second is the time of one.
template <nile::fixed_string Spec, std::uint64_t Spp, std::size_t Subspaces>
void typed_sweep(benchmark::State& state) {
    const nile::sampler<Spec> s{nile::image{side, side}, 1};
    auto next = next_pixel(s);
    for (auto _ : state) {
        const auto px = next();
        for (std::uint64_t i = 0; i < Spp; ++i) {
            const auto smp = px.sample(i);
            benchmark::DoNotOptimize(smp.film());
            for (std::size_t k = 0; k < Subspaces; ++k) benchmark::DoNotOptimize(smp.template get<"s">(k));
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(Spp * (Subspaces + 1)));
}

#define NILE_SWEEP(d, spp, last)                                                                                       \
    BENCHMARK(typed_sweep<NILE_SWEEP_SPEC(spp, last), spp, d - 1>)->Name("typed/sweep/D" #d "/spp" #spp);
NILE_SWEEP_CELLS(NILE_SWEEP)

// Only the pixel handles (ns per pixel): the pixel key, the cached sequence values and the
// elements' shared parts, the per-pixel work the figures above amortise over 16 samples.
template <class Sampler>
void per_pixel_handle(benchmark::State& state, const Sampler& s) {
    auto next = next_pixel(s);
    for (auto _ : state) benchmark::DoNotOptimize(next());
}
void typed_fig1_pixel(benchmark::State& state) {
    per_pixel_handle(state, nile::sampler<nile::bench::fig1_spec>{nile::image{side, side}});
}
void dynamic_fig1_pixel(benchmark::State& state) {
    per_pixel_handle(state, nile::dynamic_sampler{nile::load_text(nile::bench::fig1_spec), nile::image{side, side}});
}
BENCHMARK(typed_fig1_pixel)->Name("typed/fig1_pixel_handle");
BENCHMARK(dynamic_fig1_pixel)->Name("dynamic/fig1_pixel_handle");

} // namespace
