// The dynamic sampler's element bank: from an AST element node chosen at run time to a call with
// the concrete element object, built exactly as the typed sampler's element_factory builds it.
#pragma once

#include "nile/element/start.hpp"
#include "nile/element/value.hpp"
#include "nile/spec/ast.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>

namespace nile {

/// A subspace value whose arity is known only at run time.
using any_value = std::variant<value1, value2, value3>;

/// Calls f with the element object of node `node`.
template <class F>
any_value visit_dynamic_element(const spec::spec_ast& ast, std::uint16_t node, F&& f) {
    const std::string_view kind = ast.elements[node].kind.view();
    if (kind == "start") return f(element::start{});
    throw std::invalid_argument("nile: element '" + std::string{kind} + "' has no implementation in this build");
}

} // namespace nile
