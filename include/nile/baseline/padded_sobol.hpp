// Baseline "paddedsobol" (pbrt-v4's PaddedSobolSampler): each pixel and each 2D request gets its
// own shuffled, Owen-scrambled (0,m,2)-net of Sobol' dimensions (0, 1). Nets are uncorrelated
// between pixels, so the error is white noise. The film position is request 0.
#pragma once

#include "nile/baseline/baseline.hpp"
#include "nile/baseline/sobol_pair.hpp"
#include "nile/core/hash.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/scramble/bit_permutation.hpp"

#include <limits>

namespace nile {

class padded_sobol_baseline {
public:
    padded_sobol_baseline(image img, std::uint64_t spp, std::uint64_t seed)
        : image_{img}, log2_spp_{checked_log2_spp(spp)}, seed_{seed} {}

    int max_dimensions() const noexcept { return std::numeric_limits<int>::max(); }

    std::uint32_t value(std::uint32_t x, std::uint32_t y, std::uint64_t s, int d) const {
        check_baseline_dimension(d, max_dimensions());
        const std::uint64_t key = request_key(x, y, static_cast<std::uint64_t>(d / 2) + 1);
        return scrambled_sobol_pair(shuffled_index(s, key), (d & 1), key);
    }

    film_fixed film(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        const std::uint64_t key = request_key(x, y, 0);
        return scrambled_sobol_pair(shuffled_index(s, key), key);
    }

private:
    std::uint64_t request_key(std::uint32_t x, std::uint32_t y, std::uint64_t request) const {
        image_.check_pixel(x, y);
        return hash_words({seed_, x, y, request});
    }
    // Samples past spp continue into the next aligned block of the sequence, shuffled again.
    std::uint64_t shuffled_index(std::uint64_t s, std::uint64_t key) const noexcept {
        const std::uint64_t pass = s >> log2_spp_;
        return (pass << log2_spp_) | permute_bits(s, log2_spp_, hash_combine(key, pass));
    }

    image image_;
    int log2_spp_;
    std::uint64_t seed_;
};

} // namespace nile
