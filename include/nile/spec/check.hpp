// The semantic checks of the spec language (DESIGN §6), one implementation for both front ends:
// every error that the registry can decide, in source order within each pass (settings first,
// since they change what the bindings may do, then the bindings), plus the hook through which the
// element layer adds the static-interval-order check.
#pragma once

#include "nile/spec/ast.hpp"
#include "nile/spec/cpp_keywords.hpp"
#include "nile/spec/cpp_reserved_names.hpp"
#include "nile/spec/errors.hpp"
#include "nile/spec/lexical.hpp"
#include "nile/spec/registry.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace nile::spec {

/// What the settings decided, as the binding checks (and the hook) need it.
struct check_context {
    const sequence_info* sequence = &sequences[0];
    std::uint64_t spp = 16;
    unsigned m = 4; // log2(spp): the number of order bits
};

/// The checks read the elements from their rules, a type with
///  - `static constexpr const element_info* find_element(std::string_view)`: the element a name
///    stands for, or null (element/catalogue.hpp's catalogue_rules knows the catalogue; a typed
///    sampler's rules add the user elements bound in C++);
///  - `static constexpr error check(const spec_ast&, std::size_t binding, const check_context&)`:
///    the static-interval-order check, which needs the elements' code (DESIGN §4), returning
///    errc::static_order_violation at the binding's location for a violating element.
/// The spec layer names no element; static_order_unchecked is the hook for rules that check
/// static order elsewhere (the typed sampler checks the element types themselves).
struct static_order_unchecked {
    static constexpr error check(const spec_ast&, std::size_t, const check_context&) noexcept { return {}; }
};

namespace detail {

[[nodiscard]] constexpr bool value_fits(const parameter_info& p, const value& v) noexcept {
    if (p.type == value_type::choice) {
        if (v.kind != value_kind::identifier) return false;
        for (std::string_view c : p.choices)
            if (!c.empty() && v.word.view() == c) return true;
        return false;
    }
    if (v.kind != value_kind::integer || v.integer.overflow) return false;
    const std::uint64_t x = v.integer.value;
    if (x < p.min || x > p.max) return false;
    if (p.type == value_type::power_of_two) return std::has_single_bit(x);
    if (p.type == value_type::power_of_four) return std::has_single_bit(x) && std::countr_zero(x) % 2 == 0;
    return true;
}

/// The bad value's error at `at`: the rule says what a value of p must be.
[[nodiscard]] constexpr error bad_value_of(const parameter_info& p, location at) noexcept {
    switch (p.type) {
    case value_type::power_of_two: return {errc::bad_value, at, rule::value_must_be_a_power_of_two};
    case value_type::power_of_four: return {errc::bad_value, at, rule::value_must_be_a_power_of_four};
    case value_type::choice: return {errc::bad_value, at, rule::value_must_be_one_of_the_choices};
    case value_type::integer: break;
    }
    return {errc::bad_value, at, rule::value_must_be_an_integer_in_range};
}

/// The value a setting has in the spec, or null when it is not given.
[[nodiscard]] constexpr const value* setting_value(const spec_ast& ast, std::string_view key) noexcept {
    for (std::size_t i = 0; i < ast.setting_count; ++i)
        if (ast.settings[i].key.view() == key) return &ast.settings[i].val;
    return nullptr;
}

[[nodiscard]] constexpr const parameter_info* find_param(const element_info& e, std::string_view key) noexcept {
    for (std::size_t i = 0; i < e.param_count; ++i)
        if (e.params[i].name == key) return &e.params[i];
    return nullptr;
}

/// The value the spec gives parameter `key` of element node `index`, or null when it gives none.
[[nodiscard]] constexpr const value* given_parameter(const spec_ast& ast, std::size_t index,
                                                     std::string_view key) noexcept {
    const element& node = ast.elements[index];
    for (std::size_t i = node.first_param; i < node.first_param + node.param_count; ++i)
        if (ast.params[i].key.view() == key) return &ast.params[i].val;
    return nullptr;
}

/// Integer parameter p of element node `index`: the spec's value, else p's default (0 where the
/// default follows spp, which the elements read as "the design spp").
[[nodiscard]] constexpr std::uint64_t integer_parameter(const spec_ast& ast, std::size_t index,
                                                        const parameter_info& p) noexcept {
    if (const value* v = given_parameter(ast, index, p.name)) return v->integer.value;
    return p.fallback;
}

/// Choice parameter p of element node `index`: the spec's identifier, else p's default choice.
[[nodiscard]] constexpr std::string_view choice_parameter(const spec_ast& ast, std::size_t index,
                                                          const parameter_info& p) noexcept {
    if (const value* v = given_parameter(ast, index, p.name)) return v->word.view();
    return p.choices[p.fallback];
}

/// An element's order digits in its own base: m bits, or ceil(m/2) base-4 digits (a half digit
/// at odd m still occupies a digit).
[[nodiscard]] constexpr unsigned order_digits(const element_info& e, const check_context& ctx) noexcept {
    return e.base == 4 ? (ctx.m + 1) / 2 : ctx.m;
}

/// The element called `name`, as the rules know it: the catalogue's, or a user element bound in C++.
template <class Rules>
[[nodiscard]] constexpr const element_info* find_element(std::string_view name) noexcept {
    return Rules::find_element(name);
}

/// The setting or element parameter whose value the spec writes at `at`: its declaration and, for
/// a parameter, its element's name. No declaration for a value that is neither (a dimension
/// number) or a parameter the rules do not know.
struct value_site {
    const parameter_info* param = nullptr;
    std::string_view element{}; // empty for a setting
};

template <class Rules>
[[nodiscard]] constexpr value_site value_site_at(const spec_ast& ast, location at) noexcept {
    for (std::size_t i = 0; i < ast.setting_count; ++i)
        if (ast.settings[i].val.at == at) return {find_by_name(settings, ast.settings[i].key.view()), {}};
    for (std::size_t i = 0; i < ast.element_count; ++i) {
        const element& e = ast.elements[i];
        for (std::size_t k = e.first_param; k < e.first_param + e.param_count; ++k) {
            if (ast.params[k].val.at != at) continue;
            const element_info* info = find_element<Rules>(e.kind.view());
            return {info != nullptr ? find_param(*info, ast.params[k].key.view()) : nullptr, e.kind.view()};
        }
    }
    return {};
}

template <class Rules>
[[nodiscard]] constexpr unsigned design_digits(const spec_ast& ast, std::size_t index, const element_info& e,
                                               const check_context& ctx) noexcept {
    switch (e.design) {
    case design_rule::none: return 0;
    case design_rule::order_digit_count: return order_digits(e, ctx);
    case design_rule::log4_of_param: break;
    case design_rule::of_base: {
        const element_info& base = *find_element<Rules>(choice_parameter(ast, index, e.params[e.design_param]));
        return design_digits<Rules>(ast, index, base, ctx);
    }
    }
    const parameter_info& p = e.params[e.design_param];
    const value* given = given_parameter(ast, index, p.name);
    const std::uint64_t resolution = given ? given->integer.value : p.defaults_to_spp ? ctx.spp : p.fallback;
    return (static_cast<unsigned>(std::countr_zero(resolution)) + 1) / 2;
}

/// The design digits of all providers nested (at any depth) below `index`.
template <class Rules>
[[nodiscard]] constexpr unsigned provider_design_digits(const spec_ast& ast, std::size_t index,
                                                        const check_context& ctx) noexcept {
    unsigned sum = 0;
    for (std::size_t j = index + 1; j < ast.element_count; ++j)
        if (ast.elements[j].parent == index) {
            const element_info& e = *find_element<Rules>(ast.elements[j].kind.view());
            sum += design_digits<Rules>(ast, j, e, ctx) + provider_design_digits<Rules>(ast, j, ctx);
        }
    return sum;
}

/// Whether the element of node `root` (`info`) and its providers fit their digits at ctx's spp:
/// its order digits and every design digit below it within the element's own digits. The bit
/// budget of a binding, which compile (sampler/compile.hpp) also works out for every spp.
template <class Rules>
[[nodiscard]] constexpr bool holds_bit_budget(const spec_ast& ast, std::size_t root, const element_info& info,
                                              const check_context& ctx) noexcept {
    return order_digits(info, ctx) + design_digits<Rules>(ast, root, info, ctx) +
               provider_design_digits<Rules>(ast, root, ctx) <=
           info.digits;
}

/// Whether spp is one the `spp` setting allows (a power of two in its range), as a replacement
/// of a spec's own spp must be.
[[nodiscard]] constexpr bool allowed_spp(std::uint64_t spp) noexcept {
    return value_fits(*find_by_name(settings, "spp"), value{value_kind::integer, {spp, false, {}}, {}, {}});
}

/// Checks element `index` and its providers: names, parameters, roles. `host` is the element it
/// provides for, or null for a binding's own element.
template <class Rules>
[[nodiscard]] constexpr error check_element(const spec_ast& ast, std::size_t index, const element_info* host) noexcept {
    const element& node = ast.elements[index];
    const element_info* info = find_element<Rules>(node.kind.view());
    if (!info) return {errc::unknown_element, node.at};
    if (host && (!info->static_order || info->base != host->base || !info->square))
        return {errc::invalid_provider, node.at};
    for (std::size_t i = node.first_param; i < node.first_param + node.param_count; ++i) {
        const param& p = ast.params[i];
        const parameter_info* pi = find_param(*info, p.key.view());
        if (!pi) return {errc::unknown_parameter, p.at};
        for (std::size_t k = node.first_param; k < i; ++k)
            if (ast.params[k].key == p.key) return {errc::duplicate_parameter, p.at};
        if (!value_fits(*pi, p.val)) return bad_value_of(*pi, p.val.at);
    }
    for (std::size_t j = index + 1; j < ast.element_count; ++j) {
        const element& child = ast.elements[j];
        if (child.parent != index) continue;
        const auto r = find_role(child.role.view());
        if (!r) return {errc::unknown_role, child.role_at};
        if (!info->accepts(*r)) return {errc::role_not_accepted, child.role_at};
        for (std::size_t k = index + 1; k < j; ++k)
            if (ast.elements[k].parent == index && ast.elements[k].role == child.role)
                return {errc::duplicate_role, child.role_at};
        if (const error e = check_element<Rules>(ast, j, info)) return e;
    }
    return {};
}

[[nodiscard]] constexpr bool is_pair_target(target_kind t) noexcept {
    return t == target_kind::dims_pair || t == target_kind::pairs_range;
}

/// Whether dimension d gets a default subspace name (`d<d>`) from binding b.
[[nodiscard]] constexpr bool names_dimension(const binding& b, std::uint64_t d) noexcept {
    const std::uint64_t lo = b.first.value;
    switch (b.target) {
    case target_kind::dim:
    case target_kind::dims_pair: return d == lo;
    case target_kind::dims_range: return d >= lo && d <= b.second.value;
    case target_kind::pairs_range: return d >= lo && d <= b.second.value && (d - lo) % 2 == 0;
    }
    return false;
}

/// The dimension that default subspace name `n` (`d<dim>`, no leading zero) stands for, or none
/// for a name of another form.
[[nodiscard]] constexpr std::optional<std::uint64_t> default_name_dimension(std::string_view n) noexcept {
    if (n.size() < 2 || n[0] != 'd' || (n[1] == '0' && n.size() > 2)) return std::nullopt;
    for (char c : n.substr(1))
        if (!is_digit(c)) return std::nullopt;
    const integer_value d = to_integer(n.substr(1));
    if (d.overflow) return std::nullopt;
    return d.value;
}

/// Whether `name` is a default subspace name that unnamed binding b also produces.
[[nodiscard]] constexpr bool is_default_name_of(std::string_view n, const binding& b) noexcept {
    const std::optional<std::uint64_t> d = default_name_dimension(n);
    return d.has_value() && names_dimension(b, *d);
}

[[nodiscard]] constexpr bool same_subspace_name(const binding& a, const binding& b) noexcept {
    if (a.named && b.named) return a.subspace == b.subspace;
    if (a.named) return is_default_name_of(a.subspace.view(), b);
    if (b.named) return is_default_name_of(b.subspace.view(), a);
    return false; // two default names collide only on a dimension bound twice, reported before
}

[[nodiscard]] constexpr error check_target(const spec_ast& ast, std::size_t index, const check_context& ctx) noexcept {
    const binding& b = ast.bindings[index];
    const bool has_second = b.target != target_kind::dim;
    if (b.first.overflow) return {errc::bad_value, b.first.at, rule::dimension_must_fit_64_bits};
    if (has_second && b.second.overflow) return {errc::bad_value, b.second.at, rule::dimension_must_fit_64_bits};
    const std::uint64_t lo = b.first.value;
    const std::uint64_t hi = has_second ? b.second.value : lo;
    if (hi < lo) return {errc::bad_value, b.second.at, rule::last_dimension_must_not_be_below_the_first};
    if (hi >= ctx.sequence->dimensions) return {errc::dimension_out_of_range, b.at};
    const bool any_pair = ctx.sequence->every_aligned_pair;
    if (b.target == target_kind::dims_pair && !(lo % 2 == 0 && hi == lo + 1 && (any_pair || lo == 0)))
        return {errc::unaligned_pair, b.at};
    if (b.target == target_kind::pairs_range && !(lo % 2 == 0 && hi % 2 == 1 && (any_pair || hi == 1)))
        return {errc::unaligned_pair, b.at};
    for (std::size_t k = 0; k < index; ++k) {
        const binding& o = ast.bindings[k];
        const std::uint64_t olo = o.first.value;
        const std::uint64_t ohi = o.target == target_kind::dim ? olo : o.second.value;
        if (lo <= ohi && olo <= hi) return {errc::dimension_bound_twice, b.at};
    }
    return {};
}

template <class Rules>
[[nodiscard]] constexpr error check_binding(const spec_ast& ast, std::size_t index, const check_context& ctx) noexcept {
    const binding& b = ast.bindings[index];
    if (const error e = check_target(ast, index, ctx)) return e;
    if (const error e = check_element<Rules>(ast, b.root, nullptr)) return e;
    const element_info& info = *find_element<Rules>(ast.elements[b.root].kind.view());
    const bool pair = is_pair_target(b.target);
    if ((pair && info.binding == binds::dim) || (!pair && info.binding == binds::pair))
        return {errc::binding_kind_mismatch, b.at};
    if (b.named && b.subspace.view() == "film") return {errc::reserved_subspace, b.subspace_at};
    for (std::size_t k = 0; k < index; ++k)
        if (same_subspace_name(ast.bindings[k], b)) return {errc::duplicate_subspace, b.named ? b.subspace_at : b.at};
    if (!holds_bit_budget<Rules>(ast, b.root, info, ctx)) return {errc::bit_budget_exceeded, b.at};
    return Rules::check(ast, index, ctx);
}

} // namespace detail

/// The first semantic error of a syntactically valid spec. `spp` (0: the spec's own) replaces the
/// spec's spp, as a sampler constructed with another spp does, so the bit budget is re-checked;
/// an invalid replacement is errc::bad_value at {0, 0}.
template <class Rules>
[[nodiscard]] constexpr error check(const spec_ast& ast, std::uint64_t spp = 0) noexcept {
    if (is_cpp_keyword(ast.sampler.view())) return {errc::keyword_sampler_name, ast.sampler_at};
    if (is_reserved_cpp_name(ast.sampler.view())) return {errc::reserved_sampler_name, ast.sampler_at};
    for (std::size_t i = 0; i < ast.setting_count; ++i) {
        const setting& s = ast.settings[i];
        const parameter_info* info = find_by_name(settings, s.key.view());
        if (!info) return {errc::unknown_setting, s.at};
        for (std::size_t k = 0; k < i; ++k)
            if (ast.settings[k].key == s.key) return {errc::duplicate_setting, s.at};
        if (!detail::value_fits(*info, s.val)) return detail::bad_value_of(*info, s.val.at);
    }
    check_context ctx;
    if (const value* v = detail::setting_value(ast, "sequence")) ctx.sequence = find_by_name(sequences, v->word.view());
    if (const value* v = detail::setting_value(ast, "spp")) ctx.spp = v->integer.value;
    if (spp != 0) {
        if (!detail::allowed_spp(spp)) return {errc::bad_value, {}};
        ctx.spp = spp;
    }
    ctx.m = static_cast<unsigned>(std::countr_zero(ctx.spp));
    for (std::size_t i = 0; i < ast.binding_count; ++i)
        if (const error e = detail::check_binding<Rules>(ast, i, ctx)) return e;
    return {};
}

} // namespace nile::spec
