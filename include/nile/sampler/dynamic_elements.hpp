// The dynamic sampler's element bank: from an AST element node chosen at run time to the concrete
// element object, with run-time providers (dynamic_provider) where the typed sampler has provider
// types, and the same defaults and parameters as the typed element_factory.
#pragma once

#include "nile/element/start.hpp"
#include "nile/sampler/dynamic_provider.hpp"
#include "nile/sampler/element_factory.hpp"
#include "nile/spec/ast.hpp"

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace nile {

template <class F>
auto visit_dynamic_element(const spec::spec_ast& ast, std::uint16_t node, F&& f)
    -> std::invoke_result_t<F, element::start>;

/// The provider of `parent` for `role`: the one the spec nests there, or the default.
inline dynamic_provider dynamic_provider_for(const spec::spec_ast& ast, std::uint16_t parent, spec::role role) {
    const std::uint16_t node = detail::provider_node(ast, parent, role);
    if (node == ast.element_count) return dynamic_provider::of(detail::default_provider{});
    return visit_dynamic_element(ast, node, [](const auto& provider) -> dynamic_provider {
        if constexpr (square_provider<std::decay_t<decltype(provider)>>)
            return dynamic_provider::of(provider);
        else
            throw std::invalid_argument("nile: a provider must be a digit map with samples in the unit square");
    });
}

/// Calls f with the element object of node `node`.
template <class F>
auto visit_dynamic_element(const spec::spec_ast& ast, std::uint16_t node, F&& f)
    -> std::invoke_result_t<F, element::start> {
    const std::string_view kind = ast.elements[node].kind.view();
    using spec::role;
    const auto provider = [&](role r) { return dynamic_provider_for(ast, node, r); };
    // Where every provider is StART (named or by default), the element gets the concrete type the
    // typed sampler builds, rather than calls through dynamic_provider: the same values, without
    // an indirect call per provider and sample.
    const auto all_start = [&](std::initializer_list<role> roles) {
        for (const role r : roles) {
            const std::uint16_t p = detail::provider_node(ast, node, r);
            if (p != ast.element_count && ast.elements[p].kind.view() != "start") return false;
        }
        return true;
    };
    const auto parameter = [&](std::string_view key) { return spec::detail::integer_parameter(ast, node, key); };
    if (kind == "raw") return f(element::raw{});
    if (kind == "start1") return f(element::start1{});
    if (kind == "start") return f(element::start{});
    if (kind == "jg") {
        if (all_start({role::order, role::jitter})) return f(element::jg<>{});
        return f(element::jg<dynamic_provider, dynamic_provider>{provider(role::order), provider(role::jitter)});
    }
    if (kind == "cmj") {
        if (all_start({role::order, role::sequence, role::jitter})) return f(element::cmj<>{});
        return f(element::cmj<dynamic_provider, dynamic_provider, dynamic_provider>{
            provider(role::order), provider(role::sequence), provider(role::jitter)});
    }
    if (kind == "bn") {
        const auto resolution = static_cast<std::uint32_t>(parameter("resolution"));
        if (all_start({role::jitter})) return f(element::bn<>{resolution});
        return f(element::bn<dynamic_provider>{resolution, provider(role::jitter)});
    }
    if (kind == "whitenet") {
        const auto points = static_cast<std::uint32_t>(parameter("points"));
        if (all_start({role::jitter})) return f(element::whitenet<>{points, parameter("seed")});
        return f(element::whitenet<dynamic_provider>{points, parameter("seed"), provider(role::jitter)});
    }
    if (kind == "triangle" || kind == "disc") {
        const bool cmj_base = spec::detail::choice_parameter(ast, node, "base") == "cmj";
        if (kind == "triangle") return cmj_base ? f(element::triangle<element::cmj<>>{}) : f(element::triangle<>{});
        return cmj_base ? f(element::disc<element::cmj<>>{}) : f(element::disc<element::start>{});
    }
    if (kind == "o2") return f(element::o2{parameter("seed")});
    if (kind == "sobol2") return f(element::sobol2{});
    throw std::invalid_argument("nile: element '" + std::string{kind} + "' has no implementation in this build");
}

} // namespace nile
