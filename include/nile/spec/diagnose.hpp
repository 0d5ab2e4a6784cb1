// Compile-time diagnostics: a bad C++ spec fails with one static assertion in a type named after
// the rule it breaks, whose arguments are the line and column: `unknown_element_at<3, 12>`,
// `expected_semicolon_after_binding_at<3, 12>`; a bad value of a setting or parameter also names
// what it may be, `value_must_be_a_power_of_two_in<1, 1048576>::at<2, 7>`. So the
// first lines of g++'s diagnostic (the instantiation, then the assertion's message) and clang's
// (the message, then the instantiation) state the rule in words (notes/dsl.md §1.4: separate
// template arguments print readably on both).
#pragma once

#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/errors.hpp"
#include "nile/spec/fixed_string.hpp"
#include "nile/spec/parse.hpp"

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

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

/// A word (a choice's name) as a type whose template arguments are its characters, which both
/// compilers print as text.
template <char... C>
struct word {};

// A bad value of a setting or parameter says what the value may be: its range as the type's first
// two template arguments, `value_must_be_a_power_of_two_in<1, 1048576>::at<2, 7>`, or its choices
// as words, `value_must_be_one_of<word<'s', 'z'>, word<'s', 'o', 'b', 'o', 'l'>>::at<2, 12>`.
#define NILE_SPEC_RANGE_TYPE(name, kind)                                                                               \
    template <std::uint64_t Min, std::uint64_t Max>                                                                    \
    struct name {                                                                                                      \
        template <std::uint32_t Line, std::uint32_t Column>                                                            \
        struct at {                                                                                                    \
            static_assert(at_line_and_column<Line, Column>, "NILE spec: bad value: it must be " kind                   \
                                                            " in [Min, Max], the first two template arguments");       \
            static constexpr bool reported = true;                                                                     \
        };                                                                                                             \
    };
NILE_SPEC_RANGE_TYPE(value_must_be_a_power_of_two_in, "a power of two")
NILE_SPEC_RANGE_TYPE(value_must_be_a_power_of_four_in, "a power of four")
NILE_SPEC_RANGE_TYPE(value_must_be_an_integer_in, "an integer")
#undef NILE_SPEC_RANGE_TYPE

template <class... Choices>
struct value_must_be_one_of {
    template <std::uint32_t Line, std::uint32_t Column>
    struct at {
        static_assert(at_line_and_column<Line, Column>,
                      "NILE spec: bad value: it must be one of the words the first template arguments spell");
        static constexpr bool reported = true;
    };
};

/// What the bad value of the spec's error may be, copied from its setting's or parameter's
/// declaration into a structural value (template arguments); not `known` for another error or a
/// bad value that is neither's (a dimension number).
struct allowed_values {
    bool known = false;
    value_type type = value_type::integer;
    std::uint64_t min = 0;
    std::uint64_t max = 0;
    name choices[std::extent_v<decltype(parameter_info::choices)>]{};
    std::size_t choice_count = 0;
};

template <class Rules>
constexpr allowed_values allowed_at(const spec_ast& ast) noexcept {
    if (ast.err.code != errc::bad_value) return {};
    const parameter_info* p = detail::value_site_at<Rules>(ast, ast.err.at).param;
    if (p == nullptr) return {};
    allowed_values a{true, p->type, p->min, p->max, {}, 0};
    // Indices, not a range-for over the choices: g++ 12 rejects copying them out of the registry
    // ("modification of 'settings' is not a constant expression").
    for (std::size_t i = 0; i < std::size(p->choices) && !p->choices[i].empty(); ++i, ++a.choice_count)
        for (const char c : p->choices[i]) a.choices[i].text[a.choices[i].size++] = c;
    return a;
}

template <name Word, std::size_t... I>
auto word_type(std::index_sequence<I...>) -> word<Word.text[I]...>;

template <name Word>
using word_of = decltype(word_type<Word>(std::make_index_sequence<Word.size>{}));

template <allowed_values Allowed, std::size_t... I>
auto one_of_type(std::index_sequence<I...>) -> value_must_be_one_of<word_of<Allowed.choices[I]>...>;

/// The type that reports a bad value and what it may be.
template <allowed_values Allowed, std::uint32_t Line, std::uint32_t Column>
constexpr auto allowed_type() {
    if constexpr (Allowed.type == value_type::power_of_two)
        return std::type_identity<
            typename value_must_be_a_power_of_two_in<Allowed.min, Allowed.max>::template at<Line, Column>>{};
    else if constexpr (Allowed.type == value_type::power_of_four)
        return std::type_identity<
            typename value_must_be_a_power_of_four_in<Allowed.min, Allowed.max>::template at<Line, Column>>{};
    else if constexpr (Allowed.type == value_type::integer)
        return std::type_identity<
            typename value_must_be_an_integer_in<Allowed.min, Allowed.max>::template at<Line, Column>>{};
    else
        return std::type_identity<typename decltype(one_of_type<Allowed>(
            std::make_index_sequence<Allowed.choice_count>{}))::template at<Line, Column>>{};
}

/// The type that reports the spec's error: what a bad value may be where that is known, else the
/// rule it breaks.
template <error Error, allowed_values Allowed>
struct report {
    using type = typename rule_type<Error.broken, Error.code, Error.at.line, Error.at.column>::type;
};
template <error Error, allowed_values Allowed>
requires(Allowed.known) struct report<Error, Allowed> {
    using type = typename decltype(allowed_type<Allowed, Error.at.line, Error.at.column>())::type;
};

/// A spec that must be valid: `checked_spec<"...">::ast` is its AST, and naming it with a bad
/// spec is a compile error at the user's line. The typed sampler builds on this; Rules name the
/// elements and check their static interval order (check.hpp).
template <fixed_string Text, class Rules>
struct checked_spec {
    static constexpr spec_ast ast = parse<Rules>(Text.view());
    static_assert(report<ast.err, allowed_at<Rules>(ast)>::type::reported);
};

/// The AST of a valid spec (a compile error otherwise).
template <fixed_string Text, class Rules>
inline constexpr const spec_ast& checked_ast = checked_spec<Text, Rules>::ast;

} // namespace nile::spec
