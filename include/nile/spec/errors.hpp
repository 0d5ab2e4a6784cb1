// The errors of the spec language (DESIGN §6), their messages, and where they happened. One table
// serves the run-time messages, the compile-time static assertions and the tests.
#pragma once

#include <cstdint>
#include <string_view>

namespace nile::spec {

// X(code, message). A macro because static_assert needs its message as a literal
// (see the rule types in diagnose.hpp); everything else reads the table through message().
#define NILE_SPEC_ERRORS(X)                                                                                            \
    X(syntax_error, "syntax error")                                                                                    \
    X(unknown_setting, "unknown setting")                                                                              \
    X(unknown_element, "unknown element")                                                                              \
    X(unknown_parameter, "unknown parameter")                                                                          \
    X(unknown_role, "unknown provider role (order, sequence or jitter)")                                               \
    X(duplicate_setting, "setting given twice")                                                                        \
    X(duplicate_parameter, "parameter given twice")                                                                    \
    X(duplicate_role, "provider role given twice")                                                                     \
    X(bad_value, "bad value")                                                                                          \
    X(dimension_bound_twice, "a dimension is bound twice")                                                             \
    X(dimension_out_of_range, "dimension beyond the sequence")                                                         \
    X(unaligned_pair, "not an aligned pair of dimensions (2j, 2j+1; with sobol only 0, 1)")                            \
    X(binding_kind_mismatch, "element does not bind this way (pair element on dim, or non-pair "                       \
                             "element on dims a, b / pairs)")                                                          \
    X(duplicate_subspace, "subspace name given twice")                                                                 \
    X(reserved_subspace, "subspace name is reserved")                                                                  \
    X(keyword_sampler_name, "sampler name is a C++ keyword")                                                           \
    X(reserved_sampler_name, "sampler name is a C++ macro or reserved identifier")                                     \
    X(role_not_accepted, "element does not accept this provider role")                                                 \
    X(invalid_provider, "element cannot be a provider here (it must have static interval order, "                      \
                        "the host's digit base and a unit-square domain)")                                             \
    X(static_order_violation, "element violates static interval order")                                                \
    X(bit_budget_exceeded, "bit budget exceeded (order and design digits do not fit the element's "                    \
                           "digits)")                                                                                  \
    X(capacity_exceeded, "spec larger than the parser's capacity")

enum class errc { // int: clang prints a char-typed code as a character in static_assert failures
    none,
#define NILE_SPEC_ERROR_ENUM(code, text) code,
    NILE_SPEC_ERRORS(NILE_SPEC_ERROR_ENUM)
#undef NILE_SPEC_ERROR_ENUM
};

/// The human message of an error code.
[[nodiscard]] constexpr std::string_view message(errc code) noexcept {
    switch (code) {
    case errc::none: return "no error";
#define NILE_SPEC_ERROR_MESSAGE(code, text)                                                                            \
    case errc::code: return text;
        NILE_SPEC_ERRORS(NILE_SPEC_ERROR_MESSAGE)
#undef NILE_SPEC_ERROR_MESSAGE
    }
    return "unknown error";
}

// X(code, rule, message): the rules an error of one code can break, where the code alone would
// leave the reader to guess which (each syntax error says what was expected where; each bad value
// what the value must be). The compile-time diagnostic is a type named after the rule
// (diagnose.hpp), the run-time one starts with its message. Every other error breaks the one rule
// its code names.
#define NILE_SPEC_RULES(X)                                                                                             \
    X(syntax_error, expected_sampler,                                                                                  \
      "expected 'sampler' and the sampler's name at the start of "                                                     \
      "the spec")                                                                                                      \
    X(syntax_error, expected_sampler_name, "expected the sampler's name after 'sampler'")                              \
    X(syntax_error, expected_brace_after_sampler_name, "expected '{' after the sampler's name")                        \
    X(syntax_error, expected_statement, "expected a setting, a binding (dim, dims, pairs) or '}'")                     \
    X(syntax_error, expected_end_after_sampler,                                                                        \
      "expected the end of the spec after the sampler's "                                                              \
      "'}'")                                                                                                           \
    X(syntax_error, expected_setting_value,                                                                            \
      "expected a value (a number or a name) after the "                                                               \
      "setting's name")                                                                                                \
    X(syntax_error, expected_semicolon_after_setting, "expected ';' after the setting")                                \
    X(syntax_error, expected_dimension,                                                                                \
      "expected a dimension number after 'dim', 'dims' or "                                                            \
      "'pairs'")                                                                                                       \
    X(syntax_error, expected_comma_or_range,                                                                           \
      "expected ',' or '..' after the first dimension of "                                                             \
      "'dims'")                                                                                                        \
    X(syntax_error, expected_range_after_pairs,                                                                        \
      "expected '..' after the first dimension of "                                                                    \
      "'pairs'")                                                                                                       \
    X(syntax_error, expected_last_dimension, "expected a dimension number after ',' or '..'")                          \
    X(syntax_error, expected_equals_after_dimensions,                                                                  \
      "expected '=' after the binding's "                                                                              \
      "dimensions")                                                                                                    \
    X(syntax_error, expected_element_name, "expected an element name after '='")                                       \
    X(syntax_error, expected_subspace_name, "expected a subspace name after 'as'")                                     \
    X(syntax_error, expected_semicolon_after_binding, "expected ';' after the binding")                                \
    X(syntax_error, expected_parameter_name, "expected a parameter name after '(' or ','")                             \
    X(syntax_error, expected_equals_after_parameter, "expected '=' after the parameter's name")                        \
    X(syntax_error, expected_parameter_value,                                                                          \
      "expected a value (a number or a name) after the "                                                               \
      "parameter's '='")                                                                                               \
    X(syntax_error, expected_comma_or_parenthesis,                                                                     \
      "expected ',' or ')' after the parameter's "                                                                     \
      "value")                                                                                                         \
    X(syntax_error, expected_role,                                                                                     \
      "expected a provider role (order, sequence, jitter) or '}' in "                                                  \
      "the element's braces")                                                                                          \
    X(syntax_error, expected_equals_after_role, "expected '=' after the provider's role")                              \
    X(syntax_error, expected_semicolon_after_provider, "expected ';' after the provider")                              \
    X(bad_value, value_must_be_a_power_of_two,                                                                         \
      "bad value: it must be a power of two in the "                                                                   \
      "setting's or parameter's range")                                                                                \
    X(bad_value, value_must_be_a_power_of_four,                                                                        \
      "bad value: it must be a power of four in the "                                                                  \
      "parameter's range")                                                                                             \
    X(bad_value, value_must_be_an_integer_in_range,                                                                    \
      "bad value: it must be an integer in the "                                                                       \
      "setting's or parameter's range")                                                                                \
    X(bad_value, value_must_be_one_of_the_choices,                                                                     \
      "bad value: it must be one of the setting's or "                                                                 \
      "parameter's choices")                                                                                           \
    X(bad_value, dimension_must_fit_64_bits,                                                                           \
      "bad value: a dimension number larger than 64 bits "                                                             \
      "hold")                                                                                                          \
    X(bad_value, last_dimension_must_not_be_below_the_first,                                                           \
      "bad value: the range's last "                                                                                   \
      "dimension is below its first")

enum class rule {
    none, // the one rule of the error's code
#define NILE_SPEC_RULE_ENUM(code, name, text) name,
    NILE_SPEC_RULES(NILE_SPEC_RULE_ENUM)
#undef NILE_SPEC_RULE_ENUM
};

/// The code whose rule it is (errc::none for rule::none).
[[nodiscard]] constexpr errc code_of(rule r) noexcept {
    switch (r) {
    case rule::none: return errc::none;
#define NILE_SPEC_RULE_CODE(code, name, text)                                                                          \
    case rule::name: return errc::code;
        NILE_SPEC_RULES(NILE_SPEC_RULE_CODE)
#undef NILE_SPEC_RULE_CODE
    }
    return errc::none;
}

/// The human message of a rule ("" for rule::none).
[[nodiscard]] constexpr std::string_view message(rule r) noexcept {
    switch (r) {
    case rule::none: return "";
#define NILE_SPEC_RULE_MESSAGE(code, name, text)                                                                       \
    case rule::name: return text;
        NILE_SPEC_RULES(NILE_SPEC_RULE_MESSAGE)
#undef NILE_SPEC_RULE_MESSAGE
    }
    return "";
}

/// The identifier of an error code ("unknown_element"), as tests and spec files name it.
[[nodiscard]] constexpr std::string_view code_name(errc code) noexcept {
    switch (code) {
    case errc::none: return "none";
#define NILE_SPEC_ERROR_NAME(code, text)                                                                               \
    case errc::code: return #code;
        NILE_SPEC_ERRORS(NILE_SPEC_ERROR_NAME)
#undef NILE_SPEC_ERROR_NAME
    }
    return "unknown";
}

/// A position in the spec text: 1-based line, 1-based column counted in bytes (a tab is one).
/// {0, 0} means "not in the text" (e.g. an spp given by the caller).
struct location {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    friend constexpr bool operator==(const location&, const location&) = default;
};

struct error {
    errc code = errc::none;
    location at{};
    rule broken = rule::none; // which of its code's rules, where the code has several

    /// The rule's message, else the code's.
    [[nodiscard]] constexpr std::string_view message() const noexcept {
        return broken != rule::none ? spec::message(broken) : spec::message(code);
    }

    constexpr explicit operator bool() const noexcept { return code != errc::none; }
    friend constexpr bool operator==(const error&, const error&) = default;
};

} // namespace nile::spec
