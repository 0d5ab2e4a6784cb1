// `nile check --lint` (DESIGN §3 "Column sharing in SZ", §8): the pairs of subspaces whose
// dimensions form a poor 2D net, read from the generator matrices of the spec's sequence.
#pragma once

#include "nile/spec/ast.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace nile::runtime {

/// One finding, positioned at the start of the binding that holds the larger dimension.
struct lint_warning {
    spec::location at;
    std::string message;
    std::string lower, higher; // the labels of the two subspaces, the one on the lower dimension first
};

/// The lint's rule: a pair of dimensions with t-value `t` at 2^m points is a poor 2D net when
/// t ≥ m/2, where its finest elementary intervals hold 2^t ≥ √N of the N = 2^m points each.
[[nodiscard]] constexpr bool poor_pair(int t, int m) noexcept {
    return 2 * t >= m;
}

/// The m at which the lint judges a pair of dimensions: log2 of the spec's spp, and at least 8,
/// since a renderer also meets the first 256 samples of a pixel at low spp (and SZ's cross-band
/// pairs are at their worst there, t = 7).
[[nodiscard]] int lint_m(const spec::spec_ast& ast);

/// Every two subspaces of a checked spec, one dimension of each, whose pair of dimensions has
/// t ≥ m/2 at 2^m points (m = lint_m), naming both subspaces, the dimensions and t; in source
/// order. Two dimensions of one pair element are one subspace and never listed.
[[nodiscard]] std::vector<lint_warning> lint_spec(const spec::spec_ast& ast);

/// The warnings as compiler-style diagnostics (`FILE:LINE:COL: warning: ...`, source line, caret).
[[nodiscard]] std::string format_lint(std::string_view file, std::string_view text, const spec::spec_ast& ast);

} // namespace nile::runtime
