// A user's element bound with nile::bind, in device code: the typed sampler of a spec that names
// it compiles into a kernel as the catalogue's elements do, given an element whose functions are
// constexpr or NILE_HOST_DEVICE (docs/GPU.md). Compile-only: the build is the test.
#include "nile/core/device.hpp"
#include "nile/element/start.hpp"
#include "nile/nile.hpp"

#include <cstdint>

namespace {

/// StART's point mirrored in x: a bijection of every quadrant tree level, so it keeps StART's
/// stratification; its code is the user's, not the catalogue's.
struct mirrored_start {
    static constexpr int digit_base = 4;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;

    NILE_HOST_DEVICE nile::value2 sample(std::uint32_t v, const nile::element_context& c) const noexcept {
        const nile::value2 u = nile::to_value(nile::element::start{}.sample(v, c));
        return {1.0f - u.x, u.y};
    }
};

using bound_sampler = nile::sampler<R"nile(sampler bound {
  spp 16;
  dim 0 = mirrored as lens;
  dims 2..5 = start as bounce;
})nile",
                                    nile::bind<"mirrored", mirrored_start>>;

} // namespace

/// One thread per pixel: the sum of its samples' lens and bounce values.
__global__ void sum_bound(bound_sampler sampler, float* out) {
    const std::uint32_t x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y;
    if (x >= sampler.frame().width) return;
    const auto px = sampler.pixel(x, y);
    float sum = 0;
    for (std::uint64_t s = 0; s < sampler.spp(); ++s) {
        const auto smp = px.sample(s);
        const auto [u, v] = smp.get<"lens">();
        sum += u + v + smp.get<"bounce">(3).x + smp.film().y;
    }
    out[std::size_t{y} * sampler.frame().width + x] = sum;
}
