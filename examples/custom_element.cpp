// A user's own element bound with nile::bind<"name", Element>: a tent-filter distribution on
// [-1, 1)² for pixel reconstruction. It stratifies like StART (it maps StART's sample through the
// tent's inverse CDF, monotone on each axis), and the spec uses it under the name `tent`.
#include <nile/element/start.hpp>
#include <nile/nile.hpp>

#include <cmath>
#include <cstdio>

namespace {

struct tent_filter {
    static constexpr int digit_base = 4; // a 2D element: V read as base-4 digits
    static constexpr nile::order_proof order = nile::order_proof::by_construction;

    nile::value2 sample(std::uint32_t v, const nile::element_context& context) const noexcept {
        const nile::value2 u = nile::to_value(nile::element::start{}.sample(v, context));
        return {tent(u.x), tent(u.y)};
    }

    // The inverse CDF of the density 1 - |x| on [-1, 1].
    static float tent(float u) noexcept {
        return u < 0.5f ? std::sqrt(2.0f * u) - 1.0f : 1.0f - std::sqrt(2.0f - 2.0f * u);
    }
};

using with_tent = nile::sampler<R"nile(sampler with_tent {
  spp 64;
  dim 0 = tent as filter;
  dim 1 = start as light;
})nile",
                                nile::bind<"tent", tent_filter>>;

} // namespace

int main() {
    const with_tent sampler{nile::image{16, 16}, /*seed*/ 3};
    // The tent's second moment is 1/6 on each axis; 16 × 16 pixels × 64 samples estimate it.
    double xx = 0, yy = 0;
    int count = 0;
    for (std::uint32_t y = 0; y < 16; ++y)
        for (std::uint32_t x = 0; x < 16; ++x)
            for (std::uint64_t i = 0; i < sampler.spp(); ++i) {
                const auto [dx, dy] = sampler.pixel(x, y).sample(i).get<"filter">();
                xx += double(dx) * double(dx);
                yy += double(dy) * double(dy);
                ++count;
            }
    xx /= count;
    yy /= count;
    std::printf("E[dx^2] = %.6f, E[dy^2] = %.6f (exact 1/6 = %.6f)\n", xx, yy, 1.0 / 6);
    return std::abs(xx - 1.0 / 6) < 1e-3 && std::abs(yy - 1.0 / 6) < 1e-3 ? 0 : 1;
}
