// The Fig. 1 composite through the dynamic sampler (the spec read at run time, subspaces by their
// list_subspaces entries) as a plain program, for counting instructions
// (scripts/count-instructions): `fig1_dynamic PART PIXELS` renders PIXELS pixels of 16 samples of
// a 64 x 64 image and takes, per sample, `index` (the composite index alone), one subspace by its
// entry (its label: a, b, ..., h) or `all` (the film and all eight, as the benchmark's
// dynamic/fig1_composite does). Against fig1_parts' counts: what a spec read at run time costs.
#include "../fig1_spec.hpp"
#include "nile/load.hpp"
#include "nile/sampler/dynamic_sampler.hpp"
#include "render.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string_view>

using nile::bench::keep;
using nile::bench::render;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: fig1_dynamic index|a|b|c|d|e|time|g|h|all PIXELS\n");
        return 2;
    }
    const std::string_view part = argv[1];
    const long pixels = std::atol(argv[2]);
    const nile::dynamic_sampler s{nile::load_text(nile::bench::fig1_spec), nile::image{64, 64}};
    const auto entries = nile::list_subspaces(s.plan());
    const auto named = std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.label == part; });
    if (part == "index")
        render(s, pixels, [](const auto& smp) { keep(smp.index()); });
    else if (part == "all")
        render(s, pixels, [&](const auto& smp) {
            keep(smp.film());
            for (const auto& e : entries) keep(smp.get(e));
        });
    else if (named != entries.end())
        render(s, pixels, [&e = *named](const auto& smp) { keep(smp.get(e)); });
    else {
        std::fprintf(stderr, "fig1_dynamic: no part '%s'\n", argv[1]);
        return 2;
    }
}
