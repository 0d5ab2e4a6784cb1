// One spec three ways: written in C++, compiled from the spec file by nile_add_sampler, and loaded
// from the same file at run time. All three must give the same value for every subspace.
#include <nile/load.hpp>
#include <nile/nile.hpp>
#include <nile_specs/consumer.hpp>

#include <cstdint>
#include <iostream>

namespace {

// The text of specs/consumer.nile; its seed may differ (the tests edit the file), since every
// sampler below is given its seed.
using in_cpp = nile::sampler<R"nile(
sampler consumer {
  spp 16;
  dim 0 = start as light;
  dim 1 = jg { order = start; } as lens;
  dims 2, 3 = o2 as bsdf;
  dims 4..7 = start1 as bounce;
  dim 8 = bn(resolution = 16) as texture;
})nile">;

} // namespace

int main() {
    const nile::image image{5, 3};
    const std::uint64_t seed = 7;
    const in_cpp typed{image, seed};
    const nile_specs::consumer from_file{image, seed};
    const nile::dynamic_sampler loaded{nile::load(CONSUMER_SPEC_FILE), image, seed};

    int compared = 0;
    for (std::uint32_t y = 0; y < 3; ++y)
        for (std::uint32_t x = 0; x < 5; ++x)
            for (std::uint64_t s = 0; s < 16; ++s) {
                const auto a = typed.pixel(x, y).sample(s);
                const auto b = from_file.pixel(x, y).sample(s);
                const auto c = loaded.pixel(x, y).sample(s);
                for (const auto& entry : nile::list_subspaces(loaded.plan())) {
                    if (a.get(entry) != b.get(entry) || a.get(entry) != c.get(entry)) {
                        std::cout << "disagree: pixel " << x << ',' << y << " sample " << s << ' ' << entry.label
                                  << '\n';
                        return 1;
                    }
                    ++compared;
                }
                if (a.get<"light">() != std::get<nile::value2>(c.get("light"))) {
                    std::cout << "disagree: get<\"light\">\n";
                    return 1;
                }
            }
    std::cout << "agree: " << compared << " values\n";
    // The tests edit the file's seed to see the header regenerated.
    std::cout << "spec file seed: " << nile_specs::consumer::defaults.seed << '\n';
    return 0;
}
