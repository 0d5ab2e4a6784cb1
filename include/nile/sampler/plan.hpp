// A sampler's plan: everything the engine reads of a spec, compiled from the checked spec once
// (sampler/compile.hpp; in constant evaluation for the typed sampler, at run time for the dynamic
// one). Settings are enums and numbers, each binding's facts and name are worked out, and the
// elements are a tree of catalogue indices, resolved parameters and provider links, so nothing
// downstream reads the AST, a setting by its name or a parameter's default again. A literal type:
// the typed sampler's plan is a constexpr value, which its element factory takes as a reference
// template argument.
#pragma once

#include "nile/pixel/zindex.hpp"
#include "nile/sequence/sequence.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/registry.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>

namespace nile {

struct sampler_settings {
    sequence_kind sequence = sequence_kind::sz;
    pixel_order pixels = pixel_order::zorder;
    std::uint64_t spp = 16;
    std::uint64_t seed = 0;
};

/// What a sampler reads off a binding on every get: its digest, where its elements' SZ dimensions
/// start and step, how many elements it has and whether it binds pairs.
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
    /// Whether it gives SZ dimension d a default name (`d<d>`): the first dimension of one of its elements.
    constexpr bool starts_element_at(std::uint64_t d) const noexcept {
        return d >= first && (d - first) % step == 0 && (d - first) / step < count;
    }
};

/// A node of the plan's element tree: a binding's element or a provider nested in one.
struct plan_node {
    static constexpr std::uint16_t none = 0xffff;
    static constexpr std::size_t role_count = std::size(spec::role_names);

    spec::name kind{}; // the element's name: a user's bound element is found by it
    /// Its index in the catalogue (catalogue_rules::index): the catalogue's size for a user's element.
    std::size_t catalogue_index = 0;
    /// Parameter i of the element's declaration: an integer's value (the spec's, else the
    /// default), a choice's the catalogue index of the element it names.
    std::uint64_t params[std::extent_v<decltype(spec::element_declaration::params)>]{};
    /// The node providing role r, or none where the spec leaves it to the default.
    std::array<std::uint16_t, role_count> providers = [] {
        std::array<std::uint16_t, role_count> every{};
        every.fill(none);
        return every;
    }();
};
static_assert(spec::capacity::elements < plan_node::none, "a node index must never read as none");

/// A binding as the samplers serve it.
struct plan_binding {
    binding_facts facts{};
    bool named = false;     // `as name`; else its elements are named `d<dimension>`
    bool array = false;     // a named range: one array subspace `name[i]`
    spec::name subspace{};  // the `as` name
    std::uint16_t root = 0; // its element, a node of the plan
    /// The largest log2 spp whose bit budget the binding holds (compile.hpp: the spp re-check).
    unsigned max_log2_spp = 0;
    spec::location at{}; // the binding's first token, where a budget error is reported
};

struct sampler_plan {
    spec::name sampler{};
    sampler_settings settings{};
    /// One past the highest SZ dimension the bindings read (a pair reads two).
    std::uint64_t dimensions_read = 0;
    plan_binding bindings[spec::capacity::bindings]{};
    plan_node nodes[spec::capacity::elements]{};
    std::uint16_t binding_count = 0;
    std::uint16_t node_count = 0;
};

/// Where a subspace lives: binding `binding`; element `first` of it for a default-named dimension
/// of an unnamed range; `count` > 1 for a named array (`bounce[0..count)`).
struct subspace_location {
    int binding = -1;
    std::size_t first = 0;
    std::size_t count = 1;
    constexpr bool found() const noexcept { return binding >= 0; }
};

/// The subspace called `name` (an `as` name, or the default `d<dim>`).
constexpr subspace_location find_subspace(const sampler_plan& plan, std::string_view name) noexcept {
    const std::optional<std::uint64_t> dimension = spec::detail::default_name_dimension(name);
    for (std::size_t i = 0; i < plan.binding_count; ++i) {
        const plan_binding& b = plan.bindings[i];
        if (b.named) {
            if (b.subspace.view() == name) return {static_cast<int>(i), 0, b.facts.count};
        } else if (dimension && b.facts.starts_element_at(*dimension)) {
            return {static_cast<int>(i), static_cast<std::size_t>((*dimension - b.facts.first) / b.facts.step), 1};
        }
    }
    return {};
}

/// The error that spp, replacing the plan's own, causes, or none, as spec::check with that spp
/// reports it: none for the plan's own spp (0 stands for it, as in spec::check), errc::bad_value
/// at {0, 0} for an spp the `spp` setting does not allow, else errc::bit_budget_exceeded at the
/// first binding whose budget it breaks (the largest spp each holds is worked out by compile). A
/// sampler constructed with spp throws it; a tool (the nile command) may report it first, with
/// the spec's file.
constexpr spec::error spp_override_error(const sampler_plan& plan, std::uint64_t spp) noexcept {
    if (spp == 0 || spp == plan.settings.spp) return {};
    if (!spec::detail::allowed_spp(spp)) return {spec::errc::bad_value, {}};
    const auto m = static_cast<unsigned>(std::countr_zero(spp));
    for (std::size_t i = 0; i < plan.binding_count; ++i)
        if (m > plan.bindings[i].max_log2_spp) return {spec::errc::bit_budget_exceeded, plan.bindings[i].at};
    return {};
}

} // namespace nile
