// The compile-time diagnostic of get<"name">() for a name the spec does not define: the name asked
// for and every name the spec defines, as types whose template arguments are characters, which
// g++ 12 and clang 14 both print as text (`name<'l', 'e', 'n', 's'>`), where clang prints a
// fixed_string argument as character codes.
#pragma once

#include "nile/sampler/plan.hpp"
#include "nile/sampler/subspace.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/fixed_string.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>

namespace nile::detail {

/// A name as a type.
template <char... C>
struct name {};

/// The names a spec defines, as a type.
template <class... Names>
struct subspaces {};

constexpr std::size_t subspace_name_count(const sampler_plan& plan) noexcept {
    std::size_t count = 0;
    for (std::size_t i = 0; i < plan.binding_count; ++i)
        count += plan.bindings[i].named ? 1 : plan.bindings[i].facts.count;
    return count;
}

/// Name n of the spec, in binding order.
constexpr subspace_name nth_subspace_name(const sampler_plan& plan, std::size_t n) noexcept {
    for (std::size_t i = 0; i < plan.binding_count; ++i) {
        const plan_binding& b = plan.bindings[i];
        const std::size_t here = b.named ? 1 : b.facts.count;
        if (n < here) return subspace_name_of(b, n);
        n -= here;
    }
    return {};
}

template <const sampler_plan& Plan, std::size_t N, std::size_t... I>
auto nth_name_type(std::index_sequence<I...>) -> name<nth_subspace_name(Plan, N).text[I]...>;

template <const sampler_plan& Plan, std::size_t... N>
auto names_type(std::index_sequence<N...>)
    -> subspaces<decltype(nth_name_type<Plan, N>(std::make_index_sequence<nth_subspace_name(Plan, N).size>{}))...>;

template <spec::fixed_string Name, std::size_t... I>
auto asked_type(std::index_sequence<I...>) -> name<Name.data[I]...>;

/// The names of the spec whose plan is Plan.
template <const sampler_plan& Plan>
using subspaces_of = decltype(names_type<Plan>(std::make_index_sequence<subspace_name_count(Plan)>{}));

/// Name as a type.
template <spec::fixed_string Name>
using name_of = decltype(asked_type<Name>(std::make_index_sequence<Name.size()>{}));

template <class Asked, class Defined>
inline constexpr bool spec_defines = false;

/// What get<"name">() gives for a name the spec does not define, after the assertion that says so:
/// the members code reads of a 2D value (`.x`, `.y`, `auto [u, v]`) and a conversion to any value
/// type, so that using the get adds no second error (about `void`) to the one that names the
/// mistake. Code that reads a 3D value's `.z` or binds three names still draws one.
struct unknown_subspace {
    float x = 0, y = 0;
    template <class Value>
    constexpr operator Value() const noexcept {
        return Value{};
    }
};

/// Called for a name the spec does not define: either compiler's first line shows both types.
template <class Asked, class Defined>
consteval void no_subspace_named() {
    static_assert(spec_defines<Asked, Defined>,
                  "nile: get<\"name\">(): the spec defines no subspace of this name (the first type "
                  "spells the name asked for, the second the spec's subspaces)");
}

} // namespace nile::detail
