// nile::bind<"name", Element>: a user's own element under a spec name (DESIGN §7). The spec checks
// learn the name from the element type itself (its binding kind, digit base, whether it may be a
// provider), and the typed sampler builds the type where the spec names it.
#pragma once

#include "nile/element/element.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/fixed_string.hpp"
#include "nile/spec/registry.hpp"

#include <concepts>
#include <string_view>
#include <type_traits>

namespace nile {

template <spec::fixed_string Name, class Element>
struct bind {
    static_assert(std::is_default_constructible_v<Element>,
                  "nile::bind: the element must be default-constructible (elements are small values)");
    static_assert(dim_element<Element> || pair_element<Element>,
                  "nile::bind: the type is not an element: give it digit_base, order and sample(V, context) "
                  "(or sample(V0, V1, context) for a pair element); see nile/element/element.hpp");

    using element_type = Element;
    static constexpr spec::fixed_string name = Name;

    static constexpr spec::element_info info = [] {
        spec::element_info e;
        e.name = name.view();
        e.binding = dim_element<Element> && pair_element<Element> ? spec::binds::both
                    : pair_element<Element>                       ? spec::binds::pair
                                                                   : spec::binds::dim;
        e.base = static_cast<std::uint8_t>(Element::digit_base);
        e.digits = Element::digit_base == 4 ? 16 : 32;
        e.static_order = Element::order != order_proof::violated && digit_map<Element>;
        if constexpr (dim_element<Element>)
            e.square = std::is_same_v<decltype(std::declval<const Element&>().sample(0u, element_context{})), fixed2>;
        return e;
    }();
};

namespace detail {

template <class T>
inline constexpr bool is_bind = false;
template <spec::fixed_string Name, class Element>
inline constexpr bool is_bind<bind<Name, Element>> = true;

/// The spec rules of a typed sampler: the catalogue plus its bound user elements. Static order is
/// checked on the element types themselves (so the error names the type), not by this hook.
template <class... Binds>
struct sampler_rules : spec::static_order_unchecked {
    static_assert((is_bind<Binds> && ...), "nile::sampler<spec, ...>: extra arguments must be nile::bind<\"name\", Element>");

    static constexpr const spec::element_info* find_element([[maybe_unused]] std::string_view n) noexcept {
        const spec::element_info* found = nullptr;
        (void)((n == Binds::info.name && (found = &Binds::info, true)) || ...);
        return found;
    }
};

} // namespace detail

} // namespace nile
