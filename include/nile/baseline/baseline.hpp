// The one interface every baseline sampler offers: a pure function of (pixel, sample index,
// dimension), no cursor, so values never depend on call order. Values are 32-bit fixed-point
// fractions; dimensions pair up as (2j, 2j+1) for 2D requests, and the film position is its own
// request (a baseline's "pair 0", as a renderer's camera asks first).
#pragma once

#include "nile/pixel/film.hpp"
#include "nile/pixel/image.hpp"

#include <concepts>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace nile {

template <class B>
concept baseline_sampler = requires(const B& b, std::uint32_t x, std::uint32_t y, std::uint64_t s, int d) {
    { b.film(x, y, s) } -> std::same_as<film_fixed>;
    { b.value(x, y, s, d) } -> std::same_as<std::uint32_t>;
    { b.max_dimensions() } -> std::convertible_to<int>;
};

/// Throws std::out_of_range unless dimension d is in [0, max_dimensions).
inline void check_baseline_dimension(int d, int max_dimensions) {
    if (d < 0 || d >= max_dimensions)
        throw std::out_of_range("nile: dimension " + std::to_string(d) + " is outside [0, " +
                                std::to_string(max_dimensions) + ")");
}

} // namespace nile
