// A subspace named at run time, as tools list and read them (`nile sample`, the evaluation, the
// tests): its entry, its label and its value of any arity. Both samplers use these.
#pragma once

#include "nile/element/value.hpp"
#include "nile/sampler/plan.hpp"
#include "nile/spec/ast.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

namespace nile {

/// A subspace value whose arity is known only at run time.
using any_value = std::variant<value1, value2, value3>;

/// Whether T is a value type an any_value holds.
template <class T>
inline constexpr bool is_subspace_value =
    std::is_same_v<T, value1> || std::is_same_v<T, value2> || std::is_same_v<T, value3>;

/// The value of subspace `label` (`bounce[3]` for element 3 of an array `bounce`, where `index`
/// is 3) as the type T the caller expects; std::invalid_argument naming the type it holds and T
/// where they differ, where std::get would say only "wrong index for variant".
template <class T>
T value_as(const any_value& v, std::string_view label, std::size_t index = ~std::size_t{0}) {
    static_assert(is_subspace_value<T>, "nile: get_as<T>() takes nile::value1, nile::value2 or nile::value3");
    if constexpr (is_subspace_value<T>) // else the assertion is the one error
        if (const T* t = std::get_if<T>(&v)) return *t;
    constexpr std::string_view types[] = {"value1 (a 1D value)", "value2 (a 2D point)", "value3 (a 3D point)"};
    constexpr std::size_t asked = std::is_same_v<T, value1> ? 0 : std::is_same_v<T, value2> ? 1 : 2;
    std::string name{label};
    if (index != ~std::size_t{0}) name += '[' + std::to_string(index) + ']';
    throw std::invalid_argument("nile: subspace '" + name + "' holds a " + std::string{types[v.index()]} +
                                "; get_as asked for a " + std::string{types[asked]});
}

/// One subspace as a tool lists it: `light`, `d5`, `bounce[3]`. `digest` is its binding's
/// digest (compile.hpp's binding_digest), by which a sampler tells an entry of another spec at a glance.
struct subspace_entry {
    std::string label;
    int binding;
    std::size_t index;
    bool pair;
    std::uint64_t digest;
};

namespace detail {

/// A subspace's name: its `as` name (one for a named array), else `d<dim>`.
struct subspace_name {
    char text[spec::capacity::name_length]{}; // "d" and a 64-bit dimension take 21
    std::size_t size = 0;

    constexpr std::string_view view() const noexcept { return {text, size}; }
};

/// The name of element `element` of binding b: its `as` name, else `d<dimension>`. A constant
/// expression: the names get<"name">()'s diagnostic lists (name_diagnostic.hpp) and the device
/// tests (tests/cuda) use, and subspace_label's start.
constexpr subspace_name subspace_name_of(const plan_binding& b, std::size_t element) noexcept {
    subspace_name out;
    if (b.named) {
        for (const char c : b.subspace.view()) out.text[out.size++] = c;
        return out;
    }
    char digits[20]{};
    std::size_t count = 0;
    for (std::uint64_t d = b.facts.dimension(element); count == 0 || d != 0; d /= 10)
        digits[count++] = static_cast<char>('0' + d % 10);
    out.text[out.size++] = 'd';
    while (count > 0) out.text[out.size++] = digits[--count];
    return out;
}

} // namespace detail

/// The label of element k of binding b: its name, `d<dim>` without one, `[k]` for arrays.
inline std::string subspace_label(const plan_binding& b, std::size_t k) {
    // Appended piece by piece: g++ 12 warns spuriously (-Wrestrict) on "literal" + string.
    std::string label{detail::subspace_name_of(b, k).view()};
    if (b.array) {
        label += '[';
        label += std::to_string(k);
        label += ']';
    }
    return label;
}

/// Throws std::invalid_argument unless `entry` is one list_subspaces gives for this plan's spec:
/// an entry of another spec must not index this one's bindings. The check compares numbers (the
/// digests), not labels.
inline void check_entry(const sampler_plan& plan, const subspace_entry& entry) {
    // Every comparison made, then one branch: the check runs on every get by entry. A negative
    // binding is out of range as a size_t; an out-of-range one reads binding 0's facts (the table
    // has room for every binding), and in_range rejects it.
    const auto binding = static_cast<std::size_t>(entry.binding);
    const bool in_range = binding < plan.binding_count;
    const binding_facts& f = plan.bindings[in_range ? binding : 0].facts;
    const bool fits = in_range & (entry.digest == f.digest) & (entry.index < f.count) & (entry.pair == f.pair);
    if (!fits) throw std::invalid_argument("nile: subspace entry '" + entry.label + "' is not one of this spec's");
}

} // namespace nile
