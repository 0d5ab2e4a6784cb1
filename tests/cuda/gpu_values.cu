// Every example spec's typed sampler in device code: a kernel per spec writes every value of every
// sample (each_value.hpp) of an image. Built with exactly the flags a user needs (docs/GPU.md), so
// building it is the compile-only test; gpu_values_test.cpp runs it on a GPU and compares.
#include "each_value.hpp"
#include "gpu_values.hpp"

#include "nile/sequence/sobol.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace nile::test::gpu {

namespace {

void check(cudaError_t e, const char* what) {
    if (e != cudaSuccess) throw std::runtime_error(std::string{what} + ": " + cudaGetErrorString(e));
}

/// One thread per pixel: its samples [0, samples), `width` values each.
template <class Sampler>
__global__ void fill(Sampler sampler, std::uint64_t samples, std::size_t width, std::uint32_t* out) {
    const std::uint32_t x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y;
    if (x >= sampler.frame().width) return;
    const auto px = sampler.pixel(x, y);
    std::uint32_t* row = out + (std::size_t{y} * sampler.frame().width + x) * samples * width;
    for (std::uint64_t s = 0; s < samples; ++s, row += width) {
        std::size_t c = 0;
        each_value<Sampler>(px.sample(s), [&](float v) { row[c++] = std::bit_cast<std::uint32_t>(v); });
    }
}

template <class Sampler>
std::vector<std::uint32_t> values_of(nile::image img, std::uint64_t samples) {
    using sampler = Sampler;
    if constexpr (sampler::defaults.sequence != nile::sequence_kind::sz) {
        return {}; // Sobol' has no device table (docs/GPU.md)
    } else {
        const sampler host{img};
        std::size_t width = 0;
        each_value<sampler>(host.pixel(0, 0).sample(0), [&](float) { ++width; });
        const std::size_t count = std::size_t{img.width} * img.height * samples * width;
        std::uint32_t* out = nullptr;
        check(cudaMalloc(&out, count * sizeof(std::uint32_t)), "cudaMalloc");
        const unsigned block = 64;
        fill<<<dim3{(img.width + block - 1) / block, img.height}, block>>>(host, samples, width, out);
        std::vector<std::uint32_t> values(count);
        const cudaError_t launched = cudaGetLastError(), done = cudaDeviceSynchronize();
        const cudaError_t copied =
            cudaMemcpy(values.data(), out, count * sizeof(std::uint32_t), cudaMemcpyDeviceToHost);
        cudaFree(out);
        check(launched, "the kernel's launch");
        check(done, "the kernel");
        check(copied, "cudaMemcpy");
        return values;
    }
}

} // namespace

device_info device() {
    int count = 0;
    if (const cudaError_t e = cudaGetDeviceCount(&count); e != cudaSuccess)
        return {false, std::string{"no CUDA device ("} + cudaGetErrorString(e) + ")"};
    if (count == 0) return {false, "no CUDA device"};
    cudaDeviceProp p{};
    check(cudaGetDeviceProperties(&p, 0), "cudaGetDeviceProperties");
    return {true, std::string{p.name} + " (compute capability " + std::to_string(p.major) + "." +
                      std::to_string(p.minor) + ")"};
}

// Each sampler type named by an alias: nvcc's kernel stub spells a sampler type written inline in a
// template argument with its spec text in a form g++ does not parse (docs/GPU.md).
#define NILE_GPU_VALUES_OF(stem)                                                                                       \
    using stem##_sampler = nile::sampler<nile::test::examples::stem>;                                                  \
    std::vector<std::uint32_t> values::stem(nile::image img, std::uint64_t samples) {                                  \
        return values_of<stem##_sampler>(img, samples);                                                                \
    }
NILE_EXAMPLE_SPECS(NILE_GPU_VALUES_OF)
#undef NILE_GPU_VALUES_OF

} // namespace nile::test::gpu
