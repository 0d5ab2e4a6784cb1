// Bit-for-bit comparison of sampler values for the agreement tests (typed, dynamic, CLI): float ==
// calls -0.0 and +0.0 equal, so these tests compare the bits of each coordinate instead.
#pragma once

#include "nile/sampler/dynamic_elements.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <variant>
#include <vector>

namespace nile::test {

/// The bits of each coordinate of a value1, value2 or value3.
template <class Value>
std::vector<std::uint32_t> value_bits(const Value& v) {
    static_assert(sizeof(Value) % sizeof(float) == 0, "a value is a run of floats");
    const auto words = std::bit_cast<std::array<std::uint32_t, sizeof(Value) / sizeof(float)>>(v);
    return {words.begin(), words.end()};
}

/// An any_value's alternative, then the bits of its coordinates.
inline std::vector<std::uint32_t> value_bits(const any_value& v) {
    std::vector<std::uint32_t> out{static_cast<std::uint32_t>(v.index())};
    std::visit([&out](const auto& value) {
        for (std::uint32_t w : value_bits(value)) out.push_back(w);
    }, v);
    return out;
}

/// The bits of a column of values, one after another.
template <class Value>
std::vector<std::uint32_t> value_bits(const std::vector<Value>& values) {
    std::vector<std::uint32_t> out;
    for (const Value& v : values)
        for (std::uint32_t w : value_bits(v)) out.push_back(w);
    return out;
}

} // namespace nile::test
