// Baseline "zsobol" (pbrt-v4's ZSobolSampler, Ahmed & Wonka's Z sampler with hashing): every 2D
// request reads Sobol' dimensions (0, 1) at a Morton-plus-sample index whose base-4 digits are
// Owen-scrambled anew for each request, then fast-Owen scrambled with a per-request global seed.
// The film position is request 0. Here the digit scramble is the Z-indexing unit's, keyed per
// request, with its level-separated node keys.
#pragma once

#include "nile/baseline/baseline.hpp"
#include "nile/baseline/sobol_pair.hpp"
#include "nile/core/hash.hpp"
#include "nile/pixel/zindex.hpp"

#include <limits>

namespace nile {

class zsobol_baseline {
public:
    zsobol_baseline(image img, std::uint64_t spp, std::uint64_t seed) : image_{img}, spp_{spp}, seed_{seed} {
        (void)checked_log2_spp(spp);
    }

    int max_dimensions() const noexcept { return std::numeric_limits<int>::max(); }

    std::uint32_t value(std::uint32_t x, std::uint32_t y, std::uint64_t s, int d) const {
        check_baseline_dimension(d, max_dimensions());
        const std::uint64_t request = static_cast<std::uint64_t>(d / 2) + 1;
        return scrambled_sobol_pair(request_index(x, y, s, request), (d & 1), request_seed(request));
    }

    film_fixed film(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        return scrambled_sobol_pair(request_index(x, y, s, 0), request_seed(0));
    }

private:
    std::uint64_t request_seed(std::uint64_t request) const noexcept { return hash_words({seed_, request, 1}); }
    std::uint64_t request_index(std::uint32_t x, std::uint32_t y, std::uint64_t s, std::uint64_t request) const {
        return zindex{image_, spp_, hash_words({seed_, request, 0})}.index(x, y, s);
    }

    image image_;
    std::uint64_t spp_;
    std::uint64_t seed_;
};

} // namespace nile
