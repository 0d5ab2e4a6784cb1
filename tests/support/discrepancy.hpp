// Hickernell's generalised L2 discrepancy of a 2D point set (notes: GD² = (4/3)² − (2/N) Σ_i Π_k
// (3 − x_ik²)/2 + (1/N²) Σ_i Σ_j Π_k (2 − max(x_ik, x_jk))), for the film's quality bound.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>

namespace nile::test {

/// GL2 (not squared) of 2D points given as 32-bit fractions.
inline double gl2_discrepancy(std::span<const std::array<std::uint32_t, 2>> points) {
    const auto unit = [](std::uint32_t v) { return static_cast<double>(v) * 0x1p-32; };
    const double n = static_cast<double>(points.size());
    double single = 0, pairs = 0;
    for (const auto& p : points) {
        const double x = unit(p[0]), y = unit(p[1]);
        single += (3 - x * x) / 2 * (3 - y * y) / 2;
        for (const auto& q : points) pairs += (2 - std::max(x, unit(q[0]))) * (2 - std::max(y, unit(q[1])));
    }
    return std::sqrt(std::max(0.0, 16.0 / 9.0 - 2 / n * single + pairs / (n * n)));
}

} // namespace nile::test
