// The errors of the spec language (DESIGN §6), their messages, and where they happened. One table
// serves the run-time messages, the compile-time static assertions and the tests.
#pragma once

#include <cstdint>
#include <string_view>

namespace nile::spec {

// X(code, message). A macro because static_assert needs its message as a literal
// (see spec_error_at in diagnose.hpp); everything else reads the table through message().
#define NILE_SPEC_ERRORS(X)                                                                        \
    X(syntax_error, "syntax error")                                                                \
    X(unknown_setting, "unknown setting")                                                          \
    X(unknown_element, "unknown element")                                                          \
    X(unknown_parameter, "unknown parameter")                                                      \
    X(unknown_role, "unknown provider role (order, sequence or jitter)")                           \
    X(duplicate_setting, "setting given twice")                                                    \
    X(duplicate_parameter, "parameter given twice")                                                \
    X(duplicate_role, "provider role given twice")                                                 \
    X(bad_value, "bad value")                                                                      \
    X(dimension_bound_twice, "a dimension is bound twice")                                         \
    X(dimension_out_of_range, "dimension beyond the sequence")                                     \
    X(unaligned_pair, "not an aligned pair of dimensions (2j, 2j+1; with sobol only 0, 1)")        \
    X(binding_kind_mismatch, "element does not bind this way (pair element on dim, or non-pair "  \
                             "element on dims a, b / pairs)")                                      \
    X(duplicate_subspace, "subspace name given twice")                                             \
    X(reserved_subspace, "subspace name is reserved")                                              \
    X(keyword_sampler_name, "sampler name is a C++ keyword")                                       \
    X(reserved_sampler_name, "sampler name is a C++ macro or reserved identifier")                 \
    X(role_not_accepted, "element does not accept this provider role")                             \
    X(invalid_provider, "element cannot be a provider here (it must have static interval order, "  \
                        "the host's digit base and a unit-square domain)")                         \
    X(static_order_violation, "element violates static interval order")                            \
    X(bit_budget_exceeded, "bit budget exceeded (order and design digits do not fit the element's "\
                           "digits)")                                                              \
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
#define NILE_SPEC_ERROR_MESSAGE(code, text)                                                        \
    case errc::code: return text;
        NILE_SPEC_ERRORS(NILE_SPEC_ERROR_MESSAGE)
#undef NILE_SPEC_ERROR_MESSAGE
    }
    return "unknown error";
}

/// The identifier of an error code ("unknown_element"), as tests and spec files name it.
[[nodiscard]] constexpr std::string_view code_name(errc code) noexcept {
    switch (code) {
    case errc::none: return "none";
#define NILE_SPEC_ERROR_NAME(code, text)                                                           \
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

    constexpr explicit operator bool() const noexcept { return code != errc::none; }
    friend constexpr bool operator==(const error&, const error&) = default;
};

} // namespace nile::spec
