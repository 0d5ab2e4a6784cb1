// The baselines under their DESIGN §8 names, for tools that pick one at run time (nile sample
// --baseline, the evaluation harness). One std::variant; visit it to sample.
#pragma once

#include "nile/baseline/global_sobol.hpp"
#include "nile/baseline/independent.hpp"
#include "nile/baseline/padded_sobol.hpp"
#include "nile/baseline/stratified.hpp"
#include "nile/baseline/zsobol.hpp"
#include "nile/baseline/zsz.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

namespace nile {

using any_baseline = std::variant<independent_baseline, stratified_baseline, global_sobol_baseline, zsobol_baseline,
                                  padded_sobol_baseline, zsz_baseline>;

inline constexpr std::array<std::string_view, 7> baseline_names{"independent", "stratified",  "sobol", "owensobol",
                                                                "zsobol",      "paddedsobol", "zsz"};

/// Throws std::invalid_argument for an unknown name or a bad spp, like the baselines themselves.
inline any_baseline make_baseline(std::string_view name, image img, std::uint64_t spp, std::uint64_t seed) {
    if (name == "independent") {
        (void)checked_log2_spp(spp);
        return independent_baseline{img, seed};
    }
    if (name == "stratified") return stratified_baseline{img, spp, seed};
    if (name == "sobol") return global_sobol_baseline{img, spp, seed};
    if (name == "owensobol") return global_sobol_baseline{img, spp, seed, film_scramble::owen};
    if (name == "zsobol") return zsobol_baseline{img, spp, seed};
    if (name == "paddedsobol") return padded_sobol_baseline{img, spp, seed};
    if (name == "zsz") return zsz_baseline{img, spp, seed};
    std::string known;
    for (auto n : baseline_names) known += (known.empty() ? "" : ", ") + std::string{n};
    throw std::invalid_argument("nile: unknown baseline '" + std::string{name} + "' (known: " + known + ")");
}

} // namespace nile
