// Run-time check of static interval order (DESIGN §4, P5) for a 2D digit map, the map from V to
// the interleaved digit string of its output slices. Shared by the tests of elements whose order
// is proven by construction, so that every one of them checks the same definition.
#pragma once

#include "nile/core/hash.hpp"
#include "nile/element/digits.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace nile::test {

/// The first violation of static interval order at binary levels 1..max_level, or "" when there
/// is none. At level ℓ, the V-interval of each ℓ-digit prefix must land in one slice: for even
/// ℓ = 2k a square of k digits, the four intervals below one level-(ℓ−2) interval in four
/// different quadrants; for odd ℓ = 2k + 1 one axis-aligned half of a square (the two quadrants
/// its next V bit reaches, along x or y per node), its sibling in the other half. Levels up to 10
/// are checked for every interval (up to `exhaustive_levels`), deeper ones for 1024 pseudo-random
/// intervals.
template <class DigitMap>
std::string first_static_order_failure(const DigitMap& digits, int max_level = 32, int exhaustive_levels = 10) {
    std::uint64_t state = 0x243f6a8885a308d3ull;
    const auto random_word = [&state] { return static_cast<std::uint32_t>(state = nile::mix64(state + 1)); };
    const auto quadrant = [&digits](std::uint32_t v, int k) { return (digits(v) >> (30 - 2 * k)) & 3u; };
    for (int level = 1; level <= max_level; ++level) {
        const int k = level / 2;
        const std::uint32_t inside = level == 32 ? 0u : ~0u >> level;
        const bool every_interval = level <= exhaustive_levels;
        const std::uint32_t probes = every_interval ? 1u << level : 1024u;
        for (std::uint32_t p = 0; p < probes; ++p) {
            const std::uint32_t lo = every_interval ? p << (32 - level) : nile::leading_bits(random_word(), level);
            const std::string where = "level " + std::to_string(level) + ", V " + std::to_string(lo);
            const std::uint32_t square = nile::leading_bits(digits(lo), 2 * k);
            const std::array<std::uint32_t, 2> others{lo | inside, lo | (random_word() & inside)};
            for (std::uint32_t v : others)
                if (nile::leading_bits(digits(v), 2 * k) != square) return where + ": the interval leaves its square";
            if (level % 2 == 0) {
                if (k == 0) continue;
                unsigned seen = 0;
                for (std::uint32_t child = 0; child < 4; ++child)
                    seen |= 1u << quadrant((lo & ~(3u << (32 - level))) | (child << (32 - level)), k - 1);
                if (seen != 0b1111u) return where + ": two intervals share a slice";
                continue;
            }
            const std::uint32_t next_bit = 1u << (30 - 2 * k);
            const std::uint32_t q0 = quadrant(lo, k), q1 = quadrant(lo | next_bit, k);
            if ((q0 ^ q1) != 1u && (q0 ^ q1) != 2u) return where + ": the slice is not an axis-aligned half";
            for (std::uint32_t v : others)
                if (quadrant(v, k) != q0 && quadrant(v, k) != q1) return where + ": the interval leaves its half";
            const std::uint32_t sibling = lo ^ (1u << (31 - 2 * k));
            const std::uint32_t q2 = quadrant(sibling, k), q3 = quadrant(sibling | next_bit, k);
            if (nile::leading_bits(digits(sibling), 2 * k) != square || (q2 ^ q3) != (q0 ^ q1) || q2 == q0 || q2 == q1)
                return where + ": the sibling does not take the other half of the square";
        }
    }
    return "";
}

/// first_static_order_failure of an element's digits under context(m) for every design spp 2^m,
/// m in [0, max_m] (the first m binary digits of V are the order digits, so each m is another map):
/// "" or the first failure, with its m.
template <class Element, class Context>
std::string first_static_order_failure_up_to_m(const Element& e, Context context, int max_m) {
    for (int m = 0; m <= max_m; ++m) {
        const auto c = context(m);
        const std::string failure = first_static_order_failure([&](std::uint32_t v) { return e.digits(v, c); });
        if (!failure.empty()) return "m " + std::to_string(m) + ": " + failure;
    }
    return "";
}

} // namespace nile::test
