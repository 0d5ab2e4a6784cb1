// A tiny integrator: each pixel's value is the integral of an image function over the pixel's
// footprint (the film sample) times the light a square emitter sends (the `light` subspace).
// Its error against the analytic value falls as the samples per pixel grow.
#include <nile/nile.hpp>

#include <cmath>
#include <cstdio>

namespace {

using path_sampler = nile::sampler<R"nile(sampler path {
  dim 0 = start as light;
})nile">;

constexpr int width = 16, height = 16;
constexpr double k = 0.7; // frequency of the image function, in radians per pixel

// The scene: radiance L(X, Y) on the image plane, and an emitter whose emission over its unit
// square is E(u, v) = 4uv (total power 1).
double radiance(double x, double y) {
    return 0.5 + 0.5 * std::sin(k * x) * std::cos(k * y);
}
double emission(double u, double v) {
    return 4 * u * v;
}

// The exact pixel value: the average of L over [px, px + 1) × [py, py + 1), times the emitter's 1.
double exact(int px, int py) {
    const double sx = (std::cos(k * px) - std::cos(k * (px + 1))) / k;
    const double cy = (std::sin(k * (py + 1)) - std::sin(k * py)) / k;
    return 0.5 + 0.5 * sx * cy;
}

// The root-mean-square error of the image rendered with `spp` samples per pixel.
double rms_error(std::uint32_t spp) {
    const path_sampler sampler{nile::image{width, height}, /*seed*/ 1, nile::samples_per_pixel{spp}};
    double squared = 0;
    for (int py = 0; py < height; ++py)
        for (int px = 0; px < width; ++px) {
            const auto pixel = sampler.pixel(static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py));
            double sum = 0;
            for (std::uint64_t i = 0; i < spp; ++i) {
                const auto sample = pixel.sample(i);
                const auto [fx, fy] = sample.film();
                const auto [u, v] = sample.get<"light">();
                sum += radiance(px + double(fx), py + double(fy)) * emission(double(u), double(v));
            }
            const double error = sum / spp - exact(px, py);
            squared += error * error;
        }
    return std::sqrt(squared / (width * height));
}

} // namespace

int main() {
    double previous = 1;
    for (std::uint32_t spp = 4; spp <= 1024; spp *= 4) {
        const double error = rms_error(spp);
        std::printf("spp %5u  rms error %.3e\n", spp, error);
        if (error >= previous) {
            std::puts("the error did not fall");
            return 1;
        }
        previous = error;
    }
    return 0;
}
