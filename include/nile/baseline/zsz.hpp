// Baseline "zsz": Z-indexed SZ without elements. One global Z-index feeds every SZ dimension, and
// each dimension gets a global fast Owen scramble (which keeps every net property), so each pixel
// receives an aligned block: its pairs (2j, 2j+1) are (0,m,2)-nets. Its film is the NILE samplers'
// (pixel/film.hpp), so the two differ only in what lies past the film.
#pragma once

#include "nile/baseline/baseline.hpp"
#include "nile/core/hash.hpp"
#include "nile/pixel/film.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/scramble/fast_owen.hpp"
#include "nile/sequence/sz.hpp"

namespace nile {

class zsz_baseline {
public:
    zsz_baseline(image img, std::uint64_t spp, std::uint64_t seed)
        : zindex_{img, spp, seed}, seed_key_{seed_key(seed)}, film_seed_{film_seed(seed)} {}

    int max_dimensions() const noexcept { return sz_dimensions; }

    std::uint32_t value(std::uint32_t x, std::uint32_t y, std::uint64_t s, int d) const {
        check_baseline_dimension(d, max_dimensions());
        const fast_owen_scrambler scramble{
            static_cast<std::uint32_t>(dimension_seed(seed_key_, static_cast<std::uint64_t>(d)))};
        return scramble(sz_sample(zindex_.index(x, y, s), d));
    }

    film_fixed film(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        const std::uint64_t n = zindex_.index(x, y, s);
        const int m = zindex_.log2_spp();
        return film_position(s & low_mask(m), m, film_net_key(film_seed_, n >> m));
    }

private:
    zindex zindex_;
    std::uint64_t seed_key_;  // seed_key(seed): each value's Owen seed is one mix away
    std::uint64_t film_seed_; // film_seed(seed)
};

} // namespace nile
