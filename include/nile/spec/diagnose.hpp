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

// One type per rule of errors.hpp and one per error code; instantiating one fails its assertion.
#define NILE_SPEC_RULE_TYPE(code, name, text)                                                                          \
    template <std::uint32_t Line, std::uint32_t Column>                                                                \
    struct name##_at {                                                                                                 \
        static_assert(at_line_and_column<Line, Column>, "NILE spec: " text);                                           \
        static constexpr bool reported = true;                                                                         \
    };
#define NILE_SPEC_ERROR_TYPE(name, text) NILE_SPEC_RULE_TYPE(name, name, text)
NILE_SPEC_RULES(NILE_SPEC_RULE_TYPE)
NILE_SPEC_ERRORS(NILE_SPEC_ERROR_TYPE)
#undef NILE_SPEC_ERROR_TYPE
#undef NILE_SPEC_RULE_TYPE

/// Reports nothing: the rule type of errc::none.
struct no_error {
    static constexpr bool reported = true;
};

/// The type of an error code's one rule.
template <errc Code, std::uint32_t Line, std::uint32_t Column>
struct code_type {
    using type = no_error;
};
#define NILE_SPEC_CODE_TYPE(name, text)                                                                                \
    template <std::uint32_t Line, std::uint32_t Column>                                                                \
    struct code_type<errc::name, Line, Column> {                                                                       \
        using type = name##_at<Line, Column>;                                                                          \
    };
NILE_SPEC_ERRORS(NILE_SPEC_CODE_TYPE)
#undef NILE_SPEC_CODE_TYPE

/// The type of the rule an error broke (its code's where the code has one rule). Naming it does
/// not instantiate it; naming its `reported` does, where the spec is checked, so that is the
/// one error and the next line of the instantiation is the user's.
template <rule Rule, errc Code, std::uint32_t Line, std::uint32_t Column>
struct rule_type : code_type<Code, Line, Column> {};
#define NILE_SPEC_RULE_TYPE_OF(code, name, text)                                                                       \
    template <errc Code, std::uint32_t Line, std::uint32_t Column>                                                     \
    struct rule_type<rule::name, Code, Line, Column> {                                                                 \
        using type = name##_at<Line, Column>;                                                                          \
    };
NILE_SPEC_RULES(NILE_SPEC_RULE_TYPE_OF)
#undef NILE_SPEC_RULE_TYPE_OF

/// A spec that must be valid: `checked_spec<"...">::ast` is its AST, and naming it with a bad
/// spec is a compile error at the user's line. The typed sampler builds on this; Rules name the
/// elements and check their static interval order (check.hpp).
template <fixed_string Text, class Rules>
struct checked_spec {
    static constexpr spec_ast ast = parse<Rules>(Text.view());
    static_assert(rule_type<ast.err.broken, ast.err.code, ast.err.at.line, ast.err.at.column>::type::reported);
};

/// The AST of a valid spec (a compile error otherwise).
template <fixed_string Text, class Rules>
inline constexpr const spec_ast& checked_ast = checked_spec<Text, Rules>::ast;

} // namespace nile::spec
