// What a subspace sample is: flat float aggregates a user destructures (DESIGN §7), and the
// fixed-point forms elements compute in (32-bit fractions, MSB = first digit) before the one
// conversion to float (core/fixed_point.hpp).
#pragma once

#include "nile/core/fixed_point.hpp"

#include <cstdint>

namespace nile {

struct value1 {
    float x;
    friend constexpr bool operator==(const value1&, const value1&) = default;
};
struct value2 {
    float x, y;
    friend constexpr bool operator==(const value2&, const value2&) = default;
};
struct value3 {
    float x, y, z;
    friend constexpr bool operator==(const value3&, const value3&) = default;
};

struct fixed1 {
    std::uint32_t x;
    friend constexpr bool operator==(const fixed1&, const fixed1&) = default;
};
struct fixed2 {
    std::uint32_t x, y;
    friend constexpr bool operator==(const fixed2&, const fixed2&) = default;
};
struct fixed3 {
    std::uint32_t x, y, z;
    friend constexpr bool operator==(const fixed3&, const fixed3&) = default;
};

constexpr value1 to_value(fixed1 f) noexcept {
    return {to_unit_float(f.x)};
}
constexpr value2 to_value(fixed2 f) noexcept {
    return {to_unit_float(f.x), to_unit_float(f.y)};
}
constexpr value3 to_value(fixed3 f) noexcept {
    return {to_unit_float(f.x), to_unit_float(f.y), to_unit_float(f.z)};
}
// Elements whose domain is not the unit square (triangle, disc) compute floats directly.
constexpr value1 to_value(value1 v) noexcept {
    return v;
}
constexpr value2 to_value(value2 v) noexcept {
    return v;
}
constexpr value3 to_value(value3 v) noexcept {
    return v;
}

} // namespace nile
