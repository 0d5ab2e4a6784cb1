// From a checked spec to its plan (plan.hpp), the one step between the spec layer and the engine:
// the settings decoded into enums, each binding's facts, name and bit budget, each element node's
// catalogue index, resolved parameters and providers. Constexpr, so the typed sampler compiles
// its plan while the program compiles; the dynamic sampler compiles it once at run time. Each
// binding's bit budget is worked out here for every spp, so that a sampler built with another
// spp re-checks it from the plan alone (plan.hpp's spp_override_error).
#pragma once

#include "nile/core/hash.hpp"
#include "nile/element/catalogue.hpp"
#include "nile/sampler/plan.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/registry.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace nile {

namespace detail {

/// Which of the registry's choices setting `key` takes in a checked spec (its default when the
/// spec gives none), as an index: the enums of sampler_settings list the choices in the registry's order.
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

/// The settings of a checked spec, its defaults where it gives none.
constexpr sampler_settings settings_of(const spec::spec_ast& ast) noexcept {
    sampler_settings s;
    s.sequence = static_cast<sequence_kind>(detail::choice_of(ast, "sequence"));
    s.pixels = static_cast<pixel_order>(detail::choice_of(ast, "pixels"));
    if (const auto* v = spec::detail::setting_value(ast, "spp")) s.spp = v->integer.value;
    if (const auto* v = spec::detail::setting_value(ast, "seed")) s.seed = v->integer.value;
    return s;
}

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

/// A digest of everything a binding's labels and values depend on: its target (kind and
/// dimensions), its name and its element's kind, by which a sampler tells an entry of another
/// spec at a glance.
constexpr std::uint64_t binding_digest(const spec::spec_ast& ast, const spec::binding& b) noexcept {
    std::uint64_t h = hash_words({static_cast<std::uint64_t>(b.target), b.first.value, b.second.value, b.named});
    for (const char c : b.subspace.view()) h = hash_combine(h, static_cast<unsigned char>(c));
    for (const char c : ast.elements[b.root].kind.view()) h = hash_combine(h, static_cast<unsigned char>(c));
    return h;
}

namespace detail {

/// Whether binding `index` holds its bit budget (spec/check.hpp's rule) at spp = 2^m.
template <class Rules>
constexpr bool holds_budget(const spec::spec_ast& ast, std::size_t index, unsigned m) noexcept {
    spec::check_context ctx; // the budget reads spp alone
    ctx.spp = std::uint64_t{1} << m;
    ctx.m = m;
    const std::uint16_t root = ast.bindings[index].root;
    return spec::detail::holds_bit_budget<Rules>(ast, root, *Rules::find_element(ast.elements[root].kind.view()), ctx);
}

/// The largest log2 spp at which binding `index` holds its budget, given that it holds at `own`
/// (the spec's spp): the budget only grows with spp, so a bisection, five evaluations at most
/// (each walks the binding's providers; one per spp would multiply the constant evaluation).
template <class Rules>
constexpr unsigned largest_log2_spp(const spec::spec_ast& ast, std::size_t index, unsigned own) noexcept {
    unsigned holds = own, breaks = static_cast<unsigned>(std::countr_zero(spec::max_spp)) + 1;
    while (breaks - holds > 1) {
        const unsigned m = (holds + breaks) / 2;
        (holds_budget<Rules>(ast, index, m) ? holds : breaks) = m;
    }
    return holds;
}

/// Element node `index` of a checked spec, its parameters resolved and its providers linked.
template <class Rules>
constexpr plan_node compile_node(const spec::spec_ast& ast, std::uint16_t index) noexcept {
    const spec::element& e = ast.elements[index];
    const spec::element_info& info = *Rules::find_element(e.kind.view());
    plan_node node;
    node.kind = e.kind;
    node.catalogue_index = catalogue_rules::index(e.kind.view());
    for (std::size_t i = 0; i < info.param_count; ++i) {
        const spec::parameter_info& p = info.params[i];
        node.params[i] = p.type == spec::value_type::choice
                             ? catalogue_rules::index(spec::detail::choice_parameter(ast, index, p))
                             : spec::detail::integer_parameter(ast, index, p);
    }
    for (std::uint16_t child = static_cast<std::uint16_t>(index + 1); child < ast.element_count; ++child)
        if (ast.elements[child].parent == index)
            node.providers[static_cast<std::size_t>(*spec::find_role(ast.elements[child].role.view()))] = child;
    return node;
}

} // namespace detail

/// The plan of a spec that passed spec::check<Rules> (a precondition: an unchecked spec is the
/// samplers' to refuse, as dynamic_spec and checked_ast do). Element nodes keep their indices.
template <class Rules>
constexpr sampler_plan compile(const spec::spec_ast& ast) noexcept {
    sampler_plan plan;
    plan.sampler = ast.sampler;
    plan.settings = settings_of(ast);
    for (std::size_t i = 0; i < ast.binding_count; ++i) {
        const spec::binding& b = ast.bindings[i];
        plan_binding& out = plan.bindings[i];
        const bool pair = spec::detail::is_pair_target(b.target);
        out.facts = {binding_digest(ast, b), element_dimension(b, 0), dimension_step(b), element_count(b), pair};
        out.named = b.named;
        out.array =
            b.named && (b.target == spec::target_kind::dims_range || b.target == spec::target_kind::pairs_range);
        out.subspace = b.subspace;
        out.root = b.root;
        out.at = b.at;
        out.max_log2_spp =
            detail::largest_log2_spp<Rules>(ast, i, static_cast<unsigned>(std::countr_zero(plan.settings.spp)));
        const std::uint64_t last = out.facts.dimension(out.facts.count - 1) + (pair ? 1 : 0);
        plan.dimensions_read = last + 1 > plan.dimensions_read ? last + 1 : plan.dimensions_read;
    }
    for (std::uint16_t i = 0; i < ast.element_count; ++i) plan.nodes[i] = detail::compile_node<Rules>(ast, i);
    plan.binding_count = ast.binding_count;
    plan.node_count = ast.element_count;
    return plan;
}

} // namespace nile
