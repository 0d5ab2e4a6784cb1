// ast_builder: the one way a front end fills a spec_ast. The constexpr parser and the X3 parser
// report the same tokens in the same (source) order, so they build equal ASTs and hit a capacity
// limit at the same token.
#pragma once

#include "nile/spec/ast.hpp"
#include "nile/spec/lexical.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace nile::spec {

/// A token's text and position, as a front end saw it.
struct lexeme {
    std::string_view text;
    location at{};
};

/// A setting or parameter value: an integer literal or an identifier.
struct literal {
    bool is_integer = false;
    lexeme token{};
};

/// Appends nodes in source order. The first capacity overflow is remembered in `overflow` and
/// every later call is ignored: a syntax error found later still wins (see parser.hpp), which
/// keeps both front ends reporting the same first error.
class ast_builder {
public:
    constexpr explicit ast_builder(spec_ast& ast) noexcept : ast_(ast) {}

    [[nodiscard]] constexpr error overflow() const noexcept { return overflow_; }

    constexpr void sampler(lexeme n) noexcept {
        if (store(ast_.sampler, n)) ast_.sampler_at = n.at;
    }

    constexpr void add_setting(lexeme key, literal v) noexcept {
        if (full(ast_.setting_count, capacity::settings, key.at)) return;
        setting s;
        s.at = key.at;
        if (!store(s.key, key) || !make_value(s.val, v)) return;
        ast_.settings[ast_.setting_count++] = s;
    }

    /// Starts a binding at its first token; `second` is ignored for `dim`.
    constexpr void begin_binding(target_kind target, location at, lexeme first, lexeme second) noexcept {
        if (full(ast_.binding_count, capacity::bindings, at)) return;
        binding b;
        b.target = target;
        b.at = at;
        b.first = make_number(first);
        if (target != target_kind::dim) b.second = make_number(second);
        current_binding_ = ast_.binding_count;
        ast_.bindings[ast_.binding_count++] = b;
    }

    /// Opens an element: the binding's own (no role yet seen) or a provider under `role`. False,
    /// with a capacity error at `kind`, when it would nest deeper than capacity::nesting: the front
    /// end must stop parsing there, which bounds its recursion, and report overflow() (this error,
    /// or an earlier capacity error, which comes first in the text).
    [[nodiscard]] constexpr bool open_element(lexeme kind, lexeme role) noexcept {
        if (depth_ == capacity::nesting) {
            if (!overflow_) overflow_ = {errc::capacity_exceeded, kind.at};
            return false;
        }
        const std::size_t level = depth_++;
        if (full(ast_.element_count, capacity::elements, kind.at)) return true;
        element e;
        e.at = kind.at;
        if (!store(e.kind, kind)) return true;
        if (level > 0) {
            e.parent = stack_[level - 1];
            e.role_at = role.at;
            if (!store(e.role, role)) return true;
        } else {
            ast_.bindings[current_binding_].root = ast_.element_count;
        }
        e.first_param = ast_.param_count;
        stack_[level] = ast_.element_count;
        ast_.elements[ast_.element_count++] = e;
        return true;
    }

    constexpr void close_element() noexcept { --depth_; }

    constexpr void add_param(lexeme key, literal v) noexcept {
        if (overflow_ || full(ast_.param_count, capacity::params, key.at)) return;
        param p;
        p.at = key.at;
        if (!store(p.key, key) || !make_value(p.val, v)) return;
        ast_.params[ast_.param_count++] = p;
        ++ast_.elements[stack_[depth_ - 1]].param_count;
    }

    constexpr void subspace(lexeme n) noexcept {
        if (overflow_) return;
        binding& b = ast_.bindings[current_binding_];
        if (store(b.subspace, n)) {
            b.named = true;
            b.subspace_at = n.at;
        }
    }

private:
    constexpr bool full(std::size_t count, std::size_t limit, location at) noexcept {
        if (overflow_) return true;
        if (count < limit) return false;
        overflow_ = {errc::capacity_exceeded, at};
        return true;
    }

    constexpr bool store(name& out, lexeme n) noexcept {
        if (overflow_) return false;
        if (n.text.size() > capacity::name_length) {
            overflow_ = {errc::capacity_exceeded, n.at};
            return false;
        }
        for (std::size_t i = 0; i < n.text.size(); ++i) out.text[i] = n.text[i];
        out.size = static_cast<std::uint8_t>(n.text.size());
        return true;
    }

    static constexpr number make_number(lexeme digits) noexcept {
        const integer_value v = to_integer(digits.text);
        return {v.value, v.overflow, digits.at};
    }

    constexpr bool make_value(value& out, literal v) noexcept {
        out.at = v.token.at;
        if (v.is_integer) {
            out.kind = value_kind::integer;
            out.integer = make_number(v.token);
            return true;
        }
        out.kind = value_kind::identifier;
        return store(out.word, v.token);
    }

    spec_ast& ast_;
    error overflow_{};
    std::uint16_t current_binding_ = 0;
    // The open elements, outermost first; meaningful only while there is no overflow (depth_ is
    // counted regardless, since the nesting limit holds after any other capacity error too).
    std::uint16_t stack_[capacity::nesting]{};
    std::size_t depth_ = 0;
};

} // namespace nile::spec
