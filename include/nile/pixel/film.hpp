// Film positions inside a pixel (DESIGN §2): the subpixel cell is demorton(s mod spp) — a 2^k grid
// for even m = 2k, 2^(k+1) columns × 2^k rows for odd m = 2k + 1 — and a hashed jitter places the
// sample inside its cell. The cell's coarse levels come from the high digits of s, the elements'
// major intervals from the low digits of n, so film and elements are jointly stratified per pixel.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"

#include <cstdint>

namespace nile {

/// A film position as two 32-bit fixed-point fractions of the pixel.
struct film_fixed {
    std::uint32_t x, y;
};

/// The film position of within-pixel sample `within` (= s mod spp) of a pixel with spp = 2^m;
/// `jitter_key` must be unique per sample (the composite index hashed with the sampler's film seed).
constexpr film_fixed film_position(std::uint64_t within, int log2_spp, std::uint64_t jitter_key) noexcept {
    const morton_point cell = morton_decode(within);
    const int x_bits = (log2_spp + 1) / 2, y_bits = log2_spp / 2;
    const std::uint64_t jitter = mix64(jitter_key);
    // Cell bits on top, the jitter's leading bits below them; 64-bit shifts keep x_bits = 0 defined.
    const auto place = [](std::uint32_t cell_index, int cell_bits, std::uint32_t random) {
        return static_cast<std::uint32_t>(((std::uint64_t{cell_index} << 32) | random) >> cell_bits);
    };
    return {place(cell.x, x_bits, static_cast<std::uint32_t>(jitter)),
            place(cell.y, y_bits, static_cast<std::uint32_t>(jitter >> 32))};
}

/// The seed of the film's stream under a sampler's global seed: the film is seeded like a
/// dimension past the last SZ dimension, so it never shares a seed with an element. Samplers
/// compute it once.
constexpr std::uint64_t film_seed(std::uint64_t global_seed) noexcept {
    constexpr std::uint64_t film_stream = 0x66696c6dull; // "film"
    return derive_seed(global_seed, film_stream);
}

/// The jitter key of the sample with composite index n, from film_seed(global seed).
constexpr std::uint64_t film_jitter_key(std::uint64_t film_seed, std::uint64_t n) noexcept {
    return hash_combine(film_seed, n);
}

} // namespace nile
