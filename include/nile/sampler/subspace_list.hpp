// Every subspace of a spec, as the entries a tool reads them by (subspace.hpp).
#pragma once

#include "nile/sampler/plan.hpp"
#include "nile/sampler/subspace.hpp"

#include <cstddef>
#include <vector>

namespace nile {

/// Every subspace of a plan's spec in binding order, arrays element by element.
inline std::vector<subspace_entry> list_subspaces(const sampler_plan& plan) {
    std::vector<subspace_entry> out;
    for (std::size_t i = 0; i < plan.binding_count; ++i) {
        const plan_binding& b = plan.bindings[i];
        for (std::size_t k = 0; k < b.facts.count; ++k)
            out.push_back({subspace_label(b, k), static_cast<int>(i), k, b.facts.pair, b.facts.digest});
    }
    return out;
}

} // namespace nile
