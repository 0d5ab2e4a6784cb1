// The image a sampler serves: width × height pixels, each side in [1, 65536] (DESIGN §2).
// Sizes come from any integral type and are range-checked, so a negative or oversized size is an
// error instead of a wrapped value.
#pragma once

#include "nile/core/bits.hpp"

#include <concepts>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace nile {

inline constexpr std::uint32_t max_image_side = 65536;

struct image {
    std::uint32_t width;
    std::uint32_t height;

    template <std::integral W, std::integral H>
    constexpr image(W w, H h) : width{checked_side(w, "width")}, height{checked_side(h, "height")} {}

    /// log2 of the padded square side R, the smallest power of two >= max(width, height): the
    /// resolution of the Morton codes that cover the image.
    constexpr int log2_padded_side() const noexcept {
        return log2_ceil(width > height ? width : height);
    }

    /// Throws std::out_of_range unless (x, y) is a pixel of this image.
    constexpr void check_pixel(std::uint32_t x, std::uint32_t y) const {
        if (x >= width || y >= height)
            throw std::out_of_range("nile: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                    ") is outside the " + std::to_string(width) + " x " +
                                    std::to_string(height) + " image");
    }

private:
    template <std::integral T>
    static constexpr std::uint32_t checked_side(T side, const char* what) {
        if (!std::in_range<std::uint32_t>(side) || side < T{1} ||
            static_cast<std::uint32_t>(side) > max_image_side)
            throw std::invalid_argument(std::string{"nile::image: "} + what + " " +
                                        std::to_string(side) + " is outside [1, 65536]");
        return static_cast<std::uint32_t>(side);
    }
};

} // namespace nile
