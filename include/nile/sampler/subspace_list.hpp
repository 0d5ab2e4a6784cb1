// Every subspace of a spec, as the entries a tool reads them by (subspace.hpp).
#pragma once

#include "nile/sampler/layout.hpp"
#include "nile/sampler/subspace.hpp"
#include "nile/spec/ast.hpp"

#include <cstddef>
#include <vector>

namespace nile {

/// Every subspace of a spec in binding order, arrays element by element.
inline std::vector<subspace_entry> list_subspaces(const spec::spec_ast& ast) {
    std::vector<subspace_entry> out;
    for (std::size_t i = 0; i < ast.binding_count; ++i) {
        const spec::binding& b = ast.bindings[i];
        for (std::size_t k = 0; k < element_count(b); ++k)
            out.push_back({subspace_label(b, k), static_cast<int>(i), k, spec::detail::is_pair_target(b.target),
                           binding_digest(ast, b)});
    }
    return out;
}

} // namespace nile
