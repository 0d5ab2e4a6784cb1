// From a spec's element node to the element object: the catalogue name picks the type, nested
// providers become its template arguments (their defaults where the spec names none), parameters
// its constructor arguments. Compile time only: the typed sampler's element bank.
#pragma once

#include "nile/element/start.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/diagnose.hpp"

#include <cstdint>
#include <string_view>

namespace nile::detail {

template <class>
inline constexpr bool unsupported_element = false;

/// The provider of every role a spec leaves open (DESIGN §4's table): StART.
using default_provider = element::start;

/// The provider of `parent` for `role`, or ast.element_count when the spec names none.
constexpr std::uint16_t provider_node(const spec::spec_ast& ast, std::uint16_t parent, std::string_view role) noexcept {
    for (std::uint16_t i = static_cast<std::uint16_t>(parent + 1); i < ast.element_count; ++i)
        if (ast.elements[i].parent == parent && ast.elements[i].role.view() == role) return i;
    return ast.element_count;
}

template <const spec::spec_ast& Ast, std::uint16_t Node>
constexpr auto make_element() {
    constexpr std::string_view kind = Ast.elements[Node].kind.view();
    if constexpr (kind == "start") {
        return element::start{};
    } else {
        static_assert(unsupported_element<std::integral_constant<std::uint16_t, Node>>,
                      "nile: this element has no C++ implementation in this build");
    }
}

} // namespace nile::detail
