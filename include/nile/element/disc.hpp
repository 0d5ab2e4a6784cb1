// disc (DESIGN §4; paper §4.5; Shirley and Chiu 1997 with Franz's fix of the second wedge, the
// form of pbrt-v4's SampleUniformDiskConcentric; notes/elements.md §5.4): a square sample from the
// base element (StART or CMJ), then the concentric map, which is area-preserving and sends each
// square "ring" max(|a|, |b|) = r to the circle of radius r and each quadrant of the square to a
// quarter disc. Every square slice thus maps to a disc slice of the same area, and static interval
// order carries over.
//
// The map is computed in integer arithmetic (DESIGN §7): the only float operations are an exact
// integer conversion and a multiplication by a power of two, so there is nothing to contract and
// results do not depend on the compiler or its flags (checked: g++ 12 and clang 14, -O2 with and
// without -mfma -ffp-contract=fast, give the same bits).
#pragma once

#include "nile/element/cmj.hpp"
#include "nile/element/element.hpp"
#include "nile/element/square_map.hpp"
#include "nile/element/start.hpp"

#include <array>
#include <bit>
#include <cstdint>

namespace nile::element {

/// q / 2^63 as a float, keeping q's 24 leading significant bits (rounded toward zero).
constexpr float q63_to_float(std::uint64_t q) noexcept {
    const int width = static_cast<int>(std::bit_width(q));
    const int drop = width > 24 ? width - 24 : 0;
    const float scale = std::bit_cast<float>(static_cast<std::uint32_t>(127 + drop - 63) << 23);
    return static_cast<float>(q >> drop) * scale;
}

/// cos θ and sin(θ)/θ for θ = theta / 2^32 in [0, π/4], in units of 2^-32, each a lower bound.
///
/// Taylor series in z = θ² by Horner's rule on 64-bit products of 32-bit fractions, with the
/// coefficients 1/n! rounded to units. The omitted terms (θ^14/14!, θ^12/13!) are below 2^-35 at
/// θ = π/4. A step c − z·h floors once, its coefficient is off by at most half a unit and z (floored)
/// by less than one, and an error e in h enters damped by z < 0.62, so both values are within
/// 4 units of the truth; subtracting 8 makes them lower bounds (checked against long double in
/// tests/unit/element/disc_test.cpp).
struct cos_sinc {
    std::uint64_t cos, sinc;
};

/// 1/n! in units of 2^-32, rounded, for n in [0, 12].
inline constexpr std::array<std::uint64_t, 13> inverse_factorials_q32 = [] {
    std::array<std::uint64_t, 13> c{};
    std::uint64_t f = 1;
    for (std::uint64_t n = 0; n < c.size(); ++n) {
        f *= n == 0 ? 1 : n;
        c[n] = ((std::uint64_t{1} << 32) + f / 2) / f;
    }
    return c;
}();

constexpr cos_sinc cos_sinc_q32(std::uint64_t theta) noexcept {
    constexpr std::array<std::uint64_t, 13> c = inverse_factorials_q32; // constants, on a GPU too
    const std::uint64_t z = (theta * theta) >> 32;
    const auto step = [z](std::uint64_t coefficient, std::uint64_t h) { return coefficient - ((z * h) >> 32); };
    const std::uint64_t cos = step(c[0], step(c[2], step(c[4], step(c[6], step(c[8], step(c[10], c[12]))))));
    const std::uint64_t sinc = step(c[1], step(c[3], step(c[5], step(c[7], step(c[9], c[11])))));
    return {cos - 8, sinc - 8};
}

/// The concentric map of a square point (x, y in [0,1), fixed point) onto the unit disc. With
/// a = 2x − 1, b = 2y − 1, big = max(|a|, |b|), t = min(|a|, |b|) / big and θ = (π/4)·t: the
/// coordinate of the larger of |a|, |b| becomes big·cos θ, the other big·sin θ, each with the sign
/// of its own a or b (pbrt's two wedges, written once; ties |a| = |b| as pbrt's second wedge).
///
/// Domain: cos θ and sin θ are lower bounds of one angle's, so |p| <= big <= 1, and the float
/// conversion only shrinks the coordinates; a point has x < 0 exactly when a < 0 and x = 0 only
/// when a = 0 (and likewise y), so the image of a square quadrant never reaches a neighbouring
/// quarter disc. Precision: within 2^-28 of the exact map before the float conversion, which keeps
/// 24 significant bits.
constexpr value2 concentric_disc(fixed2 p) noexcept {
    constexpr std::uint64_t half = std::uint64_t{1} << 31;
    constexpr std::uint64_t quarter_pi = 3373259426u;              // π/4 in units of 2^-32
    const std::uint64_t a = p.x >= half ? p.x - half : half - p.x; // |a| in units of 2^-31
    const std::uint64_t b = p.y >= half ? p.y - half : half - p.y;
    const std::uint64_t big = a > b ? a : b, small = a > b ? b : a;
    if (big == 0) return {0.0f, 0.0f};
    const std::uint64_t theta = (((small << 32) / big) * quarter_pi) >> 32;
    const cos_sinc f = cos_sinc_q32(theta);
    const std::uint64_t big_theta = big * theta; // then · sinc / 2^32, exactly floored in two halves
    const std::uint64_t along = big * f.cos;
    const std::uint64_t across = (big_theta >> 32) * f.sinc + (((big_theta & 0xffffffffu) * f.sinc) >> 32);
    const float fx = q63_to_float(a > b ? along : across);
    const float fy = q63_to_float(a > b ? across : along);
    return {p.x >= half ? fx : -fx, p.y >= half ? fy : -fy};
}

/// A square sample from its base (DESIGN §4's `base`: CMJ by default, a (0,m,2)-net per pixel, or
/// StART, 16 scrambled base-4 digits with a hashed jitter below them), then the concentric map.
template <class Base = cmj<>>
using disc = square_map<Base, concentric_disc>;

// The default base is the one measured better (docs/RESULTS.md): CMJ (the lens's defocus 6 %
// lower than on StART).
template <>
inline constexpr spec::element_declaration mapped_entry<concentric_disc>{
    .name = "disc", .params = {base_parameter(1)}, .param_count = 1, .design = spec::design_rule::of_base};

} // namespace nile::element
