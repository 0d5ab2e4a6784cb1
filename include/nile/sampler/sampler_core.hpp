// What the typed and the dynamic sampler share, so that both compute every value the same way:
// the Z-index, the sequence, the seeds, the film and the evaluation of one element of a binding.
#pragma once

#include "nile/core/hash.hpp"
#include "nile/element/element.hpp"
#include "nile/pixel/film.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/sampler/layout.hpp"
#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/check.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace nile {

/// A design sample count that replaces the spec's spp (the bit budget is re-checked).
struct samples_per_pixel {
    std::uint64_t value;
};

/// The error that spp, replacing the spec's own, causes under `Rules` (the bit budget re-checked),
/// or none when spp is the spec's. What a sampler constructed with spp reports, for callers (the
/// nile tool) that want to report it first, with the spec's file.
template <class Rules = spec::static_order_unchecked>
constexpr spec::error spp_override_error(const spec::spec_ast& ast, std::uint64_t spp) noexcept {
    return spp == settings_of(ast).spp ? spec::error{} : spec::check<Rules>(ast, spp);
}

class sampler_core {
public:
    /// Throws std::invalid_argument when spp is not a valid design spp or, differing from the
    /// spec's own, breaks the spec's bit budget under `Rules` (the typed sampler's rules know its
    /// bound user elements).
    template <class Rules = spec::static_order_unchecked>
    sampler_core(const spec::spec_ast& ast, image img, std::uint64_t seed, std::uint64_t spp, Rules = {})
        : zindex_{img, rechecked_spp<Rules>(ast, spp), seed, settings_of(ast).pixels},
          seed_key_{seed_key(seed)}, film_seed_{film_seed(seed)}, sequence_{settings_of(ast).sequence} {}

    const zindex& indexer() const noexcept { return zindex_; }
    std::uint64_t seed() const noexcept { return zindex_.seed(); }

    value2 film(std::uint64_t s, std::uint64_t n) const noexcept {
        const int m = zindex_.log2_spp();
        const film_fixed f = film_position(s & low_mask(m), m, film_jitter_key(film_seed_, n));
        return to_value(fixed2{f.x, f.y});
    }

    /// Element i of binding b, at composite index n; Pair: b binds aligned pairs.
    template <bool Pair, class Element>
    auto evaluate(const Element& element, const spec::binding& b, std::size_t i, std::uint64_t n) const {
        const std::uint64_t d = element_dimension(b, i);
        const element_context context{zindex_.log2_spp(), dimension_seed(seed_key_, d)};
        if constexpr (Pair)
            return to_value(element.sample(sequence_value(n, d), sequence_value(n, d + 1), context));
        else
            return to_value(element.sample(sequence_value(n, d), context));
    }

private:
    template <class Rules>
    static std::uint64_t rechecked_spp(const spec::spec_ast& ast, std::uint64_t spp) {
        (void)checked_log2_spp(spp);
        if (const spec::error e = spp_override_error<Rules>(ast, spp))
            throw std::invalid_argument("nile: spp " + std::to_string(spp) + " does not fit this spec: " +
                                        std::string{spec::message(e.code)} + " (line " +
                                        std::to_string(e.at.line) + ", column " +
                                        std::to_string(e.at.column) + ")");
        return spp;
    }

    std::uint32_t sequence_value(std::uint64_t n, std::uint64_t dim) const noexcept {
        const int d = static_cast<int>(dim);
        return sequence_ == sequence_kind::sz ? sz_sample(n, d) : sobol_sample(n, d);
    }

    zindex zindex_;
    std::uint64_t seed_key_;  // seed_key(seed): each get's seed is one mix away
    std::uint64_t film_seed_; // film_seed(seed)
    sequence_kind sequence_;
};

} // namespace nile
