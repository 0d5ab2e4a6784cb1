// What gpu_values.cu computes on a GPU, for the test that compares it with the CPU
// (gpu_values_test.cpp): the two are compiled apart, by nvcc and by the project's compiler.
#pragma once

#include "example_specs.hpp"
#include "nile/pixel/image.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace nile::test::gpu {

/// CUDA device 0: its name, or why there is none.
struct device_info {
    bool present = false;
    std::string name_or_reason;
};
device_info device();

/// The values of example spec `stem` (each_value.hpp, as bits), computed on the GPU for samples
/// [0, samples) of every pixel of img, pixel by pixel in scanline order; empty for a spec whose
/// sampler has no device path (`sequence sobol`).
#define NILE_GPU_VALUES_OF(stem) std::vector<std::uint32_t> stem(nile::image img, std::uint64_t samples);
namespace values {
NILE_EXAMPLE_SPECS(NILE_GPU_VALUES_OF)
} // namespace values
#undef NILE_GPU_VALUES_OF

} // namespace nile::test::gpu
