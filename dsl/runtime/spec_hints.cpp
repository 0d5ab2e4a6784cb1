// Hints for the run-time front end's messages (spec_hints.hpp). Every list comes from the
// registry the checks read, so a hint cannot name a setting, element or parameter the checks
// reject.
#include "nile/runtime/spec_hints.hpp"

#include "nile/element/catalogue.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/errors.hpp"
#include "nile/spec/registry.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace nile::runtime {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    // Three rows of the dynamic programme: the swap of two adjacent letters looks two back.
    std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                row[j] = std::min(row[j], before[j - 2] + 1);
        }
        std::swap(before, previous);
        std::swap(previous, row);
    }
    return previous[b.size()];
}

namespace {

/// " 'given': did you mean 'nearest'? (what: a, b, c)": the nearest name only when it is close
/// (at most a third of the longer name's letters differ); the list unless `what` is empty (the
/// message lists them already).
std::string names_hint(std::string_view given, std::string_view what, const std::vector<std::string_view>& names) {
    std::string out = " '" + std::string{given} + "'";
    std::string_view nearest;
    std::size_t best = ~std::size_t{0};
    for (const std::string_view n : names)
        if (const std::size_t d = edit_distance(given, n); d < best) best = d, nearest = n;
    if (!nearest.empty() && 3 * best <= std::max(given.size(), nearest.size()))
        out += ": did you mean '" + std::string{nearest} + "'?";
    if (what.empty()) return out;
    out += " (" + std::string{what} + ":";
    for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? " " : ", ") + std::string{names[i]};
    return out + ")";
}

template <class Table>
std::vector<std::string_view> names_of(const Table& table) {
    std::vector<std::string_view> out;
    for (const auto& e : table) out.push_back(e.name);
    return out;
}

std::vector<std::string_view> parameter_names(const spec::element_info& e) {
    std::vector<std::string_view> out;
    for (std::size_t i = 0; i < e.param_count; ++i) out.push_back(e.params[i].name);
    return out;
}

/// "a power of two in [1, 1048576]", "one of sz, sobol".
std::string allowed(const spec::parameter_info& p) {
    if (p.type == spec::value_type::choice) {
        std::string out = "one of";
        for (std::size_t i = 0; i < std::size(p.choices) && !p.choices[i].empty(); ++i)
            out += (i == 0 ? " " : ", ") + std::string{p.choices[i]};
        return out;
    }
    const char* kind = p.type == spec::value_type::power_of_two    ? "a power of two"
                       : p.type == spec::value_type::power_of_four ? "a power of four"
                                                                   : "an integer";
    return std::string{kind} + " in [" + std::to_string(p.min) + ", " + std::to_string(p.max) + "]";
}

const spec::element_info* catalogue_entry(const spec::element& e) {
    return catalogue_rules::find_element(e.kind.view());
}

/// A parameter of the spec and the element it belongs to.
struct parameter_site {
    const spec::element* owner = nullptr;
    const spec::param* param = nullptr;

    /// The owner's catalogue entry; null where there is no parameter or no catalogue element.
    const spec::element_info* info() const { return owner != nullptr ? catalogue_entry(*owner) : nullptr; }
};

/// The first parameter `is_it` accepts, with its element; none when no parameter is.
template <class Predicate>
parameter_site parameter_where(const spec::spec_ast& ast, Predicate is_it) {
    for (std::size_t i = 0; i < ast.element_count; ++i) {
        const spec::element& e = ast.elements[i];
        for (std::size_t k = e.first_param; k < e.first_param + e.param_count; ++k)
            if (is_it(ast.params[k])) return {&e, &ast.params[k]};
    }
    return {};
}

/// What a syntax error's statement was, where the parse got far enough to know it: " 'spp'" after
/// "expected ';' after the setting", " of 'lens'" (or of its element, unnamed) after "... the
/// binding". The statement is the last one the AST holds, unless the AST was full before it.
std::string syntax_hint(const spec::spec_ast& ast) {
    switch (ast.err.broken) {
    case spec::rule::expected_semicolon_after_setting:
        if (ast.setting_count == 0 || ast.setting_count == spec::capacity::settings) return "";
        return " '" + std::string{ast.settings[ast.setting_count - 1].key.view()} + "'";
    case spec::rule::expected_semicolon_after_binding: {
        if (ast.binding_count == 0 || ast.binding_count == spec::capacity::bindings) return "";
        const spec::binding& b = ast.bindings[ast.binding_count - 1];
        if (b.named) return " of '" + std::string{b.subspace.view()} + "'";
        if (b.root >= ast.element_count) return "";
        return " of '" + std::string{ast.elements[b.root].kind.view()} + "'";
    }
    default: return "";
    }
}

/// The hint for ast.err, or "" when its position names nothing the registry describes.
std::string hint(const spec::spec_ast& ast) {
    const spec::location at = ast.err.at;
    switch (ast.err.code) {
    case spec::errc::unknown_setting:
        for (std::size_t i = 0; i < ast.setting_count; ++i)
            if (ast.settings[i].at == at)
                return names_hint(ast.settings[i].key.view(), "settings", names_of(spec::settings));
        return "";
    case spec::errc::unknown_element:
        for (std::size_t i = 0; i < ast.element_count; ++i)
            if (ast.elements[i].at == at)
                return names_hint(ast.elements[i].kind.view(), "elements", names_of(catalogue_rules::elements));
        return "";
    case spec::errc::unknown_role:
        for (std::size_t i = 0; i < ast.element_count; ++i)
            if (ast.elements[i].role_at == at)
                return names_hint(ast.elements[i].role.view(), "",
                                  {std::begin(spec::role_names), std::end(spec::role_names)});
        return "";
    case spec::errc::unknown_parameter: {
        const parameter_site site = parameter_where(ast, [&](const spec::param& p) { return p.at == at; });
        const spec::element_info* info = site.info();
        if (info == nullptr) return "";
        const std::string given{site.param->key.view()}, kind{site.owner->kind.view()};
        if (info->param_count == 0) return " '" + given + "' (" + kind + " takes no parameters)";
        return names_hint(given, "parameters of " + kind, parameter_names(*info));
    }
    case spec::errc::bad_value: {
        const spec::detail::value_site site = spec::detail::value_site_at<catalogue_rules>(ast, at);
        if (site.param == nullptr) return "";
        const std::string of = site.element.empty() ? "" : " of " + std::string{site.element};
        return ": " + std::string{site.param->name} + of + " is " + allowed(*site.param);
    }
    case spec::errc::syntax_error: return syntax_hint(ast);
    default: return "";
    }
}

} // namespace

std::string describe_error(const spec::spec_ast& ast) {
    const std::string h = hint(ast);
    // A bad value's hint names the range itself, more exactly than the rule's words.
    if (ast.err.code == spec::errc::bad_value && !h.empty()) return std::string{spec::message(ast.err.code)} + h;
    return std::string{ast.err.message()} + h;
}

} // namespace nile::runtime
