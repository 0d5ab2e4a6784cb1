// Compile-time diagnostics: a bad C++ spec fails with one static assertion in a type named after
// the rule it breaks, whose arguments are the line and column: `unknown_element_at<3, 12>`,
// `expected_semicolon_after_binding_at<3, 12>`, `value_must_be_a_power_of_two_at<2, 7>`. So the
// first lines of g++'s diagnostic (the instantiation, then the assertion's message) and clang's
// (the message, then the instantiation) state the rule in words (notes/dsl.md §1.4: separate
// template arguments print readably on both).
#pragma once

#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/errors.hpp"
#include "nile/spec/fixed_string.hpp"
#include "nile/spec/parse.hpp"

#include <cstdint>

namespace nile::spec {

/// False at every position: the condition of the rule types' assertions, which depends on the
/// position so that it fails only where a rule type is instantiated (clang prints it, as
/// `at_line_and_column<3, 12>`, before the message).
template <std::uint32_t Line, std::uint32_t Column>
inline constexpr bool at_line_and_column = false;

// One type per error code and one per rule of errors.hpp; instantiating one fails its assertion.
#define NILE_SPEC_ERROR_TYPE(name, text)                                                           \
    template <std::uint32_t Line, std::uint32_t Column>                                            \
    struct name##_at {                                                                             \
        static_assert(at_line_and_column<Line, Column>, "NILE spec: " text);                       \
        static constexpr bool reported = true;                                                     \
    };
#define NILE_SPEC_RULE_TYPE(code, name, text) NILE_SPEC_ERROR_TYPE(name, text)
NILE_SPEC_ERRORS(NILE_SPEC_ERROR_TYPE)
NILE_SPEC_RULES(NILE_SPEC_RULE_TYPE)
#undef NILE_SPEC_RULE_TYPE
#undef NILE_SPEC_ERROR_TYPE

/// Instantiates the type of the rule E broke (of its code, where the code has one rule): a
/// compile error for any error, true for none.
template <error E>
consteval bool report() {
#define NILE_SPEC_RULE_REPORT(code, name, text)                                                    \
    if constexpr (E.broken == rule::name)                                                          \
        return name##_at<E.at.line, E.at.column>::reported;                                        \
    else
#define NILE_SPEC_ERROR_REPORT(name, text)                                                         \
    if constexpr (E.code == errc::name)                                                            \
        return name##_at<E.at.line, E.at.column>::reported;                                        \
    else
    NILE_SPEC_RULES(NILE_SPEC_RULE_REPORT)
    NILE_SPEC_ERRORS(NILE_SPEC_ERROR_REPORT)
    return true;
#undef NILE_SPEC_ERROR_REPORT
#undef NILE_SPEC_RULE_REPORT
}

/// A spec that must be valid: `checked_spec<"...">::ast` is its AST, and naming it with a bad
/// spec is a compile error at the user's line. The typed sampler builds on this; StaticOrder is
/// where the element layer plugs in the static-interval-order check.
template <fixed_string Text, class StaticOrder = static_order_unchecked>
struct checked_spec {
    static constexpr spec_ast ast = parse<StaticOrder>(Text.view());
    static_assert(report<ast.err>());
};

/// The AST of a valid spec (a compile error otherwise).
template <fixed_string Text, class StaticOrder = static_order_unchecked>
inline constexpr const spec_ast& checked_ast = checked_spec<Text, StaticOrder>::ast;

} // namespace nile::spec
