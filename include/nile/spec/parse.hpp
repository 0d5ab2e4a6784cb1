// The constexpr front end: parse a spec (syntax, then the semantic checks) from a string at compile
// time or run time. `parse<"...">()` returns the AST with the first error in `err`, so a test can
// assert on a bad spec and still compile; diagnose.hpp turns an error into a static assertion.
#pragma once

#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/fixed_string.hpp"
#include "nile/spec/parser.hpp"

#include <string_view>

namespace nile::spec {

/// The AST of `text`, or the first syntax, capacity or semantic error in `err` (in that order).
/// Rules name the elements (check.hpp; the catalogue's are element/catalogue.hpp's catalogue_rules).
template <class Rules>
[[nodiscard]] constexpr spec_ast parse(std::string_view text) noexcept {
    spec_ast ast = parse_syntax(text);
    if (ast.ok()) ast.err = check<Rules>(ast);
    return ast;
}

/// The same at compile time, for a spec written as a C++ string literal; line 1, column 1 is the
/// literal's first character.
template <fixed_string Text, class Rules>
[[nodiscard]] consteval spec_ast parse() noexcept {
    return parse<Rules>(Text.view());
}

} // namespace nile::spec
