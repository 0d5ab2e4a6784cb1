// A square element's samples carried onto another domain by a fixed map: how disc and triangle
// get their base (DESIGN §4's `base`, start or cmj). The map sends each square slice onto a slice
// of the domain of the same area, so whatever the base guarantees per pixel and block (StART's
// stratified squares, CMJ's (0,m,2)-net and N-rooks) holds for the images of the square's boxes,
// and static interval order carries over from the base. The base keeps its own providers and
// seeds: a mapped element at dimension d is the map of the base element at d, bit for bit.
#pragma once

#include "nile/element/element.hpp"
#include "nile/element/start.hpp"

#include <cstdint>

namespace nile::element {

namespace detail {
/// The base's per-pixel part, when it has one (pixel_sharing): the mapped element shares it too.
template <class Base>
struct shared_part_of {};
template <pixel_sharing Base>
struct shared_part_of<Base> {
    using shared_part = typename Base::shared_part;
};
} // namespace detail

/// A mapped element's entry in the spec language, declared by each map's header (triangle.hpp,
/// disc.hpp): its name, its `base` parameter (base_parameter) and the design rule of_base.
template <auto Map>
inline constexpr spec::element_declaration mapped_entry{};

/// The `base` parameter of a mapped element: which square element it maps, with that element's
/// default providers; `fallback` is the index of the default among the choices.
constexpr spec::parameter_info base_parameter(std::uint64_t fallback) noexcept {
    return {"base", spec::value_type::choice, 0, 0, fallback, false, {default_provider::spec_entry.name, "cmj"}};
}

template <class Base, auto Map>
struct square_map : detail::shared_part_of<Base> {
    static constexpr int digit_base = 4;
    static constexpr order_proof order = order_proof::by_construction;
    static constexpr spec::element_declaration spec_entry = mapped_entry<Map>;
    template <class B>
    using with_providers = square_map<B, Map>;

    [[no_unique_address]] Base base{};

    constexpr square_map() = default;
    constexpr explicit square_map(Base b) noexcept : base{b} {}

    constexpr auto sample(std::uint32_t v, const element_context& c) const noexcept { return Map(base.sample(v, c)); }

    constexpr auto shared(std::uint32_t v, const element_context& c) const noexcept requires pixel_sharing<Base> {
        return base.shared(v, c);
    }

    template <class Part>
    requires pixel_sharing<Base>
    constexpr auto sample(std::uint32_t v, const element_context& c, const Part& part) const noexcept {
        return Map(base.sample(v, c, part));
    }
};

} // namespace nile::element
