// nile::bind<"name", Element>: a user's own element under a spec name (DESIGN §7). The spec checks
// learn the name from the element type itself (its binding kind, digit base, whether it may be a
// provider), and the typed sampler builds the type where the spec names it.
#pragma once

#include "nile/element/catalogue.hpp"
#include "nile/element/element.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/fixed_string.hpp"
#include "nile/spec/lexical.hpp"
#include "nile/spec/registry.hpp"

#include <concepts>
#include <cstddef>
#include <string_view>
#include <type_traits>

namespace nile {

namespace detail {
/// What every bind derives from, by which the sampler tells a bind from another type: nvcc's front
/// end does not match bind<Name, Element> in a partial specialisation (its Name, a class-type
/// template argument, defeats it), so a bound sampler in device code failed to compile.
struct bind_base {};
} // namespace detail

template <spec::fixed_string Name, class Element>
struct bind : detail::bind_base {
    static_assert(spec::is_identifier(Name.view()),
                  "nile::bind: the name must be an identifier (letters, digits, _; not starting with a "
                  "digit), as a spec writes element names");
    static_assert(catalogue_rules::find_element(Name.view()) == nullptr,
                  "nile::bind: the name is a catalogue element's: choose another name for your element");
    static_assert(std::is_default_constructible_v<Element>,
                  "nile::bind: the element must be default-constructible (elements are small values)");
    static_assert(dim_element<Element> || pair_element<Element>,
                  "nile::bind: the type is not an element: give it digit_base, order and sample(V, context) "
                  "(or sample(V0, V1, context) for a pair element); see nile/element/element.hpp");
    static_assert(!dim_element<Element> || Element::digit_base == 2 || Element::digit_base == 4,
                  "nile::bind: digit_base must be 2 (a 1D element: sample gives fixed1 or value1) or 4 (a 2D "
                  "one: V's bits read in pairs)");

    static_assert(
        pixel_sharing<Element> || !requires { typename Element::shared_part; },
        "nile::bind: the element names a shared_part but not shared(V, context) -> shared_part and "
        "sample(V, context, part) (see pixel_sharing in nile/element/element.hpp)");
    static_assert(
        [] {
            if constexpr (pixel_sharing<Element>)
                return fits_pixel_word<typename Element::shared_part>;
            else
                return true;
        }(),
        "nile::bind: the element's shared_part must be trivially copyable and at most 8 bytes "
        "(a pixel handle keeps it in one 64-bit word)");

    using element_type = Element;
    static constexpr spec::fixed_string name = Name;

    static constexpr spec::element_info info = element_info_of<Element>(spec::element_declaration{.name = name.view()});
};

namespace detail {

template <class T>
inline constexpr bool is_bind = std::is_base_of_v<bind_base, T>;

/// Whether no two of the binds share a name (the first entry only keeps the array non-empty).
template <class... Binds>
constexpr bool distinct_bind_names() noexcept {
    if constexpr (!(is_bind<Binds> && ...)) {
        return true; // not all binds: sampler_rules says so
    } else {
        const std::string_view names[] = {std::string_view{}, Binds::info.name...};
        for (std::size_t i = 1; i < std::size(names); ++i)
            for (std::size_t k = 1; k < i; ++k)
                if (names[i] == names[k]) return false;
        return true;
    }
}

/// The spec rules of a typed sampler: the catalogue plus its bound user elements. Static order is
/// checked on the element types themselves (so the error names the type), not by this hook.
template <class... Binds>
struct sampler_rules : spec::static_order_unchecked {
    static_assert((is_bind<Binds> && ...),
                  "nile::sampler<spec, ...>: extra arguments must be nile::bind<\"name\", Element>");
    static_assert(distinct_bind_names<Binds...>(),
                  "nile::sampler<spec, ...>: two binds have the same name: give each user element its own");

    static constexpr const spec::element_info* find_element(std::string_view n) noexcept {
        const spec::element_info* found = nullptr;
        (void)((n == Binds::info.name && (found = &Binds::info, true)) || ...);
        return found != nullptr ? found : catalogue_rules::find_element(n);
    }
};

} // namespace detail

} // namespace nile
