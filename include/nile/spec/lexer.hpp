// The constexpr lexer of the spec language: turns text into tokens by the rules of lexical.hpp,
// tracking each token's line and column.
#pragma once

#include "nile/spec/builder.hpp"
#include "nile/spec/lexical.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace nile::spec {

enum class token_kind : std::uint8_t {
    end,
    identifier,
    integer,
    kw_sampler,
    kw_dim,
    kw_dims,
    kw_pairs,
    kw_as,
    lbrace,
    rbrace,
    lparen,
    rparen,
    semicolon,
    comma,
    equals,
    dotdot,
    invalid // a byte no token starts with
};

struct token {
    token_kind kind = token_kind::end;
    lexeme lex{};
};

class lexer {
public:
    constexpr explicit lexer(std::string_view text) noexcept : text_(text) {}

    [[nodiscard]] constexpr token next() noexcept {
        move_to(skip_blank(text_, pos_));
        const std::size_t start = pos_;
        const location at = at_;
        if (start == text_.size()) return {token_kind::end, {text_.substr(start), at}};
        const char c = text_[start];
        token_kind kind = token_kind::invalid;
        std::size_t end = start + 1;
        if (is_ident_start(c)) {
            while (end < text_.size() && is_ident_char(text_[end])) ++end;
            kind = keyword_or_identifier(text_.substr(start, end - start));
        } else if (is_digit(c)) {
            while (end < text_.size() && is_digit(text_[end])) ++end;
            kind = token_kind::integer;
        } else if (c == '.' && start + 1 < text_.size() && text_[start + 1] == '.') {
            end = start + 2;
            kind = token_kind::dotdot;
        } else {
            kind = punctuation(c);
        }
        move_to(end);
        return {kind, {text_.substr(start, end - start), at}};
    }

private:
    static constexpr token_kind keyword_or_identifier(std::string_view word) noexcept {
        constexpr token_kind kinds[] = {token_kind::kw_sampler, token_kind::kw_dim, token_kind::kw_dims,
                                        token_kind::kw_pairs, token_kind::kw_as};
        static_assert(std::size(kinds) == std::size(keywords));
        for (std::size_t i = 0; i < std::size(keywords); ++i)
            if (word == keywords[i]) return kinds[i];
        return token_kind::identifier;
    }

    static constexpr token_kind punctuation(char c) noexcept {
        switch (c) {
        case '{': return token_kind::lbrace;
        case '}': return token_kind::rbrace;
        case '(': return token_kind::lparen;
        case ')': return token_kind::rparen;
        case ';': return token_kind::semicolon;
        case ',': return token_kind::comma;
        case '=': return token_kind::equals;
        default: return token_kind::invalid;
        }
    }

    constexpr void move_to(std::size_t pos) noexcept {
        for (; pos_ < pos; ++pos_) advance(at_, text_[pos_]);
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    location at_ = first_location;
};

} // namespace nile::spec
