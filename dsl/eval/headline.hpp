// The headline of `nile eval`'s report: who wins where. Measurements are RMSE ± standard error
// over seeds; two of them tie when they differ by at most one standard error of their difference,
// and ties are named as ties, in the headline and in every ranking, never ordered by noise.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace nile::eval {

/// One sampler's RMSE at one spp, with its standard error over seeds.
struct measurement {
    std::string sampler;
    double rmse = 0, standard_error = 0;
};

/// Whether a and b differ by at most one standard error of their difference.
inline bool tied(const measurement& a, const measurement& b) noexcept {
    return std::abs(a.rmse - b.rmse) <= std::hypot(a.standard_error, b.standard_error);
}

/// The measurements from lowest RMSE up, in groups: each group is the lowest one left and every
/// other one left that ties with it.
inline std::vector<std::vector<measurement>> ranked_with_ties(std::vector<measurement> all) {
    std::stable_sort(all.begin(), all.end(),
                     [](const measurement& a, const measurement& b) { return a.rmse < b.rmse; });
    std::vector<std::vector<measurement>> groups;
    for (const measurement& m : all) {
        if (groups.empty() || !tied(groups.back().front(), m)) groups.emplace_back();
        groups.back().push_back(m);
    }
    return groups;
}

/// A group's samplers joined by " = " (a tie), e.g. "nile-o2 = nile-cmj".
inline std::string tie_text(const std::vector<measurement>& group) {
    std::string out;
    for (const measurement& m : group) out += (out.empty() ? "" : " = ") + m.sampler;
    return out;
}

/// A ranking as text: groups in order, separated by ", ", each a tie_text.
inline std::string ranking_text(const std::vector<std::vector<measurement>>& groups) {
    std::string out;
    for (const auto& g : groups) out += (out.empty() ? "" : ", ") + tie_text(g);
    return out;
}

/// The best of the NILE configurations against the best of the baselines at one spp.
struct comparison {
    std::vector<measurement> nile, baseline; // each side's best, with what ties with it
    enum class verdict { nile_lower, tie, baseline_lower } outcome = verdict::tie;
    double ratio() const noexcept { return nile.front().rmse / baseline.front().rmse; }
};

/// Both sides must be non-empty.
inline comparison compare_best(const std::vector<measurement>& nile, const std::vector<measurement>& baselines) {
    comparison out{ranked_with_ties(nile).front(), ranked_with_ties(baselines).front()};
    const measurement& a = out.nile.front();
    const measurement& b = out.baseline.front();
    out.outcome = tied(a, b)        ? comparison::verdict::tie
                  : a.rmse < b.rmse ? comparison::verdict::nile_lower
                                    : comparison::verdict::baseline_lower;
    return out;
}

} // namespace nile::eval
