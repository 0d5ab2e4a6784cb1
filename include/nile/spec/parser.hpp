// The constexpr recursive-descent parser of the spec language (grammar: dsl/nile.ebnf). One token of
// lookahead decides every choice, and the first token that fits no rule is the syntax error, named
// by what was expected there (errors.hpp's rules); the Spirit X3 parser in dsl/runtime places its
// expectation points at the same tokens and names them alike.
#pragma once

#include "nile/spec/ast.hpp"
#include "nile/spec/builder.hpp"
#include "nile/spec/lexer.hpp"

#include <string_view>

namespace nile::spec {

namespace detail {

class parser {
public:
    constexpr parser(std::string_view text, spec_ast& ast) noexcept : lex_(text), build_(ast) { tok_ = lex_.next(); }

    /// The first syntax error, else the first capacity overflow, else none; parsing stops at an
    /// element nested too deep, so a syntax error after it is not looked for.
    [[nodiscard]] constexpr error run() noexcept {
        if (!spec()) return failure_;
        return build_.overflow();
    }

private:
    constexpr bool spec() noexcept {
        lexeme n;
        if (!expect(token_kind::kw_sampler, rule::expected_sampler) ||
            !expect(token_kind::identifier, rule::expected_sampler_name, &n))
            return false;
        build_.sampler(n);
        if (!expect(token_kind::lbrace, rule::expected_brace_after_sampler_name)) return false;
        while (tok_.kind != token_kind::rbrace)
            if (!statement()) return false;
        shift();
        return expect(token_kind::end, rule::expected_end_after_sampler);
    }

    constexpr bool statement() noexcept {
        switch (tok_.kind) {
        case token_kind::identifier: return setting();
        case token_kind::kw_dim:
        case token_kind::kw_dims:
        case token_kind::kw_pairs: return binding();
        default: return fail(rule::expected_statement);
        }
    }

    constexpr bool setting() noexcept {
        const lexeme key = shift();
        literal v;
        if (!value(v, rule::expected_setting_value)) return false;
        build_.add_setting(key, v);
        return expect(token_kind::semicolon, rule::expected_semicolon_after_setting);
    }

    constexpr bool binding() noexcept {
        const token start = tok_;
        shift();
        lexeme first;
        lexeme second;
        target_kind target = target_kind::dim;
        if (!expect(token_kind::integer, rule::expected_dimension, &first)) return false;
        if (start.kind == token_kind::kw_dims) {
            if (accept(token_kind::comma))
                target = target_kind::dims_pair;
            else if (accept(token_kind::dotdot))
                target = target_kind::dims_range;
            else
                return fail(rule::expected_comma_or_range);
            if (!expect(token_kind::integer, rule::expected_last_dimension, &second)) return false;
        } else if (start.kind == token_kind::kw_pairs) {
            target = target_kind::pairs_range;
            if (!expect(token_kind::dotdot, rule::expected_range_after_pairs) ||
                !expect(token_kind::integer, rule::expected_last_dimension, &second))
                return false;
        }
        build_.begin_binding(target, start.lex.at, first, second);
        if (!expect(token_kind::equals, rule::expected_equals_after_dimensions) || !element({})) return false;
        if (accept(token_kind::kw_as)) {
            lexeme n;
            if (!expect(token_kind::identifier, rule::expected_subspace_name, &n)) return false;
            build_.subspace(n);
        }
        return expect(token_kind::semicolon, rule::expected_semicolon_after_binding);
    }

    constexpr bool element(lexeme role) noexcept {
        lexeme kind;
        if (!expect(token_kind::identifier, rule::expected_element_name, &kind)) return false;
        if (!build_.open_element(kind, role)) {
            failure_ = build_.overflow(); // nested too deep: stop before recursing any further
            return false;
        }
        if (accept(token_kind::lparen)) {
            do {
                lexeme key;
                literal v;
                if (!expect(token_kind::identifier, rule::expected_parameter_name, &key) ||
                    !expect(token_kind::equals, rule::expected_equals_after_parameter) ||
                    !value(v, rule::expected_parameter_value))
                    return false;
                build_.add_param(key, v);
            } while (accept(token_kind::comma));
            if (!expect(token_kind::rparen, rule::expected_comma_or_parenthesis)) return false;
        }
        if (accept(token_kind::lbrace)) {
            while (tok_.kind != token_kind::rbrace) {
                lexeme r;
                if (!expect(token_kind::identifier, rule::expected_role, &r) ||
                    !expect(token_kind::equals, rule::expected_equals_after_role) || !element(r) ||
                    !expect(token_kind::semicolon, rule::expected_semicolon_after_provider))
                    return false;
            }
            shift();
        }
        build_.close_element();
        return true;
    }

    constexpr bool value(literal& v, rule expected) noexcept {
        if (tok_.kind != token_kind::integer && tok_.kind != token_kind::identifier) return fail(expected);
        v.is_integer = tok_.kind == token_kind::integer;
        v.token = shift();
        return true;
    }

    constexpr lexeme shift() noexcept {
        const lexeme l = tok_.lex;
        tok_ = lex_.next();
        return l;
    }

    constexpr bool accept(token_kind k) noexcept {
        if (tok_.kind != k) return false;
        shift();
        return true;
    }

    /// The token k, else the syntax error of the rule `expected` (what was expected, after what).
    constexpr bool expect(token_kind k, rule expected, lexeme* out = nullptr) noexcept {
        if (tok_.kind != k) return fail(expected);
        const lexeme l = shift();
        if (out) *out = l;
        return true;
    }

    constexpr bool fail(rule expected) noexcept {
        failure_ = {errc::syntax_error, tok_.lex.at, expected};
        return false;
    }

    lexer lex_;
    ast_builder build_;
    token tok_{};
    error failure_{};
};

} // namespace detail

/// Parses the structure of a spec (no semantic checks): the AST, or the first syntax or capacity
/// error in `err`.
[[nodiscard]] constexpr spec_ast parse_syntax(std::string_view text) noexcept {
    spec_ast ast;
    ast.err = detail::parser(text, ast).run();
    return ast;
}

} // namespace nile::spec
