// Baseline "stratified": per pixel and per 2D request, the spp samples take the cells of a
// 2^ceil(m/2) × 2^floor(m/2) grid in a hashed order, jittered inside each cell (pbrt-v4's
// StratifiedSampler, without its cursor). Each pixel and request is shuffled independently. Its
// film is such a grid too: the plain jittered grid the NILE samplers' film improves on.
#pragma once

#include "nile/baseline/baseline.hpp"
#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/scramble/bit_permutation.hpp"

#include <limits>

namespace nile {

class stratified_baseline {
public:
    stratified_baseline(image img, std::uint64_t spp, std::uint64_t seed)
        : image_{img}, log2_spp_{checked_log2_spp(spp)}, seed_{seed} {}

    int max_dimensions() const noexcept { return std::numeric_limits<int>::max(); }

    std::uint32_t value(std::uint32_t x, std::uint32_t y, std::uint64_t s, int d) const {
        check_baseline_dimension(d, max_dimensions());
        const film_fixed p = stratified_pair(x, y, s, static_cast<std::uint64_t>(d / 2) + 1);
        return (d & 1) == 0 ? p.x : p.y;
    }

    film_fixed film(std::uint32_t x, std::uint32_t y, std::uint64_t s) const { return stratified_pair(x, y, s, 0); }

private:
    film_fixed stratified_pair(std::uint32_t x, std::uint32_t y, std::uint64_t s, std::uint64_t request) const {
        image_.check_pixel(x, y);
        const std::uint64_t pass = s >> log2_spp_;
        const std::uint64_t key = hash_words({seed_, x, y, request, pass});
        const std::uint64_t cell = permute_bits(s, log2_spp_, key);
        return jittered_in_cell(cell, hash_combine(key, s));
    }

    /// The cell index read as a Morton code gives the grid's x and y bits; a hashed jitter places
    /// the sample inside the cell.
    film_fixed jittered_in_cell(std::uint64_t cell_index, std::uint64_t jitter_key) const noexcept {
        const morton_point cell = morton_decode(cell_index);
        const int x_bits = (log2_spp_ + 1) / 2, y_bits = log2_spp_ / 2;
        const std::uint64_t jitter = mix64(jitter_key);
        // Cell bits on top, the jitter's leading bits below them; 64-bit shifts keep x_bits = 0 defined.
        const auto place = [](std::uint32_t cell_bits_value, int cell_bits, std::uint32_t random) {
            return static_cast<std::uint32_t>(((std::uint64_t{cell_bits_value} << 32) | random) >> cell_bits);
        };
        return {place(cell.x, x_bits, static_cast<std::uint32_t>(jitter)),
                place(cell.y, y_bits, static_cast<std::uint32_t>(jitter >> 32))};
    }

    image image_;
    int log2_spp_;
    std::uint64_t seed_;
};

} // namespace nile
