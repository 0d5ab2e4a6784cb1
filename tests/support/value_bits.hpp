// Bit-for-bit comparison of sampler values for the agreement tests (typed, dynamic, CLI): float ==
// calls -0.0 and +0.0 equal, so these tests compare the bits of each coordinate instead. And unit
// floats back in fixed point, for the tests that count cells.
#pragma once

#include "nile/sampler/subspace.hpp"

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

/// A float of [0, 1) back in 32-bit fixed point: exact, the float keeps the top 24 bits (DESIGN
/// §5).
inline std::uint32_t fixed_of(float v) {
    return static_cast<std::uint32_t>(static_cast<double>(v) * 0x1p32);
}
inline std::uint32_t fixed_of(value1 v) {
    return fixed_of(v.x);
}
inline std::array<std::uint32_t, 2> fixed_of(value2 v) {
    return {fixed_of(v.x), fixed_of(v.y)};
}

/// An any_value's alternative, then the bits of its coordinates.
inline std::vector<std::uint32_t> value_bits(const any_value& v) {
    std::vector<std::uint32_t> out{static_cast<std::uint32_t>(v.index())};
    std::visit(
        [&out](const auto& value) {
            for (std::uint32_t w : value_bits(value)) out.push_back(w);
        },
        v);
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
