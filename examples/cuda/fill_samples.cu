// nile in a CUDA kernel (docs/GPU.md): the Fig. 1 sampler (examples/specs/fig1.nile, compiled by
// nile_add_sampler into <nile_specs/fig1.hpp>) passed to a kernel by value, one thread per pixel
// filling the film position, the lens sample and the first bounce of each of its samples. Built
// with no more than
//   nvcc -std=c++20 --expt-relaxed-constexpr --extended-lambda -I<nile>/include -I<fig1 header dir>
// The host then checks each value against the same sampler on the CPU. Without a GPU it says so
// and exits with 77 (ctest: skipped).
#include <nile_specs/fig1.hpp>

#include <cstdint>
#include <cstdio>
#include <vector>

struct pixel_samples {
    nile::value2 film[16], lens[16], bounce0[16];
};

__global__ void fill(nile_specs::fig1 sampler, pixel_samples* out) {
    const std::uint32_t x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y;
    if (x >= sampler.frame().width) return; // pixel() outside the image is a precondition on the device
    const auto px = sampler.pixel(x, y);
    pixel_samples& mine = out[y * sampler.frame().width + x];
    for (std::uint32_t s = 0; s < sampler.spp(); ++s) {
        const auto smp = px.sample(s);
        mine.film[s] = smp.film();
        mine.lens[s] = smp.get<"a">();
        mine.bounce0[s] = smp.get<"bounce">(0);
    }
}

static bool same(nile::value2 a, nile::value2 b) {
    return a.x == b.x && a.y == b.y;
}

int main() {
    int devices = 0;
    if (cudaGetDeviceCount(&devices) != cudaSuccess || devices == 0) {
        std::printf("SKIPPED: no CUDA device to run the kernel on\n");
        return 77;
    }
    const nile::image img{64, 64};
    const nile_specs::fig1 sampler{img}; // the spec's seed (7) and spp (16)
    const std::size_t pixels = std::size_t{img.width} * img.height;
    pixel_samples* device = nullptr;
    if (cudaMalloc(&device, pixels * sizeof(pixel_samples)) != cudaSuccess) return 1;
    fill<<<dim3{img.width / 32, img.height}, 32>>>(sampler, device);
    std::vector<pixel_samples> values(pixels);
    const cudaError_t e = cudaMemcpy(values.data(), device, pixels * sizeof(pixel_samples), cudaMemcpyDeviceToHost);
    cudaFree(device);
    if (e != cudaSuccess) {
        std::printf("error: %s\n", cudaGetErrorString(e));
        return 1;
    }
    std::size_t differ = 0;
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) {
            const auto px = sampler.pixel(x, y);
            const pixel_samples& got = values[y * img.width + x];
            for (std::uint32_t s = 0; s < 16; ++s) {
                const auto smp = px.sample(s);
                differ += !same(got.film[s], smp.film()) + !same(got.lens[s], smp.get<"a">()) +
                          !same(got.bounce0[s], smp.get<"bounce">(0));
            }
        }
    const pixel_samples& p = values[20 * img.width + 10];
    std::printf("pixel (10, 20), sample 3: film %.6f %.6f  a %.6f %.6f  bounce[0] %.6f %.6f\n", double(p.film[3].x),
                double(p.film[3].y), double(p.lens[3].x), double(p.lens[3].y), double(p.bounce0[3].x),
                double(p.bounce0[3].y));
    std::printf("%zu values of %zu differ from the CPU's\n", differ, pixels * 16 * 3);
    return differ == 0 ? 0 : 1;
}
