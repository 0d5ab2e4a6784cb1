// The Fig. 1 composite of bench/sampler_bench.cpp as a plain program, for counting instructions
// (scripts/count-instructions): `fig1_parts PART PIXELS` renders PIXELS pixels of 16 samples of a
// 64 x 64 image and takes, per sample, only PART: `handle` (the sample handle alone), `film` (with
// the index), one subspace name, `padded` (two padded dimensions past the spec), `index` (the composite index alone), `all` (the film and all
// eight subspaces, as the benchmark does) or `all_but_film` (the eight subspaces: `all` minus it
// is what the film adds to a composite sample). Counting two pixel counts and subtracting cancels
// the start-up (spec tables, sequence tables). fig1_batch.cpp counts the batch path.
#include "../fig1_spec.hpp"
#include "nile/sampler/sampler.hpp"
#include "render.hpp"

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

using nile::bench::keep;
using nile::bench::render;
using fig1 = nile::sampler<nile::bench::fig1_spec>;

template <nile::fixed_string Name>
void subspace(const fig1::sample_handle& smp) {
    keep(smp.get<Name>());
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: fig1_parts handle|index|film|a|b|c|d|e|time|g|h|padded|all|all_but_film PIXELS\n");
        return 2;
    }
    const std::string_view part = argv[1];
    const long pixels = std::atol(argv[2]);
    const fig1 s{nile::image{64, 64}};
    // Each part is its own lambda, so that render is instantiated and inlined per part.
    if (part == "handle")
        render(s, pixels, [](const auto& smp) { keep(smp); });
    else if (part == "index")
        render(s, pixels, [](const auto& smp) { keep(smp.index()); });
    // The film with the index kept too, as every renderer's sample computes it: the film alone
    // skips the Z-index in a pixel's first pass, so film minus index would count less than it costs.
    else if (part == "film")
        render(s, pixels, [](const auto& smp) { keep(smp.index()), keep(smp.film()); });
    else if (part == "a")
        render(s, pixels, [](const auto& smp) { subspace<"a">(smp); });
    else if (part == "b")
        render(s, pixels, [](const auto& smp) { subspace<"b">(smp); });
    else if (part == "c")
        render(s, pixels, [](const auto& smp) { subspace<"c">(smp); });
    else if (part == "d")
        render(s, pixels, [](const auto& smp) { subspace<"d">(smp); });
    else if (part == "e")
        render(s, pixels, [](const auto& smp) { subspace<"e">(smp); });
    else if (part == "time")
        render(s, pixels, [](const auto& smp) { subspace<"time">(smp); });
    else if (part == "g")
        render(s, pixels, [](const auto& smp) { subspace<"g">(smp); });
    else if (part == "h")
        render(s, pixels, [](const auto& smp) { subspace<"h">(smp); });
    else if (part == "padded")
        render(s, pixels, [](const auto& smp) { keep(smp.template padded<2>(0x9e3779b9)); });
    else if (part == "all")
        render(s, pixels, [](const auto& smp) {
            keep(smp.film());
            subspace<"a">(smp), subspace<"b">(smp), subspace<"c">(smp), subspace<"d">(smp);
            subspace<"e">(smp), subspace<"time">(smp), subspace<"g">(smp), subspace<"h">(smp);
        });
    else if (part == "all_but_film")
        render(s, pixels, [](const auto& smp) {
            subspace<"a">(smp), subspace<"b">(smp), subspace<"c">(smp), subspace<"d">(smp);
            subspace<"e">(smp), subspace<"time">(smp), subspace<"g">(smp), subspace<"h">(smp);
        });
    else {
        std::fprintf(stderr, "fig1_parts: unknown part '%s'\n", argv[1]);
        return 2;
    }
}
