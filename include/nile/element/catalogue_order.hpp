// The static-interval-order hook of the spec checks (spec/check.hpp) for the element catalogue:
// each catalogue name maps to its element type's first_order_violation (static_order.hpp), so the
// constexpr parser, the X3 parser and `nile check` reject a violating element at its name token.
#pragma once

#include "nile/element/bn.hpp"
#include "nile/element/cmj.hpp"
#include "nile/element/disc.hpp"
#include "nile/element/jg.hpp"
#include "nile/element/o2.hpp"
#include "nile/element/raw.hpp"
#include "nile/element/sobol2.hpp"
#include "nile/element/start.hpp"
#include "nile/element/start1.hpp"
#include "nile/element/triangle.hpp"
#include "nile/element/whitenet.hpp"
#include "nile/element/static_order.hpp"
#include "nile/spec/check.hpp"

#include <cstddef>
#include <string_view>

namespace nile {

struct catalogue_order {
    struct entry {
        std::string_view name;
        int first_violation;
    };
    /// Every catalogue element (templates with their default providers: providers are by
    /// construction, so they do not change the verdict).
    static constexpr entry entries[] = {
        {"raw", first_order_violation<element::raw>()},
        {"start1", first_order_violation<element::start1>()},
        {"start", first_order_violation<element::start>()},
        {"jg", first_order_violation<element::jg<>>()},
        {"cmj", first_order_violation<element::cmj<>>()},
        {"bn", first_order_violation<element::bn<>>()},
        {"whitenet", first_order_violation<element::whitenet<>>()},
        {"triangle", first_order_violation<element::triangle<>>()},
        {"disc", first_order_violation<element::disc<>>()},
        {"o2", first_order_violation<element::o2>()},
        {"sobol2", first_order_violation<element::sobol2>()},
    };

    static constexpr int first_violation(std::string_view name) noexcept {
        for (const entry& e : entries)
            if (e.name == name) return e.first_violation;
        return 0;
    }

    /// The binding's element and its providers (stored after it in pre-order, up to the next
    /// binding's element): the first of them that breaks static order, at its name token.
    static constexpr spec::error check(const spec::spec_ast& ast, std::size_t binding,
                                       const spec::check_context&) noexcept {
        const std::size_t root = ast.bindings[binding].root;
        const auto in_binding = [&](std::size_t i) { return i == root || ast.elements[i].parent != spec::no_parent; };
        for (std::size_t i = root; i < ast.element_count && in_binding(i); ++i)
            if (first_violation(ast.elements[i].kind.view()) != 0)
                return {spec::errc::static_order_violation, ast.elements[i].at};
        return {};
    }
};

} // namespace nile
