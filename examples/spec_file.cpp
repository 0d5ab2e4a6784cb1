// A spec file compiled at build time: examples/CMakeLists.txt calls
//   nile_add_sampler(fig1_spec SPEC specs/fig1.nile)
// and this program links fig1_spec, whose header <nile_specs/fig1.hpp> defines nile_specs::fig1.
// Editing the spec file rebuilds the header; a bad spec fails the build with FILE:LINE:COL.
#include <nile_specs/fig1.hpp>

#include <cstdio>

int main() {
    const nile_specs::fig1 sampler{nile::image{64, 64}}; // the spec's seed (7)
    const auto sample = sampler.pixel(10, 20).sample(3);
    const auto jittered = sample.get<"b">(); // jg, its strata ordered by a StART element
    const auto time = sample.get<"time">();
    const auto bounce = sample.get<"bounce">(15);
    std::printf("spp %u, seed %llu\n", sampler.spp(), static_cast<unsigned long long>(sampler.seed()));
    std::printf("b %.6f %.6f  time %.6f  bounce[15] %.6f %.6f\n", double(jittered.x), double(jittered.y),
                double(time.x), double(bounce.x), double(bounce.y));
    // The spec's settings are the defaults of the type.
    return sampler.spp() == 16 && sampler.seed() == 7 ? 0 : 1;
}
