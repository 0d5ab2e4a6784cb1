// The GPU benchmark of docs/GPU.md: a 1920 x 1080 image at 16 spp, one thread per pixel, the pixel
// handle and each sample's Z-index included and every value consumed (summed per pixel and written
// out). Two kernels: one 2D `start` get per sample (samples per second), and the Fig. 1 composite
// (the film and every subspace of examples/specs/fig1.nile: ns per composite sample). Without a
// GPU it says so and exits with 77.
#include <nile_specs/fig1.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

using start_sampler = nile::sampler<R"nile(sampler bench_start { spp 16; dim 0 = start as a; })nile">;
using fig1_sampler = nile_specs::fig1;

constexpr std::uint32_t width = 1920, height = 1080;

__global__ void start_kernel(start_sampler sampler, float* out) {
    const std::uint32_t x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y;
    if (x >= width) return;
    const auto px = sampler.pixel(x, y);
    float sum = 0;
    for (std::uint32_t s = 0; s < 16; ++s) {
        const nile::value2 a = px.sample(s).get<"a">();
        sum += a.x + a.y;
    }
    out[y * width + x] = sum;
}

__global__ void fig1_kernel(fig1_sampler sampler, float* out) {
    const std::uint32_t x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y;
    if (x >= width) return;
    const auto px = sampler.pixel(x, y);
    float sum = 0;
    const auto add = [&sum](auto v) {
        if constexpr (requires { v.z; })
            sum += v.x + v.y + v.z;
        else if constexpr (requires { v.y; })
            sum += v.x + v.y;
        else
            sum += v.x;
    };
    for (std::uint32_t s = 0; s < 16; ++s) {
        const auto smp = px.sample(s);
        add(smp.film());
        add(smp.get<"a">());
        add(smp.get<"b">());
        add(smp.get<"c">());
        add(smp.get<"d">());
        add(smp.get<"e">());
        add(smp.get<"time">());
        add(smp.get<"g">());
        add(smp.get<"h">());
        add(smp.get<"bsdf">());
        for (std::size_t k = 0; k < 16; ++k) add(smp.get<"bounce">(k));
        for (std::size_t k = 0; k < 4; ++k) add(smp.get<"glossy">(k));
    }
    out[y * width + x] = sum;
}

bool check(cudaError_t e, const char* what) {
    if (e != cudaSuccess) std::printf("error: %s: %s\n", what, cudaGetErrorString(e));
    return e == cudaSuccess;
}

/// The least time of `runs` launches of kernel(sampler, out) over the image, in ms, after one to warm up.
template <class Sampler>
float best_ms(void (*kernel)(Sampler, float*), const Sampler& sampler, float* out, int runs) {
    const dim3 block{128}, grid{(width + block.x - 1) / block.x, height};
    cudaEvent_t begin, end;
    cudaEventCreate(&begin);
    cudaEventCreate(&end);
    kernel<<<grid, block>>>(sampler, out);
    float best = 1e30f;
    for (int r = 0; r < runs; ++r) {
        cudaEventRecord(begin);
        kernel<<<grid, block>>>(sampler, out);
        cudaEventRecord(end);
        cudaEventSynchronize(end);
        float ms = 0;
        cudaEventElapsedTime(&ms, begin, end);
        best = std::min(best, ms);
    }
    cudaEventDestroy(begin);
    cudaEventDestroy(end);
    return best;
}

} // namespace

int main() {
    int count = 0;
    if (cudaGetDeviceCount(&count) != cudaSuccess || count == 0) {
        std::printf("SKIPPED: no CUDA device: nothing to measure\n");
        return 77;
    }
    cudaDeviceProp p{};
    cudaGetDeviceProperties(&p, 0);
    float* out = nullptr;
    if (!check(cudaMalloc(&out, sizeof(float) * width * height), "cudaMalloc")) return 1;
    const nile::image img{width, height};
    const double samples = double{width} * height * 16;
    const float start_ms = best_ms(start_kernel, start_sampler{img}, out, 20);
    const float fig1_ms = best_ms(fig1_kernel, fig1_sampler{img}, out, 20);
    std::vector<float> sums(std::size_t{width} * height);
    const bool copied =
        check(cudaMemcpy(sums.data(), out, sizeof(float) * sums.size(), cudaMemcpyDeviceToHost), "the kernels");
    cudaFree(out);
    if (!copied) return 1;
    std::printf("device: %s (compute capability %d.%d), image %u x %u at 16 spp, least of 20 runs\n", p.name, p.major,
                p.minor, width, height);
    std::printf("start 2D, one get per sample: %.3f ms, %.3g samples/s, %.4f ns per sample\n", start_ms,
                samples / (start_ms * 1e-3), start_ms * 1e6 / samples);
    std::printf("Fig. 1 composite (film + 29 gets): %.3f ms, %.3g composite samples/s, %.3f ns per composite sample\n",
                fig1_ms, samples / (fig1_ms * 1e-3), fig1_ms * 1e6 / samples);
    std::printf("(checksum %.6g)\n", static_cast<double>(sums[12345]));
    return 0;
}
