// The lexical rules of the spec language (DESIGN §6, dsl/nile.ebnf): character classes, keywords,
// blanks (whitespace and `#` comments), how positions are counted, and integer conversion. Both
// front ends use these functions, so they agree on every byte.
#pragma once

#include "nile/spec/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

namespace nile::spec {

[[nodiscard]] constexpr bool is_digit(char c) noexcept {
    return c >= '0' && c <= '9';
}
[[nodiscard]] constexpr bool is_ident_start(char c) noexcept {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
[[nodiscard]] constexpr bool is_ident_char(char c) noexcept {
    return is_ident_start(c) || is_digit(c);
}
/// Whether a whole word is an identifier (letters, digits, _; not starting with a digit), as a
/// spec writes names; for the names that reach nile by other ways (binds, scene files).
[[nodiscard]] constexpr bool is_identifier(std::string_view word) noexcept {
    if (word.empty() || !is_ident_start(word.front())) return false;
    for (const char c : word)
        if (!is_ident_char(c)) return false;
    return true;
}

/// Whitespace between tokens. A CR is whitespace, so CRLF line endings need no special case; only
/// LF ends a line.
[[nodiscard]] constexpr bool is_space(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/// The reserved words. They match whole words only: an identifier is read by maximal munch first
/// and is a keyword only if it equals one of these (`dim0` and `assoc` are identifiers).
inline constexpr std::string_view keywords[] = {"sampler", "dim", "dims", "pairs", "as"};

[[nodiscard]] constexpr bool is_keyword(std::string_view word) noexcept {
    for (std::string_view k : keywords)
        if (word == k) return true;
    return false;
}

/// The offset of the first byte at or after `pos` that is neither whitespace nor in a comment.
[[nodiscard]] constexpr std::size_t skip_blank(std::string_view text, std::size_t pos) noexcept {
    while (pos < text.size()) {
        if (is_space(text[pos])) {
            ++pos;
        } else if (text[pos] == '#') {
            while (pos < text.size() && text[pos] != '\n') ++pos;
        } else {
            break;
        }
    }
    return pos;
}

/// The position after the byte `c` at `at`: LF starts a new line, any other byte is one column.
constexpr void advance(location& at, char c) noexcept {
    if (c == '\n') {
        ++at.line;
        at.column = 1;
    } else {
        ++at.column;
    }
}

inline constexpr location first_location{1, 1};

/// The position of byte `offset` of `text` (offset == size gives the end position).
[[nodiscard]] constexpr location locate(std::string_view text, std::size_t offset) noexcept {
    location at = first_location;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) advance(at, text[i]);
    return at;
}

struct integer_value {
    std::uint64_t value = 0;
    bool overflow = false; // more than 64 bits: a bad value, reported by the semantic checks
};

/// The value of a non-empty run of decimal digits.
[[nodiscard]] constexpr integer_value to_integer(std::string_view digits) noexcept {
    integer_value r;
    constexpr std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    for (char c : digits) {
        const auto d = static_cast<std::uint64_t>(c - '0');
        if (r.value > (max - d) / 10) {
            r.overflow = true;
            r.value = 0;
            return r;
        }
        r.value = r.value * 10 + d;
    }
    return r;
}

} // namespace nile::spec
