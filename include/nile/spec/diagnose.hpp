// Compile-time diagnostics: a bad C++ spec fails with one static assertion whose instantiation
// names the error and its line and column, `spec_error_at<errc::unknown_element, 3, 12>`
// (notes/dsl.md §1.4: separate template arguments print readably on g++ and clang).
#pragma once

#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/errors.hpp"
#include "nile/spec/fixed_string.hpp"
#include "nile/spec/parse.hpp"

#include <cstdint>

namespace nile::spec {

/// Instantiating it with an error code fails the one static assertion for that code.
template <errc Code, std::uint32_t Line, std::uint32_t Column>
struct spec_error_at {
#define NILE_SPEC_ERROR_ASSERT(code, text) static_assert(Code != errc::code, "NILE spec: " text);
    NILE_SPEC_ERRORS(NILE_SPEC_ERROR_ASSERT)
#undef NILE_SPEC_ERROR_ASSERT
    static constexpr bool reported = true;
};

/// A spec that must be valid: `checked_spec<"...">::ast` is its AST, and naming it with a bad
/// spec is a compile error at the user's line. The typed sampler builds on this; StaticOrder is
/// where the element layer plugs in the static-interval-order check.
template <fixed_string Text, class StaticOrder = static_order_unchecked>
struct checked_spec {
    static constexpr spec_ast ast = parse<StaticOrder>(Text.view());
    static_assert(spec_error_at<ast.err.code, ast.err.at.line, ast.err.at.column>::reported);
};

/// The AST of a valid spec (a compile error otherwise).
template <fixed_string Text, class StaticOrder = static_order_unchecked>
inline constexpr const spec_ast& checked_ast = checked_spec<Text, StaticOrder>::ast;

} // namespace nile::spec
