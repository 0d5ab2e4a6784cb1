// On a GPU: every value of every sample of every example spec (each_value.hpp) over at least 2^20
// samples, two passes of each pixel, equals the CPU's bit for bit. The CPU's values come from this
// file, built by the project's compiler; the GPU's from gpu_values.cu. Without a GPU the test says
// so and exits with 77, which ctest reports as skipped.
#include "each_value.hpp"
#include "gpu_values.hpp"

#include "nile/sequence/sobol.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int skipped = 77;
constexpr std::uint64_t least_samples = std::uint64_t{1} << 20;

/// The CPU's values, laid out as gpu::values lays out the GPU's, pixel rows on many threads.
template <class Sampler>
std::vector<std::uint32_t> cpu_values(const Sampler& sampler, std::uint64_t samples, std::size_t width) {
    const nile::image img = sampler.frame();
    std::vector<std::uint32_t> out(std::size_t{img.width} * img.height * samples * width);
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (std::uint32_t y = t; y < img.height; y += threads)
                for (std::uint32_t x = 0; x < img.width; ++x) {
                    const auto px = sampler.pixel(x, y);
                    std::size_t c = (std::size_t{y} * img.width + x) * samples * width;
                    for (std::uint64_t s = 0; s < samples; ++s)
                        nile::test::each_value<Sampler>(px.sample(s),
                                                        [&](float v) { out[c++] = std::bit_cast<std::uint32_t>(v); });
                }
        });
    for (auto& t : pool) t.join();
    return out;
}

/// Compares one spec; false (after saying where) when a value differs.
template <class Sampler, class Gpu>
bool compare(const char* stem, Gpu gpu) {
    // Two passes of each pixel (a sample past spp takes the later passes' path), on a square
    // image of at least 2^20 samples.
    const std::uint64_t samples = 2 * Sampler::defaults.spp;
    std::uint32_t side = 1;
    while (std::uint64_t{side} * side * samples < least_samples) side *= 2;
    const nile::image img{side, side};
    const std::vector<std::uint32_t> device = gpu(img, samples);
    if (device.empty()) {
        std::printf("%-13s not on the device: `sequence sobol` has no device table (docs/GPU.md)\n", stem);
        return true;
    }
    const Sampler sampler{img};
    const std::size_t width = device.size() / (std::size_t{side} * side * samples);
    const std::vector<std::uint32_t> host = cpu_values(sampler, samples, width);
    const auto [h, d] = std::mismatch(host.begin(), host.end(), device.begin(), device.end());
    const std::uint64_t total = std::uint64_t{side} * side * samples;
    if (h == host.end() && d == device.end()) {
        std::printf("%-13s %4u x %-4u x %4llu samples (%llu), %zu values each: identical\n", stem, side, side,
                    static_cast<unsigned long long>(samples), static_cast<unsigned long long>(total), width);
        return true;
    }
    const auto at = static_cast<std::size_t>(h - host.begin());
    const std::size_t row = at / width;
    std::printf("%-13s DIFFERS: pixel (%zu, %zu) sample %zu, value %zu: CPU %a, GPU %a\n", stem, row / samples % side,
                row / samples / side, row % samples, at % width, static_cast<double>(std::bit_cast<float>(*h)),
                static_cast<double>(std::bit_cast<float>(*d)));
    return false;
}

} // namespace

int main() try {
    const nile::test::gpu::device_info device = nile::test::gpu::device();
    if (!device.present) {
        std::printf("SKIPPED: %s: the GPU values are not compared\n", device.name_or_reason.c_str());
        return skipped;
    }
    std::printf("device: %s\n", device.name_or_reason.c_str());
    bool ok = true;
#define NILE_COMPARE(stem)                                                                                             \
    ok = compare<nile::sampler<nile::test::examples::stem>>(#stem, nile::test::gpu::values::stem) && ok;
    NILE_EXAMPLE_SPECS(NILE_COMPARE)
#undef NILE_COMPARE
    return ok ? 0 : 1;
} catch (const std::exception& e) {
    std::printf("error: %s\n", e.what());
    return 1;
}
