// WhiteNets (DESIGN §4; paper §4.7, notes/elements.md §4 and §8): random dyadic (0,m,2)-nets from
// Netshuffle flag vectors, served as a NILE element.
//
// A dyadic net of 2^m points at m-bit resolution is fixed by m flag vectors of 2^(m−1) bits
// (Ahmed and Wonka 2021): in stratification k (2^(m−k) columns × 2^k rows) the cells pair up with
// their horizontal neighbour, the two points of a pair lie in diagonally opposite quadrants of the
// pair's block, and the flag is which diagonal. Read from a point's square cell (k = m/2), each
// flag of a lower stratification fixes one more x bit and each flag of a higher one one more y
// bit, so a single point costs m flags, never the whole net; every flag vector gives a net
// because each step is a bijection between the cells of neighbouring stratifications.
//
// Digits of V: the first m bits (the order digits at spp = points) pick the point's square cell in
// quad-tree order; design digit j = 1..m/2 is a pair of complement bits applied to flag vectors
// m/2 − j (the x bit at level m/2 + j) and m/2 − 1 + j (the y bit), which picks the net of the
// netset of Eq. (18). Given the cell and digits 1..j−1, those two flags decide exactly the
// level-(m/2 + j) quadrant, so the complement bits move the point to each sub-quadrant once: static
// order holds below the net's resolution too, and the 2^m nets partition the 2^m × 2^m grid. The
// digits after the 2m design bits come from the jitter provider, keyed by the full prefix.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/element/element.hpp"
#include "nile/element/start.hpp"

#include <cstdint>
#include <stdexcept>

namespace nile::element {

/// The point (x, y), m-bit integers, of the dyadic net whose flags are flag(k, block), that lies in
/// the stratification-k0 cell (x >> k0, y >> (m − k0)) = (x_top, y_top). Stratification k's
/// blocks (a pair of cells) are numbered (y >> (m − k)) · 2^(m−k−1) + (x >> (k + 1)), and the flag
/// is the XOR of the x and y bits that tell the pair's two quadrants apart.
template <class Flag>
constexpr void dyadic_net_point(int m, int k0, std::uint32_t& x, std::uint32_t& y, Flag flag) noexcept {
    // x, y hold the cell (x_top, y_top) on entry; widen them to m bits.
    x <<= k0;
    y <<= m - k0;
    for (int k = k0; k > 0; --k) { // stratification k−1: learn x bit k−1 from y bit m−k
        const std::uint32_t block = ((y >> (m - k + 1)) << (m - k)) | (x >> k);
        x |= (((y >> (m - k)) & 1u) ^ flag(k - 1, block)) << (k - 1);
    }
    for (int k = k0; k < m; ++k) { // stratification k: learn y bit m−k−1 from x bit k
        const std::uint32_t block = ((y >> (m - k)) << (m - k - 1)) | (x >> (k + 1));
        y |= (((x >> k) & 1u) ^ flag(k, block)) << (m - k - 1);
    }
}

namespace detail {
/// The spec parameter: the net's size, by default the sampler's spp, at most 4^8 (a
/// namespace-scope constant, as bn_resolution).
inline constexpr spec::parameter_info whitenet_points{
    "points", spec::value_type::power_of_four, 1, std::uint64_t{1} << 16, 0, true, {}};
} // namespace detail

/// `points` (a power of 4 up to 4^8, the largest net whose order and design digits fit V's 32
/// bits; 0 = the design spp, rounded up to a power of 4 and capped there) and `seed` (which, with
/// the element's own seed, keys the flags) are the spec parameters. `Log2Points`, when not −1,
/// is log2_points as a constant of the type (with_log2_points).
template <digit_map Jitter = default_provider, int Log2Points = -1>
class whitenet {
public:
    static constexpr int digit_base = 4;
    static constexpr order_proof order = order_proof::by_construction;
    static constexpr spec::element_declaration spec_entry{.name = "whitenet",
                                                          .role_mask = spec::roles({spec::role::jitter}),
                                                          .params = {detail::whitenet_points, spec::seed_parameter},
                                                          .param_count = 2,
                                                          .design = spec::design_rule::log4_of_param};
    template <class J>
    using with_providers = whitenet<J, Log2Points>;

    constexpr explicit whitenet(std::uint32_t points = 0, std::uint64_t seed = 0, Jitter jitter = {})
        : points_{points}, seed_{seed}, jitter_{jitter} {
        if (points != 0 &&
            (!is_power_of_two(points) || log2_floor(points) % 2 != 0 || points > detail::whitenet_points.max))
            throw std::invalid_argument("nile: whitenet points must be a power of 4 up to 65536");
    }

    constexpr std::uint32_t points() const noexcept { return points_; }
    constexpr std::uint64_t seed() const noexcept { return seed_; }

    /// log2 of the net's size under context c: m, even, in [0, 16].
    constexpr int log2_points(const element_context& c) const noexcept {
        if constexpr (Log2Points >= 0) return Log2Points;
        if (points_ != 0) return log2_floor(points_);
        const int m = c.log2_spp + (c.log2_spp & 1);
        return m < 16 ? m : 16;
    }

    /// The same element with m = log2_points(c) a constant of its type, for the contexts c whose
    /// log2_points is M: what a sampler built at run time evaluates (dynamic_sampler), where the
    /// net's loops over an m known only at run time cost about 140 instructions a sample more
    /// (docs/BENCHMARKS.md). The typed sampler's elements are constants already.
    template <int M>
    constexpr whitenet<Jitter, M> with_log2_points() const noexcept {
        return whitenet<Jitter, M>{points_, seed_, jitter_};
    }

    constexpr std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept {
        const int m = log2_points(c);
        const std::uint32_t jitter = jitter_.digits(v, provider_context(c, provider_role::jitter));
        return interleave(net_point(v, m, shared(v, c))) | (jitter & digit_mask(2 * m, 32));
    }

    /// The key of the flag hashes (pixel_sharing): a function of the seeds alone, so common to
    /// every sample.
    using shared_part = std::uint64_t;

    constexpr std::uint64_t shared(std::uint32_t, const element_context& c) const noexcept {
        return hash_combine(c.seed, seed_);
    }

    /// The net point's m bits per axis, then the jitter's sample below them (whose leading digits
    /// are its digit map's, so this agrees with digits()).
    constexpr fixed2 sample(std::uint32_t v, const element_context& c, std::uint64_t key) const noexcept {
        const int m = log2_points(c);
        const fixed2 fine = jitter_.sample(v, provider_context(c, provider_role::jitter));
        const fixed2 net = net_point(v, m, key);
        return with_bits_below(net, fine, m);
    }

    constexpr fixed2 sample(std::uint32_t v, const element_context& c) const noexcept {
        return sample(v, c, shared(v, c));
    }

private:
    /// The point of the net chosen by V's design digits, in V's order cell, as m-bit fractions.
    constexpr fixed2 net_point(std::uint32_t v, int m, std::uint64_t key) const noexcept {
        if (m == 0) return {0, 0};
        const int half = m / 2;
        const fixed2 cell = deinterleave(v), code = deinterleave(v << m);
        std::uint32_t x = cell.x >> (32 - half), y = cell.y >> (32 - half);
        const std::uint32_t code_x = code.x >> (32 - half), code_y = code.y >> (32 - half);
        dyadic_net_point(m, half, x, y, [&](int k, std::uint32_t block) noexcept {
            // Design digit j complements vector half − j (x) and half − 1 + j (y).
            const std::uint32_t complement = k < half ? (code_x >> k) & 1u : (code_y >> (m - 1 - k)) & 1u;
            const std::uint64_t h = mix64(key ^ ((std::uint64_t(k) << 32) | block));
            return static_cast<std::uint32_t>(h >> 63) ^ complement;
        });
        return {x << (32 - m), y << (32 - m)};
    }

    std::uint32_t points_;
    std::uint64_t seed_;
    Jitter jitter_;
};

} // namespace nile::element
