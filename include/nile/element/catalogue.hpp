// The element catalogue of DESIGN §4: one list of the element types the spec language knows, in
// the order docs/REFERENCE.md lists them. Everything else that needs the catalogue folds over this
// list: the table the spec checks read and their static-interval-order hook (catalogue_rules), the
// typed and the dynamic element factories (sampler/element_factory.hpp, dynamic_elements.hpp) and
// the evaluation's NILE configurations. Adding an element is its header and its line here.
#pragma once

#include "nile/element/bn.hpp"
#include "nile/element/cmj.hpp"
#include "nile/element/disc.hpp"
#include "nile/element/element.hpp"
#include "nile/element/jg.hpp"
#include "nile/element/o2.hpp"
#include "nile/element/raw.hpp"
#include "nile/element/sobol2.hpp"
#include "nile/element/start.hpp"
#include "nile/element/start1.hpp"
#include "nile/element/static_order.hpp"
#include "nile/element/triangle.hpp"
#include "nile/element/whitenet.hpp"
#include "nile/spec/check.hpp"

#include <array>
#include <cstddef>
#include <string_view>
#include <type_traits>

namespace nile {

template <class... Elements>
struct element_list {
    static constexpr std::size_t size = sizeof...(Elements);
};

/// Every catalogue element, each with its default providers and parameters.
using catalogue =
    element_list<element::raw, element::start1, element::start, element::jg<>, element::cmj<>, element::bn<>,
                 element::whitenet<>, element::triangle<>, element::disc<>, element::o2, element::sobol2>;

/// Element I of a list.
template <std::size_t I, class List>
struct element_at;
template <std::size_t I, class First, class... Rest>
struct element_at<I, element_list<First, Rest...>> : element_at<I - 1, element_list<Rest...>> {};
template <class First, class... Rest>
struct element_at<0, element_list<First, Rest...>> {
    using type = First;
};

/// What the checks know of an element type: its declaration and what the type itself shows (how it
/// binds, its digit base, whether it may be a provider, whether it samples the unit square).
/// nile::bind describes a user's element the same way, with a declaration of its name alone.
template <class Element>
constexpr spec::element_info element_info_of(const spec::element_declaration& declared) noexcept {
    spec::element_info e;
    static_cast<spec::element_declaration&>(e) = declared;
    e.binding = dim_element<Element> && pair_element<Element> ? spec::binds::both
                : pair_element<Element>                       ? spec::binds::pair
                                                              : spec::binds::dim;
    e.base = static_cast<std::uint8_t>(Element::digit_base);
    e.digits = Element::digit_base == 4 ? 16 : 32;
    e.static_order = Element::order != order_proof::violated && digit_map<Element>;
    if constexpr (dim_element<Element>)
        e.square = std::is_same_v<decltype(std::declval<const Element&>().sample(0u, element_context{})), fixed2>;
    return e;
}

/// The spec rules (spec/check.hpp) of a list of elements: their table, as the spec checks see it,
/// and their static interval order (static_order.hpp), so the constexpr parser, the X3 parser and
/// `nile check` reject a violating element at its name token. A class template, so that a
/// translation unit that only looks names up (the typed sampler) does not evaluate the
/// static-order walks.
template <class List>
struct element_rules;

template <class... Elements>
struct element_rules<element_list<Elements...>> {
    static constexpr std::array<spec::element_info, sizeof...(Elements)> elements{
        element_info_of<Elements>(Elements::spec_entry)...};

    /// The position of the element called `name` in the list, or the list's size.
    static constexpr std::size_t index(std::string_view name) noexcept {
        std::size_t i = 0;
        while (i < elements.size() && elements[i].name != name) ++i;
        return i;
    }

    static constexpr const spec::element_info* find_element(std::string_view name) noexcept {
        const std::size_t i = index(name);
        return i < elements.size() ? &elements[i] : nullptr;
    }

    /// The first base-`digit_base` level at which each element (with its default providers:
    /// providers are by construction, so they do not change the verdict) breaks static interval
    /// order, or 0. A member, so the walks are evaluated once, not within each spec's check
    /// (whose constant evaluation they would crowd past clang's step limit).
    static constexpr std::array<int, sizeof...(Elements)> first_violations{first_order_violation<Elements>()...};

    /// first_violations of the element called `name` (0 for a name not in the list).
    static constexpr int first_violation(std::string_view name) noexcept {
        const std::size_t i = index(name);
        return i < elements.size() ? first_violations[i] : 0;
    }

    /// The binding's element and its providers (stored after it in pre-order, up to the next
    /// binding's element): the first of them that breaks static order, at its name token.
    static constexpr spec::error check(const spec::spec_ast& ast, std::size_t binding,
                                       const spec::check_context&) noexcept {
        const std::size_t root = ast.bindings[binding].root;
        const auto in_binding = [&](std::size_t i) { return i == root || ast.elements[i].parent != spec::no_parent; };
        for (std::size_t i = root; i < ast.element_count && in_binding(i); ++i)
            if (first_violation(ast.elements[i].kind.view()) != 0)
                return {spec::errc::static_order_violation, ast.elements[i].at};
        return {};
    }
};

/// The catalogue's rules; catalogue_rules::elements is the catalogue as the spec checks see it.
using catalogue_rules = element_rules<catalogue>;

} // namespace nile
