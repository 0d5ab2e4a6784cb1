// Sobol' dimensions (0, 1) at one index, each randomised by a fast base-2 Owen scramble: the
// padded (0,2)-sequence that ZSobol and padded Sobol' hand out for every 2D request.
#pragma once

#include "nile/pixel/film.hpp"
#include "nile/scramble/fast_owen.hpp"
#include "nile/sequence/sobol.hpp"

#include <cstdint>

namespace nile {

/// Coordinate `coord` (0 or 1) of the scrambled pair; the two halves of `seed` seed the two axes.
inline std::uint32_t scrambled_sobol_pair(std::uint64_t index, int coord, std::uint64_t seed) noexcept {
    const fast_owen_scrambler scramble{static_cast<std::uint32_t>(seed >> (32 * coord))};
    return scramble(sobol_sample(index, coord));
}

inline film_fixed scrambled_sobol_pair(std::uint64_t index, std::uint64_t seed) noexcept {
    return {scrambled_sobol_pair(index, 0, seed), scrambled_sobol_pair(index, 1, seed)};
}

} // namespace nile
