// A spec written in C++: nile::sampler<spec> parses and checks it while the program compiles (a bad
// spec fails at the `using` line), and each get<"name">() computes only that subspace.
#include <nile/nile.hpp>

#include <cstdio>

using demo = nile::sampler<R"nile(sampler demo {
  spp 16;
  dim 0 = start as light;   # a StART element: stratified 2D samples for light sampling
  dims 2, 3 = o2 as bsdf;   # an O2 pair: a 3D subspace
})nile">;

int main() {
    const demo sampler{nile::image{640, 480}, /*seed*/ 7};
    const auto pixel = sampler.pixel(320, 240);
    bool cell_hit[4][4]{};
    for (std::uint64_t i = 0; i < sampler.spp(); ++i) {
        const auto sample = pixel.sample(i);
        const auto [fx, fy] = sample.film();
        const auto [lx, ly] = sample.get<"light">();
        const auto bsdf = nile::get<"bsdf">(sample); // the free function, for templates
        std::printf("%2llu  film %.4f %.4f  light %.4f %.4f  bsdf %.4f %.4f %.4f\n", static_cast<unsigned long long>(i),
                    double(fx), double(fy), double(lx), double(ly), double(bsdf.x), double(bsdf.y), double(bsdf.z));
        cell_hit[static_cast<int>(ly * 4)][static_cast<int>(lx * 4)] = true;
    }
    // The 16 light samples of a pixel are stratified: one in each cell of a 4 × 4 grid.
    for (const auto& row : cell_hit)
        for (const bool hit : row)
            if (!hit) {
                std::puts("a light stratum is empty");
                return 1;
            }
    return 0;
}
