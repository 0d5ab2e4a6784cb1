// From a plan's element node (plan.hpp) to the element object, for every catalogue element alike:
// the node's catalogue index picks the type (element/catalogue.hpp), nested providers become its template
// arguments (StART where the spec names none), an element-valued parameter (disc's and triangle's
// `base`) another one, the integer parameters its constructor arguments. build_element is that
// rule, once; a node says how it reads the plan: at compile time for the typed sampler (here) or
// at run time for the dynamic one (dynamic_elements.hpp).
//
// The typed node runs in constant evaluation: the typed sampler's plan is a constexpr value, so
// each binding's element type and value fall out of it, and a `get` builds its element in place
// (elements are empty or a few words); no tuple of elements is ever formed. A user's element is
// found among the sampler's bind types by its name, in a Boost.Hana search. The Fig. 1 sampler's
// compile time is in docs/BENCHMARKS.md.
#pragma once

#include "nile/element/catalogue.hpp"
#include "nile/sampler/plan.hpp"
#include "nile/spec/registry.hpp"

#include <boost/hana/find_if.hpp>
#include <boost/hana/optional.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>

#include <array>
#include <bit>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <utility>

namespace nile::detail {

template <class>
inline constexpr bool unsupported_element = false;

/// The provider of every role a spec leaves open (DESIGN §4's table): StART.
using element::default_provider;

/// The roles element E accepts, in role order: the order of its providers as template arguments.
template <class E>
inline constexpr auto roles_of = [] {
    std::array<spec::role, static_cast<std::size_t>(std::popcount(unsigned{E::spec_entry.role_mask}))> roles{};
    std::size_t k = 0;
    for (unsigned r = 0; r < std::size(spec::role_names); ++r)
        if (E::spec_entry.accepts(static_cast<spec::role>(r))) roles[k++] = static_cast<spec::role>(r);
    return roles;
}();

/// The indices of E's parameters that are (choice) or are not (integer) element-valued: an
/// element's choice parameters name catalogue elements.
template <class E, bool Choice>
inline constexpr auto parameters_of = [] {
    constexpr std::size_t count = [] {
        std::size_t n = 0;
        for (std::size_t i = 0; i != E::spec_entry.param_count; ++i) // != : nvcc warns of i < 0
            n += (E::spec_entry.params[i].type == spec::value_type::choice) == Choice;
        return n;
    }();
    std::array<std::size_t, count> indices{};
    std::size_t k = 0;
    for (std::size_t i = 0; i != E::spec_entry.param_count; ++i)
        if ((E::spec_entry.params[i].type == spec::value_type::choice) == Choice) indices[k++] = i;
    return indices;
}();

/// A spec integer on its way into an element's constructor, which takes its own integer type: the
/// spec checks have held the value to the parameter's range.
struct integer_argument {
    std::uint64_t value;
    template <std::integral T>
    constexpr operator T() const noexcept {
        return static_cast<T>(value);
    }
};

/// E with these providers and chosen elements as its template arguments (E itself without any).
template <class E, class... Arguments>
struct rebind {
    using type = typename E::template with_providers<Arguments...>;
};
template <class E>
struct rebind<E> {
    using type = E;
};

template <class E, std::size_t K, class Node, class F, class... Chosen>
constexpr decltype(auto) choose_elements(const Node& node, F& f, Chosen... chosen) {
    if constexpr (K == parameters_of<E, true>.size())
        return f(chosen...);
    else
        return node.template element<E, parameters_of<E, true>[K]>(
            [&](auto next) -> decltype(auto) { return choose_elements<E, K + 1>(node, f, chosen..., next); });
}

/// Catalogue element E as spec node `node` configures it, passed to f. The node supplies
///  - `node.template integer<E, I>()`: integer parameter I's value;
///  - `node.template providers<E>(k)`: k(providers...), the providers of roles_of<E>;
///  - `node.template element<E, I>(k)`: k(element), the element that choice parameter I names,
///    with its default providers;
///  - `provider_type<P>`: how a provider of type P is held.
/// The element is E::with_providers<providers..., chosen elements...> constructed from (integer
/// parameters..., providers..., chosen elements...): element.hpp's convention for catalogue elements.
template <class E, class Node, class F>
constexpr decltype(auto) build_element(const Node& node, F&& f) {
    return node.template providers<E>([&](auto... providers) -> decltype(auto) {
        auto construct = [&](auto... chosen) -> decltype(auto) {
            using T = typename rebind<E, typename Node::template provider_type<decltype(providers)>...,
                                      decltype(chosen)...>::type;
            return [&]<std::size_t... I>(std::index_sequence<I...>)->decltype(auto) {
                return f(T{integer_argument{node.template integer<E, parameters_of<E, false>[I]>()}..., providers...,
                           chosen...});
            }
            (std::make_index_sequence<parameters_of<E, false>.size()>{});
        };
        return choose_elements<E, 0>(node, construct);
    });
}

template <const sampler_plan& Plan, std::uint16_t Node, class... Binds>
constexpr auto make_element();

/// A plan node read at compile time: everything it yields is a constant.
template <const sampler_plan& Plan, std::uint16_t Node, class... Binds>
struct typed_node {
    /// Providers are const members: the same values, and g++ 12 compiles the Fig. 1 composite to
    /// 24 fewer instructions per sample with them (2,078 against 2,102, docs/BENCHMARKS.md).
    template <class P>
    using provider_type = const P;

    template <class E, std::size_t I>
    static constexpr std::uint64_t integer() noexcept {
        return Plan.nodes[Node].params[I];
    }

    template <class E, class K>
    static constexpr decltype(auto) providers(K&& k) {
        return [&]<std::size_t... R>(std::index_sequence<R...>)->decltype(auto) {
            return k(provider<roles_of<E>[R]>()...);
        }
        (std::make_index_sequence<roles_of<E>.size()>{});
    }

    template <class E, std::size_t I, class K>
    static constexpr decltype(auto) element(K&& k) {
        return k(typename element_at<Plan.nodes[Node].params[I], catalogue>::type{});
    }

private:
    template <spec::role Role>
    static constexpr auto provider() {
        constexpr std::uint16_t child = Plan.nodes[Node].providers[static_cast<std::size_t>(Role)];
        if constexpr (child == plan_node::none)
            return default_provider{};
        else
            return make_element<Plan, child, Binds...>();
    }
};

/// The bind named like node `Node`: hana::just(hana::type_c<bind>), or hana::nothing when the
/// node names a catalogue element.
template <const sampler_plan& Plan, std::uint16_t Node, class... Binds>
constexpr auto find_bind() {
    return boost::hana::find_if(boost::hana::tuple_t<Binds...>, [](auto bind) {
        return boost::hana::bool_c<decltype(bind)::type::info.name == Plan.nodes[Node].kind.view()>;
    });
}

/// The element of plan node `Node`: a user's bound element, or the catalogue's, built in constant
/// evaluation so that a get reads no parameter at run time (reading them by name once cost the
/// Fig. 1 composite about 20 %).
template <const sampler_plan& Plan, std::uint16_t Node, class... Binds>
constexpr auto make_element() {
    constexpr auto bound = find_bind<Plan, Node, Binds...>();
    constexpr std::size_t listed = Plan.nodes[Node].catalogue_index;
    if constexpr (boost::hana::is_just(bound)) {
        return typename std::remove_reference_t<decltype(bound.value())>::type::element_type{};
    } else if constexpr (listed < catalogue::size) {
        using E = typename element_at<listed, catalogue>::type;
        constexpr auto element = build_element<E>(typed_node<Plan, Node, Binds...>{}, [](auto e) { return e; });
        return element;
    } else {
        static_assert(unsupported_element<std::integral_constant<std::uint16_t, Node>>,
                      "nile: this element has no C++ implementation");
    }
}

} // namespace nile::detail
