// From a spec's element node to the element object: the catalogue name picks the type, nested
// providers become its template arguments (StART where the spec names none), parameters its
// constructor arguments. The typed sampler's element bank; dynamic_elements.hpp mirrors it at run
// time, and the typed/dynamic equality tests hold the two together.
//
// The type-level part, finding a user's element among the sampler's bind types, is a Boost.Hana
// search over the type list of the binds. The catalogue needs none: the checked spec is a
// constexpr value, so each binding's element type falls out of `if constexpr` on that value and a
// `get` builds its element in place (elements are empty or a few words); no tuple of elements is
// ever formed. The Fig. 1 sampler's compile time is in docs/BENCHMARKS.md.
#pragma once

#include "nile/element/bn.hpp"
#include "nile/element/cmj.hpp"
#include "nile/element/disc.hpp"
#include "nile/element/jg.hpp"
#include "nile/element/o2.hpp"
#include "nile/element/raw.hpp"
#include "nile/element/sobol2.hpp"
#include "nile/element/start.hpp"
#include "nile/element/start1.hpp"
#include "nile/element/triangle.hpp"
#include "nile/element/whitenet.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/registry.hpp"

#include <boost/hana/find_if.hpp>
#include <boost/hana/optional.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>

#include <cstdint>
#include <string_view>
#include <type_traits>

namespace nile::detail {

template <class>
inline constexpr bool unsupported_element = false;

/// The provider of every role a spec leaves open (DESIGN §4's table): StART.
using default_provider = element::start;

/// The provider of `parent` for `role`, or ast.element_count when the spec names none.
constexpr std::uint16_t provider_node(const spec::spec_ast& ast, std::uint16_t parent, spec::role role) noexcept {
    const std::string_view name = spec::role_names[static_cast<int>(role)];
    for (std::uint16_t i = static_cast<std::uint16_t>(parent + 1); i < ast.element_count; ++i)
        if (ast.elements[i].parent == parent && ast.elements[i].role.view() == name) return i;
    return ast.element_count;
}

template <const spec::spec_ast& Ast, std::uint16_t Node, class... Binds>
constexpr auto make_element();

template <const spec::spec_ast& Ast, std::uint16_t Node, spec::role Role, class... Binds>
constexpr auto make_provider() {
    constexpr std::uint16_t child = provider_node(Ast, Node, Role);
    if constexpr (child == Ast.element_count)
        return default_provider{};
    else
        return make_element<Ast, child, Binds...>();
}

/// The bind named like element `Node`: hana::just(hana::type_c<bind>), or hana::nothing when the
/// node names a catalogue element.
template <const spec::spec_ast& Ast, std::uint16_t Node, class... Binds>
constexpr auto find_bind() {
    return boost::hana::find_if(boost::hana::tuple_t<Binds...>, [](auto bind) {
        return boost::hana::bool_c<decltype(bind)::type::info.name == Ast.elements[Node].kind.view()>;
    });
}

/// The square element a disc or triangle maps: its `base` parameter, with default providers.
template <const spec::spec_ast& Ast, std::uint16_t Node>
constexpr auto make_square_base() {
    if constexpr (spec::detail::choice_parameter(Ast, Node, "base") == "cmj")
        return element::cmj<>{};
    else
        return element::start{};
}

// Parameters go through constexpr locals: a get builds its element in place, so a lookup by name
// left to run time would run in every get (it once cost the Fig. 1 composite about 20 %).
template <const spec::spec_ast& Ast, std::uint16_t Node, class... Binds>
constexpr auto make_element() {
    using spec::role;
    using spec::detail::integer_parameter;
    constexpr std::string_view kind = Ast.elements[Node].kind.view();
    constexpr auto bound = find_bind<Ast, Node, Binds...>();
    if constexpr (boost::hana::is_just(bound)) {
        return typename std::remove_reference_t<decltype(bound.value())>::type::element_type{};
    } else if constexpr (kind == "raw") {
        return element::raw{};
    } else if constexpr (kind == "start1") {
        return element::start1{};
    } else if constexpr (kind == "start") {
        return element::start{};
    } else if constexpr (kind == "jg") {
        // Template arguments spelled out: clang 14 has no class template argument deduction for
        // aggregates.
        constexpr auto order = make_provider<Ast, Node, role::order, Binds...>();
        constexpr auto jitter = make_provider<Ast, Node, role::jitter, Binds...>();
        return element::jg<decltype(order), decltype(jitter)>{order, jitter};
    } else if constexpr (kind == "cmj") {
        constexpr auto order = make_provider<Ast, Node, role::order, Binds...>();
        constexpr auto sequence = make_provider<Ast, Node, role::sequence, Binds...>();
        constexpr auto jitter = make_provider<Ast, Node, role::jitter, Binds...>();
        return element::cmj<decltype(order), decltype(sequence), decltype(jitter)>{order, sequence, jitter};
    } else if constexpr (kind == "bn") {
        constexpr auto jitter = make_provider<Ast, Node, role::jitter, Binds...>();
        constexpr auto resolution = static_cast<std::uint32_t>(integer_parameter(Ast, Node, "resolution"));
        return element::bn<decltype(jitter)>{resolution, jitter};
    } else if constexpr (kind == "whitenet") {
        constexpr auto jitter = make_provider<Ast, Node, role::jitter, Binds...>();
        constexpr auto points = static_cast<std::uint32_t>(integer_parameter(Ast, Node, "points"));
        constexpr std::uint64_t seed = integer_parameter(Ast, Node, "seed");
        return element::whitenet<decltype(jitter)>{points, seed, jitter};
    } else if constexpr (kind == "triangle" || kind == "disc") {
        constexpr auto base = make_square_base<Ast, Node>();
        if constexpr (kind == "triangle")
            return element::triangle<std::remove_const_t<decltype(base)>>{{}, base};
        else
            return element::disc<std::remove_const_t<decltype(base)>>{{}, base};
    } else if constexpr (kind == "o2") {
        constexpr std::uint64_t seed = integer_parameter(Ast, Node, "seed");
        return element::o2{seed};
    } else if constexpr (kind == "sobol2") {
        return element::sobol2{};
    } else {
        static_assert(unsupported_element<std::integral_constant<std::uint16_t, Node>>,
                      "nile: this element has no C++ implementation");
    }
}

} // namespace nile::detail
