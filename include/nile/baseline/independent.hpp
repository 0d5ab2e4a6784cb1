// Baseline "independent": every value is its own hash of (seed, pixel, sample, dimension): white
// noise, the reference point every other sampler must beat.
#pragma once

#include "nile/baseline/baseline.hpp"
#include "nile/core/hash.hpp"

#include <limits>

namespace nile {

class independent_baseline {
public:
    independent_baseline(image img, std::uint64_t seed) : image_{img}, seed_{seed} {}

    int max_dimensions() const noexcept { return std::numeric_limits<int>::max(); }

    std::uint32_t value(std::uint32_t x, std::uint32_t y, std::uint64_t s, int d) const {
        check_baseline_dimension(d, max_dimensions());
        image_.check_pixel(x, y);
        return static_cast<std::uint32_t>(hash_words({seed_, x, y, s, static_cast<std::uint64_t>(d) + 1}) >> 32);
    }

    film_fixed film(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        image_.check_pixel(x, y);
        const std::uint64_t h = hash_words({seed_, x, y, s, 0});
        return {static_cast<std::uint32_t>(h), static_cast<std::uint32_t>(h >> 32)};
    }

private:
    image image_;
    std::uint64_t seed_;
};

} // namespace nile
