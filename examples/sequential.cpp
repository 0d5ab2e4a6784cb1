// A renderer written against a sequential sampler, pbrt-style: StartPixelSample, then
// GetPixel2D, Get1D and Get2D in the integrator's own order, with a path depth decided at run time
// by Russian roulette. nile::sequential serves the spec's subspaces in order while the requests'
// domains match, and padded dimensions for everything else, so the loop never runs out.
//
// The "scene": a pixel's value is the expected value of a path that scatters with albedo 0.5 at
// each bounce and survives Russian roulette with probability 0.8, its throughput weighted by
// 4uv (mean 1) per bounce; the exact value is 0.5 / (1 − 0.5) = 1 in every pixel (the roulette's
// division by 0.8 keeps it unbiased).
#include <nile/nile.hpp>
#include <nile/sampler/sequential.hpp>

#include <cmath>
#include <cstdio>

namespace {

// Laid out as the integrator asks: per bounce a 2D direction, then a 1D roulette decision. Four
// bounces are declared; deeper paths are served from padded dimensions.
using path_sampler = nile::sampler<R"nile(sampler path {
  spp 64;
  dim 0 = start as bsdf0;       dim 1 = start1 as rr0;
  dim 2 = start as bsdf1;       dim 3 = start1 as rr1;
  dim 4 = start as bsdf2;       dim 5 = start1 as rr2;
  dim 6 = start as bsdf3;       dim 7 = start1 as rr3;
})nile">;

constexpr int width = 8, height = 8;
constexpr double albedo = 0.5, survival = 0.8;

template <class Sequential>
double path_value(Sequential& seq) {
    double value = 0, throughput = 1;
    (void)seq.get_pixel_2d(); // the film position (this scene is the same all over the pixel)
    for (int bounce = 0; bounce < 64; ++bounce) {
        const nile::value2 direction = seq.get_2d();
        throughput *= albedo * 4 * double(direction.x) * double(direction.y);
        value += throughput;
        if (seq.get_1d() >= survival) break;
        throughput /= survival;
    }
    return value;
}

} // namespace

int main() {
    const path_sampler sampler{nile::image{width, height}, /*seed*/ 3};
    nile::sequential seq{sampler};
    double sum = 0;
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x)
            for (std::uint64_t i = 0; i < sampler.spp(); ++i) {
                seq.start_pixel_sample(x, y, i);
                sum += path_value(seq);
            }
    const double mean = sum / (width * height * sampler.spp());
    std::printf("mean path value %.4f (exact 1)\n", mean);
    return std::abs(mean - 1) < 0.05 ? 0 : 1;
}
