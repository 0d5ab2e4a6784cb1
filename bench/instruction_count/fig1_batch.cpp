// The Fig. 1 composite through the batch path (pixel_handle::batch and its fills) as a plain program,
// for counting instructions (scripts/count-instructions): `fig1_batch PIXELS` fills, for PIXELS
// pixels of a 64 x 64 image, each pixel's film and eight subspaces for its 16 samples. Its own
// program: beside fig1_parts' loops, its inlining would change how g++ inlines theirs (the
// translation unit's growth limit) and so their counts.
#include "../fig1_spec.hpp"
#include "nile/sampler/sampler.hpp"
#include "render.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>

namespace {

using nile::bench::keep;
using fig1 = nile::sampler<nile::bench::fig1_spec>;

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: fig1_batch PIXELS\n");
        return 2;
    }
    const long pixels = std::atol(argv[1]);
    const fig1 s{nile::image{64, 64}};
    std::array<nile::value2, 16> film, a, b, c, d, e, g, h;
    std::array<nile::value1, 16> time;
    for (long p = 0; p < pixels; ++p) {
        const auto px = s.pixel(static_cast<std::uint32_t>(p % 64), static_cast<std::uint32_t>((p / 64) % 64));
        const auto batch = px.batch(0, 16);
        batch.fill_film(film);
        batch.fill<"a">(a), batch.fill<"b">(b), batch.fill<"c">(c), batch.fill<"d">(d);
        batch.fill<"e">(e), batch.fill<"time">(time), batch.fill<"g">(g), batch.fill<"h">(h);
        keep(film), keep(a), keep(b), keep(c), keep(d), keep(e), keep(time), keep(g), keep(h);
    }
}
