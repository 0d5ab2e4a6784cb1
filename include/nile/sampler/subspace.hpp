// A subspace named at run time, as tools list and read them (`nile sample`, the evaluation, the
// tests): its entry, its label, its value of any arity, and the facts by which a sampler locates a
// binding's elements and tells an entry of another spec at a glance. Both samplers use these.
#pragma once

#include "nile/core/hash.hpp"
#include "nile/element/value.hpp"
#include "nile/sampler/layout.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"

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
/// binding_digest, by which a sampler tells an entry of another spec at a glance.
struct subspace_entry {
    std::string label;
    int binding;
    std::size_t index;
    bool pair;
    std::uint64_t digest;
};

/// A digest of everything a binding's labels and values depend on: its target (kind and
/// dimensions), its name and its element's kind. Constexpr, so a typed sampler holds its
/// bindings' digests as constants.
constexpr std::uint64_t binding_digest(const spec::spec_ast& ast, const spec::binding& b) noexcept {
    std::uint64_t h = hash_words({static_cast<std::uint64_t>(b.target), b.first.value, b.second.value, b.named});
    for (const char c : b.subspace.view()) h = hash_combine(h, static_cast<unsigned char>(c));
    for (const char c : ast.elements[b.root].kind.view()) h = hash_combine(h, static_cast<unsigned char>(c));
    return h;
}

/// The label of element k of binding b: its name, `d<dim>` without one, `[k]` for arrays.
inline std::string subspace_label(const spec::binding& b, std::size_t k) {
    // Appended piece by piece: g++ 12 warns spuriously (-Wrestrict) on "literal" + string.
    std::string label{b.named ? b.subspace.view() : std::string_view{"d"}};
    if (!b.named) label += std::to_string(element_dimension(b, k));
    if (is_array(b)) {
        label += '[';
        label += std::to_string(k);
        label += ']';
    }
    return label;
}

/// What a sampler reads off a binding on every get, computed once: its digest, where its
/// elements' SZ dimensions start and step, how many elements it has and whether it binds pairs.
struct binding_facts {
    std::uint64_t digest;
    std::uint64_t first;
    std::uint64_t step;
    std::size_t count;
    bool pair;

    /// The first SZ dimension of element i.
    constexpr std::uint64_t dimension(std::size_t i) const noexcept { return first + step * i; }
    /// Whether the binding makes one subspace, whose seeds the samplers keep.
    constexpr bool scalar() const noexcept { return count == 1; }
};

constexpr binding_facts facts_of(const spec::spec_ast& ast, const spec::binding& b) noexcept {
    return {binding_digest(ast, b), element_dimension(b, 0), dimension_step(b), element_count(b),
            spec::detail::is_pair_target(b.target)};
}

/// Throws std::invalid_argument unless `entry` is one list_subspaces gives for the spec whose
/// `bindings` facts these are: an entry of another spec must not index this one's bindings. The
/// check compares numbers (the digests), not labels.
inline void check_entry(const binding_facts* facts, std::size_t bindings, const subspace_entry& entry) {
    const bool fits = entry.binding >= 0 && static_cast<std::size_t>(entry.binding) < bindings &&
                      entry.digest == facts[entry.binding].digest && entry.index < facts[entry.binding].count &&
                      entry.pair == facts[entry.binding].pair;
    if (!fits) throw std::invalid_argument("nile: subspace entry '" + entry.label + "' is not one of this spec's");
}

} // namespace nile
