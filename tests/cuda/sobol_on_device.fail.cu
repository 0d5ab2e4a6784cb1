// A sampler whose spec says `sequence sobol`, used in device code, fails to compile with the reason
// (cuda.sobol_on_device.fail): the Sobol' table has no device copy (docs/GPU.md). gpu_values.cu,
// which compiles every SZ example spec, is the control.
#include <nile/nile.hpp>
#include <nile/sequence/sobol.hpp>

using sobol_sampler = nile::sampler<R"nile(sampler s { sequence sobol; dim 0 = start as a; })nile">;

__global__ void read(sobol_sampler sampler, float* out) {
    out[0] = sampler.pixel(0, 0).sample(0).get<"a">().x;
}
