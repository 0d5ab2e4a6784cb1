// What a checked spec says a sampler is, read off its AST once for both the typed and the dynamic
// sampler: the settings, and where each subspace lives (its binding, SZ dimensions, array size).
#pragma once

#include "nile/pixel/zindex.hpp"
#include "nile/sequence/sequence.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/registry.hpp"

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace nile {

struct sampler_settings {
    sequence_kind sequence = sequence_kind::sz;
    pixel_order pixels = pixel_order::zorder;
    std::uint64_t spp = 16;
    std::uint64_t seed = 0;
};

namespace detail {

/// Which of the registry's choices setting `key` takes in a checked spec (its default when the
/// spec gives none), as an index: the enums above list the choices in the registry's order.
constexpr std::size_t choice_of(const spec::spec_ast& ast, std::string_view key) noexcept {
    const spec::parameter_info& p = *spec::find_by_name(spec::settings, key);
    if (const auto* v = spec::detail::setting_value(ast, key))
        for (std::size_t i = 0; i < std::size(p.choices); ++i)
            if (p.choices[i] == v->word.view()) return i;
    return static_cast<std::size_t>(p.fallback);
}

/// Whether setting `key`'s choices are exactly `names`, in order.
constexpr bool choices_are(std::string_view key, std::initializer_list<std::string_view> names) noexcept {
    const spec::parameter_info& p = *spec::find_by_name(spec::settings, key);
    if (std::size(p.choices) != names.size()) return false;
    std::size_t i = 0;
    for (const std::string_view n : names)
        if (p.choices[i++] != n) return false;
    return true;
}

// A choice the registry gains must gain its enumerator too, rather than read as another.
static_assert(choices_are("sequence", {"sz", "sobol"}), "sequence_kind must list the registry's sequences in order");
static_assert(choices_are("pixels", {"zorder", "morton"}), "pixel_order must list the registry's orders in order");
static_assert(static_cast<int>(sequence_kind::sobol) == 1 && static_cast<int>(pixel_order::morton) == 1);

} // namespace detail

constexpr sampler_settings settings_of(const spec::spec_ast& ast) noexcept {
    sampler_settings s;
    s.sequence = static_cast<sequence_kind>(detail::choice_of(ast, "sequence"));
    s.pixels = static_cast<pixel_order>(detail::choice_of(ast, "pixels"));
    if (const auto* v = spec::detail::setting_value(ast, "spp")) s.spp = v->integer.value;
    if (const auto* v = spec::detail::setting_value(ast, "seed")) s.seed = v->integer.value;
    return s;
}

/// Where a subspace lives: binding `binding` of the AST; element `first` of it for a default-named
/// dimension of an unnamed array; `count` > 1 for a named array (`bounce[0..count)`).
struct subspace_location {
    int binding = -1;
    std::size_t first = 0;
    std::size_t count = 1;
    constexpr bool found() const noexcept { return binding >= 0; }
};

/// Elements a binding makes: one for `dim` and `dims a, b`, one per dimension or aligned pair for
/// the ranges.
constexpr std::size_t element_count(const spec::binding& b) noexcept {
    switch (b.target) {
    case spec::target_kind::dim:
    case spec::target_kind::dims_pair: return 1;
    case spec::target_kind::dims_range: return static_cast<std::size_t>(b.second.value - b.first.value + 1);
    case spec::target_kind::pairs_range: return static_cast<std::size_t>(b.second.value - b.first.value + 1) / 2;
    }
    return 0;
}

/// SZ dimensions from one element of binding b to the next: 2 for `pairs`, else 1.
constexpr std::uint64_t dimension_step(const spec::binding& b) noexcept {
    return b.target == spec::target_kind::pairs_range ? 2 : 1;
}

/// The first SZ dimension of element i of binding b (a pair element reads it and the next one).
constexpr std::uint64_t element_dimension(const spec::binding& b, std::size_t i) noexcept {
    return b.first.value + dimension_step(b) * i;
}

/// One past the highest SZ dimension the spec's bindings read (a pair reads two).
constexpr std::uint64_t dimensions_read(const spec::spec_ast& ast) noexcept {
    std::uint64_t end = 0;
    for (std::size_t i = 0; i < ast.binding_count; ++i) {
        const spec::binding& b = ast.bindings[i];
        const std::uint64_t last =
            element_dimension(b, element_count(b) - 1) + (spec::detail::is_pair_target(b.target) ? 1 : 0);
        end = last + 1 > end ? last + 1 : end;
    }
    return end;
}

/// The subspace called `name` (an `as` name, or the default `d<dim>`).
constexpr subspace_location find_subspace(const spec::spec_ast& ast, std::string_view name) noexcept {
    for (std::size_t i = 0; i < ast.binding_count; ++i) {
        const spec::binding& b = ast.bindings[i];
        if (b.named) {
            if (b.subspace.view() == name) return {static_cast<int>(i), 0, element_count(b)};
            continue;
        }
        if (!spec::detail::is_default_name_of(name, b)) continue;
        const std::uint64_t d = spec::to_integer(name.substr(1)).value;
        return {static_cast<int>(i), static_cast<std::size_t>((d - b.first.value) / dimension_step(b)), 1};
    }
    return {};
}

/// Whether binding b makes an array subspace (`name[i]`) rather than scalar ones.
constexpr bool is_array(const spec::binding& b) noexcept {
    return b.named && (b.target == spec::target_kind::dims_range || b.target == spec::target_kind::pairs_range);
}

} // namespace nile
