// The image a sampler serves: width × height pixels, each side in [1, 65536] (DESIGN §2).
// Sizes and pixel coordinates come from any integer type and are range-checked, so a negative or
// oversized one is an error instead of a wrapped value.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/device.hpp"

#include <concepts>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace nile {

inline constexpr std::uint32_t max_image_side = 65536;

/// The integer types a size or a pixel coordinate may come in: every integral type but bool and the
/// character types (std::in_range takes no others, and none of them is a count).
template <class T>
concept image_integer =
    std::integral<T> && !std::same_as<T, bool> && !std::same_as<T, char> && !std::same_as<T, wchar_t> &&
    !std::same_as<T, char8_t> && !std::same_as<T, char16_t> && !std::same_as<T, char32_t>;

/// A pixel, (x, y) from the top-left corner.
struct pixel_position {
    std::uint32_t x, y;
};

struct image {
    std::uint32_t width;
    std::uint32_t height;

    template <image_integer W, image_integer H>
    constexpr image(W w, H h) : width{checked_side(w, "width")}, height{checked_side(h, "height")} {}

    /// log2 of the padded square side R, the smallest power of two >= max(width, height): the
    /// resolution of the Morton codes that cover the image.
    constexpr int log2_padded_side() const noexcept { return log2_ceil(width > height ? width : height); }

    /// (x, y) as a pixel of this image, from any integer types; throws std::out_of_range, naming
    /// the coordinates as given (a negative or 64-bit one is never wrapped), unless it is one (on a
    /// GPU: a precondition, core/device.hpp).
    template <image_integer X, image_integer Y>
    constexpr pixel_position checked_pixel(X x, Y y) const {
        NILE_CHECK_RANGE(std::in_range<std::uint32_t>(x) && std::in_range<std::uint32_t>(y) &&
                             static_cast<std::uint32_t>(x) < width && static_cast<std::uint32_t>(y) < height,
                         "nile: the pixel is outside the image",
                         throw std::out_of_range("nile: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                                 ") is outside the " + std::to_string(width) + " x " +
                                                 std::to_string(height) + " image"));
        return {static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)};
    }

    /// Throws std::out_of_range unless (x, y) is a pixel of this image.
    constexpr void check_pixel(std::uint32_t x, std::uint32_t y) const { (void)checked_pixel(x, y); }

private:
    template <image_integer T>
    static constexpr std::uint32_t checked_side(T side, const char* what) {
        if (!std::in_range<std::uint32_t>(side) || side < T{1} || static_cast<std::uint32_t>(side) > max_image_side)
            throw std::invalid_argument(std::string{"nile::image: "} + what + " " + std::to_string(side) +
                                        " is outside [1, 65536]");
        return static_cast<std::uint32_t>(side);
    }
};

} // namespace nile
