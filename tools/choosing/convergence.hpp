// Per-pixel convergence of one sampler on the integrands of a domain (docs/CHOOSING.md): each
// pixel of a W x W image estimates every integral from its own spp samples, as a renderer's pixel
// does, and the error of those estimates over the pixels of a few images (one per sampler seed)
// is the measure. Pixels are not independent repetitions (a pixel's neighbours share blocks of
// the sequence, and an element may share its design between pixels), which is why images of
// several seeds are pooled, and why the error of 4 x 4 block means is measured beside.
#pragma once

#include "integrands.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace nile::choosing {

/// Pixels per side of the blocks whose mean estimate is also measured: the error of a 4 x 4 block's
/// mean is what a reconstruction filter or denoiser that averages neighbours sees.
inline constexpr std::uint32_t block_side = 4;

/// Relative RMSE (RMSE / integral) of the per-pixel estimates, and of the per-block means, for each
/// of the domain's three integrands.
struct errors {
    std::array<double, 3> pixel{}, block{};
};

/// The squared relative errors of every pixel and every block of the images measured so far.
class tally {
public:
    /// Adds the image whose pixel (x, y) sample s is `sample(x, y, s)`, a point of domain `d`;
    /// `side` a multiple of block_side.
    template <class Sample>
    void add(domain d, const Sample& sample, std::uint32_t side, std::uint64_t spp) {
        const std::array<integrand, 3> fs = integrands(d);
        const std::uint32_t blocks = side / block_side;
        std::vector<std::array<double, 3>> block_sum(static_cast<std::size_t>(blocks) * blocks);
        for (std::uint32_t y = 0; y < side; ++y)
            for (std::uint32_t x = 0; x < side; ++x) {
                std::array<double, 3> sum{};
                for (std::uint64_t s = 0; s < spp; ++s) {
                    const point p = sample(x, y, s);
                    for (std::size_t k = 0; k < 3; ++k) sum[k] += fs[k].f(p);
                }
                auto& block = block_sum[static_cast<std::size_t>(y / block_side) * blocks + x / block_side];
                for (std::size_t k = 0; k < 3; ++k) {
                    const double relative = area(d) * sum[k] / static_cast<double>(spp) / fs[k].integral - 1;
                    squares_.pixel[k] += relative * relative;
                    block[k] += relative / (block_side * block_side);
                }
            }
        for (const auto& block : block_sum)
            for (std::size_t k = 0; k < 3; ++k) squares_.block[k] += block[k] * block[k];
        pixels_ += static_cast<double>(side) * side;
        blocks_ += static_cast<double>(block_sum.size());
    }

    errors rmse() const {
        errors out;
        for (std::size_t k = 0; k < 3; ++k) {
            out.pixel[k] = std::sqrt(squares_.pixel[k] / pixels_);
            out.block[k] = std::sqrt(squares_.block[k] / blocks_);
        }
        return out;
    }

private:
    errors squares_;
    double pixels_ = 0, blocks_ = 0;
};

/// The least-squares slope of log(error) against log(spp): the convergence rate, -0.5 for
/// independent samples.
inline double slope(const std::vector<double>& spp, const std::vector<double>& error) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(spp.size());
    for (std::size_t i = 0; i < spp.size(); ++i) {
        const double x = std::log(spp[i]), y = std::log(error[i]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace nile::choosing
