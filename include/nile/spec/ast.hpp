// The spec AST shared by both front ends (the constexpr parser and the Spirit X3 parser): flat,
// capacity-bounded arrays with parent indices and a source location on every node, so it is a
// structural type, usable as a constexpr value and as a template argument.
#pragma once

#include "nile/spec/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace nile::spec {

/// How large a spec the AST holds; a larger one is errc::capacity_exceeded.
struct capacity {
    static constexpr std::size_t name_length = 32;
    static constexpr std::size_t settings = 16;
    static constexpr std::size_t bindings = 64;
    static constexpr std::size_t elements = 128;
    static constexpr std::size_t params = 64;
    /// How deep elements nest: a binding's element is level 1, its providers level 2, and so on.
    /// Both parsers recurse once per level and stop at the first element past it, so this bounds
    /// their stack whatever the input (ast_builder::open_element). Real specs nest two or three
    /// levels. The smallest thread stacks that parse 16 levels (gcc 12, measured): X3 67 KiB,
    /// the constexpr parser at run time 67 KiB, load_text 96 KiB in a release build; 113, 115
    /// and 142 KiB under ASan + UBSan, whose frames cost 2 to 5 KiB a level. So a 256 KiB stack
    /// holds the limit in every build, and twice the limit would not leave it that margin.
    static constexpr std::size_t nesting = 16;
};

/// An identifier, stored inline.
struct name {
    char text[capacity::name_length]{};
    std::uint8_t size = 0;

    [[nodiscard]] constexpr std::string_view view() const noexcept { return {text, size}; }
    friend constexpr bool operator==(const name&, const name&) = default;
};

/// An integer literal: the semantic checks report an overflowed one as a bad value.
struct number {
    std::uint64_t value = 0;
    bool overflow = false;
    location at{};
    friend constexpr bool operator==(const number&, const number&) = default;
};

enum class value_kind : std::uint8_t { none, integer, identifier };

/// The value of a setting or parameter: an integer or an identifier.
struct value {
    value_kind kind = value_kind::none;
    number integer{};
    name word{};
    location at{};
    friend constexpr bool operator==(const value&, const value&) = default;
};

/// `name value;` inside the sampler.
struct setting {
    name key{};
    location at{};
    value val{};
    friend constexpr bool operator==(const setting&, const setting&) = default;
};

/// `name = value` inside an element's parentheses.
struct param {
    name key{};
    location at{};
    value val{};
    friend constexpr bool operator==(const param&, const param&) = default;
};

inline constexpr std::uint16_t no_parent = 0xffff;

/// An element: either the one a binding names (parent == no_parent) or a provider nested in its
/// parent's braces under a role. Elements are stored in source order (pre-order), so a node's
/// providers follow it; its parameters are params[first_param, first_param + param_count).
struct element {
    name kind{};
    location at{};
    std::uint16_t parent = no_parent;
    name role{};
    location role_at{};
    std::uint16_t first_param = 0;
    std::uint16_t param_count = 0;
    friend constexpr bool operator==(const element&, const element&) = default;
};

enum class target_kind : std::uint8_t {
    dim,        // dim a
    dims_pair,  // dims a, b
    dims_range, // dims a..b: one element per dimension
    pairs_range // pairs a..b: one pair element per aligned pair
};

/// `target = element [as name];`. `at` is the binding's first token; `second` is unused for dim.
struct binding {
    target_kind target = target_kind::dim;
    location at{};
    number first{};
    number second{};
    std::uint16_t root = 0; // index of the bound element
    bool named = false;
    name subspace{};
    location subspace_at{};
    friend constexpr bool operator==(const binding&, const binding&) = default;
};

struct spec_ast {
    name sampler{};
    location sampler_at{};
    setting settings[capacity::settings]{};
    binding bindings[capacity::bindings]{};
    element elements[capacity::elements]{};
    param params[capacity::params]{};
    std::uint16_t setting_count = 0;
    std::uint16_t binding_count = 0;
    std::uint16_t element_count = 0;
    std::uint16_t param_count = 0;
    error err{}; // the first error; the rest of the AST is meaningful only when there is none

    [[nodiscard]] constexpr bool ok() const noexcept { return !err; }
    friend constexpr bool operator==(const spec_ast&, const spec_ast&) = default;
};

} // namespace nile::spec
