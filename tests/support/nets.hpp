// Empirical net checks on 32-bit fixed-point points: count samples per elementary interval.
// Shared by every test that claims a stratification or (0,m,s)-net property.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace nile::test {

/// The first `bits` binary digits of a fixed-point fraction (bits in [0, 32]).
constexpr std::uint64_t leading_digits(std::uint32_t v, int bits) {
    return bits == 0 ? 0 : std::uint64_t{v} >> (32 - bits);
}

/// Every one of the 2^bits intervals of width 2^-bits holds exactly `per_cell` values.
inline bool is_stratified_1d(std::span<const std::uint32_t> values, int bits, std::size_t per_cell = 1) {
    std::vector<std::size_t> count(std::size_t{1} << bits, 0);
    for (std::uint32_t v : values) ++count[leading_digits(v, bits)];
    for (std::size_t c : count)
        if (c != per_cell) return false;
    return true;
}

/// Counts of the 2^x_bits × 2^y_bits grid of cells, flattened with x major.
inline std::vector<std::size_t> cell_counts(std::span<const std::array<std::uint32_t, 2>> points, int x_bits,
                                            int y_bits) {
    std::vector<std::size_t> count(std::size_t{1} << (x_bits + y_bits), 0);
    for (const auto& p : points) ++count[(leading_digits(p[0], x_bits) << y_bits) | leading_digits(p[1], y_bits)];
    return count;
}

/// Each cell of the 2^x_bits × 2^y_bits grid holds exactly `per_cell` points.
inline bool is_stratified_2d(std::span<const std::array<std::uint32_t, 2>> points, int x_bits, int y_bits,
                             std::size_t per_cell = 1) {
    for (std::size_t c : cell_counts(points, x_bits, y_bits))
        if (c != per_cell) return false;
    return true;
}

/// P1 and P2's rule for the 2^bits samples of a pixel or block of a 2D element (DESIGN §5): one in
/// every square of level bits/2; odd bits, two in each, in different quadrants of it (so at most
/// one in each square of level bits/2 + 1).
inline bool is_level_stratified_2d(std::span<const std::array<std::uint32_t, 2>> points, int bits) {
    if (!is_stratified_2d(points, bits / 2, bits / 2, bits % 2 ? 2 : 1)) return false;
    if (bits % 2 == 0) return true;
    for (std::size_t c : cell_counts(points, bits / 2 + 1, bits / 2 + 1))
        if (c > 1) return false;
    return true;
}

/// A (0,m,2)-net in base 2: 2^m points, one in every elementary interval of area 2^-m.
inline bool is_dyadic_02_net(std::span<const std::array<std::uint32_t, 2>> points, int m) {
    if (points.size() != (std::size_t{1} << m)) return false;
    for (int a = 0; a <= m; ++a)
        if (!is_stratified_2d(points, a, m - a)) return false;
    return true;
}

} // namespace nile::test
