// The dynamic sampler's element bank: from a plan's element node chosen at run time to the concrete
// element object, built by the same rule as the typed sampler's (element_factory.hpp's
// build_element) through a node that reads the plan at run time, with run-time providers
// (dynamic_provider) where the typed sampler has provider types.
#pragma once

#include "nile/element/catalogue.hpp"
#include "nile/sampler/dynamic_provider.hpp"
#include "nile/sampler/element_factory.hpp"
#include "nile/sampler/plan.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace nile {

template <class F>
auto visit_dynamic_element(const sampler_plan& plan, std::uint16_t node, F&& f)
    -> std::invoke_result_t<F, detail::default_provider>;

namespace detail {

template <class... A, class... B>
constexpr element_list<A..., B...> operator+(element_list<A...>, element_list<B...>) noexcept {
    return {};
}

/// The catalogue elements that choice parameter I of E may name.
template <class E, std::size_t I, class... Elements>
constexpr auto choices_of(element_list<Elements...>) noexcept {
    constexpr auto is_choice = [](std::string_view name) {
        for (const std::string_view c : E::spec_entry.params[I].choices)
            if (c == name) return true;
        return false;
    };
    return (element_list<>{} + ... +
            std::conditional_t<is_choice(Elements::spec_entry.name), element_list<Elements>, element_list<>>{});
}

/// E's index in the catalogue, a constant.
template <class E>
inline constexpr std::size_t listed_index = catalogue_rules::index(E::spec_entry.name);

/// k(E{}) for the element E of the list that is catalogue element `index`.
template <class R, class K>
R call_with_listed(std::size_t, std::string_view name, K&, element_list<>) {
    throw std::invalid_argument("nile: element '" + std::string{name} + "' has no implementation in this build");
}
template <class R, class K, class First, class... Rest>
R call_with_listed(std::size_t index, std::string_view name, K& k, element_list<First, Rest...>) {
    if (index == listed_index<First>) return k(First{});
    return call_with_listed<R>(index, name, k, element_list<Rest...>{});
}

template <class First, class...>
struct first_of {
    using type = First;
};

/// A plan node read at run time.
struct dynamic_node {
    const sampler_plan& plan;
    std::uint16_t node;

    template <class P>
    using provider_type = P;

    template <class E, std::size_t I>
    std::uint64_t integer() const noexcept {
        return plan.nodes[node].params[I];
    }

    /// Where every provider is StART (named or by default), the element gets the concrete type the
    /// typed sampler builds rather than calls through dynamic_provider: the same values, without an
    /// indirect call per provider and sample.
    template <class E, class K>
    decltype(auto) providers(K&& k) const {
        constexpr auto roles = roles_of<E>;
        return [&]<std::size_t... R>(std::index_sequence<R...>)->decltype(auto) {
            if ((is_default(roles[R]) && ...)) return k((void(R), default_provider{})...);
            return k(dynamic_provider_of(roles[R])...);
        }
        (std::make_index_sequence<roles.size()>{});
    }

    template <class E, std::size_t I, class K>
    decltype(auto) element(K&& k) const {
        using choices = decltype(choices_of<E, I>(catalogue{}));
        return [&]<class... Choices>(element_list<Choices...>) -> decltype(auto) {
            using R = std::invoke_result_t<K&, typename first_of<Choices...>::type>;
            const auto chosen = static_cast<std::size_t>(plan.nodes[node].params[I]);
            const std::string_view name =
                chosen < catalogue_rules::elements.size() ? catalogue_rules::elements[chosen].name : "?";
            return call_with_listed<R>(chosen, name, k, choices{});
        }(choices{});
    }

private:
    std::uint16_t provider_node(spec::role r) const noexcept {
        return plan.nodes[node].providers[static_cast<std::size_t>(r)];
    }

    bool is_default(spec::role r) const noexcept {
        const std::uint16_t p = provider_node(r);
        return p == plan_node::none || plan.nodes[p].catalogue_index == listed_index<default_provider>;
    }

    /// The provider the spec nests for role r, or the default.
    dynamic_provider dynamic_provider_of(spec::role r) const {
        const std::uint16_t p = provider_node(r);
        if (p == plan_node::none) return dynamic_provider::of(default_provider{});
        return visit_dynamic_element(plan, p, [](const auto& provider) -> dynamic_provider {
            if constexpr (square_provider<std::decay_t<decltype(provider)>>)
                return dynamic_provider::of(provider);
            else
                throw std::invalid_argument("nile: a provider must be a digit map with samples in the unit square");
        });
    }
};

} // namespace detail

/// Calls f with the element object of plan node `node`.
template <class F>
auto visit_dynamic_element(const sampler_plan& plan, std::uint16_t node, F&& f)
    -> std::invoke_result_t<F, detail::default_provider> {
    using R = std::invoke_result_t<F, detail::default_provider>;
    static_assert(!std::is_reference_v<R>, "nile: the visitor must return a value: the element it sees is a temporary");
    const detail::dynamic_node reader{plan, node};
    auto build = [&](auto type) -> R { return detail::build_element<decltype(type)>(reader, f); };
    return detail::call_with_listed<R>(plan.nodes[node].catalogue_index, plan.nodes[node].kind.view(), build,
                                       catalogue{});
}

} // namespace nile
