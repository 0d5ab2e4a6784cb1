// The lint of DESIGN §3: t-values of the spec's dimension pairs, from the sequence's matrices.
#include "nile/runtime/spec_lint.hpp"

#include "nile/core/gf2_pair_t_value.hpp"
#include "nile/element/catalogue.hpp"
#include "nile/runtime/spec_file.hpp"
#include "nile/sampler/compile.hpp"
#include "nile/sampler/subspace_list.hpp"
#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace nile::runtime {

namespace {

struct placed_subspace {
    std::string label;
    spec::location at;               // its binding's start, where its warnings go
    std::vector<std::uint64_t> dims; // one, or two for a pair element
};

std::vector<placed_subspace> placed_subspaces(const sampler_plan& plan) {
    std::vector<placed_subspace> out;
    for (const subspace_entry& s : list_subspaces(plan)) {
        const plan_binding& b = plan.bindings[static_cast<std::size_t>(s.binding)];
        const std::uint64_t first = b.facts.dimension(s.index);
        std::vector<std::uint64_t> dims{first};
        if (s.pair) dims.push_back(first + 1);
        out.push_back({s.label, b.at, std::move(dims)});
    }
    return out;
}

} // namespace

int lint_m(const spec::spec_ast& ast) {
    return std::max(std::countr_zero(settings_of(ast).spp), 8);
}

std::vector<lint_warning> lint_spec(const spec::spec_ast& ast) {
    const bool sobol = settings_of(ast).sequence == sequence_kind::sobol;
    const auto matrix = [sobol](std::uint64_t d) -> const gf2_matrix64& {
        return sobol ? sobol_matrix(static_cast<int>(d)) : sz_matrix(static_cast<int>(d));
    };
    const auto named = [sobol](const placed_subspace& s, std::uint64_t d) {
        return "'" + s.label + "' (" + (sobol ? "Sobol'" : "SZ") + " dimension " + std::to_string(d) + ")";
    };
    const int m = lint_m(ast);
    const std::vector<placed_subspace> subspaces = placed_subspaces(compile<catalogue_rules>(ast));
    std::vector<lint_warning> out;
    for (std::size_t i = 0; i < subspaces.size(); ++i)
        for (std::size_t j = i + 1; j < subspaces.size(); ++j) {
            // The worst pair of dimensions, one of each subspace (four pairs for two pair elements).
            int t = -1;
            std::uint64_t di = 0, dj = 0;
            for (const std::uint64_t a : subspaces[i].dims)
                for (const std::uint64_t b : subspaces[j].dims)
                    if (const int pair_t = gf2_pair_t_value(matrix(a), matrix(b), m); pair_t > t) {
                        t = pair_t;
                        di = a;
                        dj = b;
                    }
            if (!poor_pair(t, m)) continue;
            const bool i_lower = di < dj;
            const placed_subspace& lower = i_lower ? subspaces[i] : subspaces[j];
            const placed_subspace& higher = i_lower ? subspaces[j] : subspaces[i];
            out.push_back({higher.at,
                           "subspaces " + named(lower, std::min(di, dj)) + " and " + named(higher, std::max(di, dj)) +
                               " form a 2D net with t = " + std::to_string(t) + " at m = " + std::to_string(m),
                           lower.label, higher.label});
        }
    std::stable_sort(out.begin(), out.end(), [](const lint_warning& x, const lint_warning& y) {
        return x.at.line != y.at.line ? x.at.line < y.at.line : x.at.column < y.at.column;
    });
    return out;
}

std::string format_lint(std::string_view file, std::string_view text, const spec::spec_ast& ast) {
    std::string out;
    for (const lint_warning& w : lint_spec(ast))
        out += format_diagnostic(file, text, w.at, w.message, severity::warning);
    return out;
}

} // namespace nile::runtime
