// Construction of the SZ generator matrices (Ahmed, Pharr, Ostromoukhov, Huang, "SZ Sequences:
// Binary-Constructed (0,2^q)-Sequences", ACM TOG 2025), 32 rows × 64 index columns. Dimensions 0–3
// are the paper's 4D SZ; 4–255 follow the tower-of-fields recipe of notes/sequences-and-zindex.md §1.4.
#pragma once

#include "nile/core/gf2_matrix.hpp"

#include <array>
#include <cstdint>

namespace nile {

inline constexpr int sz_dimensions = 256;

namespace sz_detail {

// Dimensions 4 and up are a construction with the properties NILE needs, not confirmed to be the
// paper's own matrices (its 16D recipe was not available):
//   SZ[16·q2 + 4·q1 + r] = SZ4[r] · Pascal16(q1·β) · Pascal256(q2·γ)
// with SZ4[r] the 4D set, q1 ∈ GF(4) and q2 ∈ GF(16) read as field elements. Right factors common
// to a band keep every net property of that band, and the Pascal matrices of distinct field
// elements form Faure–Niederreiter (0,q)-sequences, so: every dimension is unit upper triangular,
// every pair (2j, 2j+1) is a dyadic (0,2)-sequence with P·SZ[2j] = SZ[2j+1], every aligned
// quadruple a base-4 (0,4)- and every aligned 16-tuple a base-16 (0,16)-sequence.
//
// The matrices are built as 64×64 upper-triangular matrices and truncated to their first 32 rows:
// columns 32–63 are the natural continuation of the Pascal blocks, so the high 32 index bits add a
// digital shift to each aligned block of 2^32 indices, and every pair stays (0,m,2) for m ≤ 64 as
// far as 32 digits per axis can show. (P·SZ[2j] = SZ[2j+1] holds for the 64×64 matrices; after the
// truncation only on columns 0–31, because P mixes rows 32–63 into the high columns.)

// The tower GF(2) ⊂ F1 = GF(4) ⊂ F2 = GF(16) ⊂ F3 = GF(256), F_L = F_{L-1}[b_L]/(b_L² + b_L + c_L).
// An element of F_L is 2^L coordinate bits: the low half is the coefficient of 1, the high half
// that of b_L, so 1 = 1, α = b_1 = 2, α² = 3, β = b_2 = 4, γ = b_3 = 16. Coordinate k of a digit is
// row (resp. index bit) k within its block of 2^L rows (bits), as in the 4D construction.
// c_1 = 1 and c_L = c_{L-1}·b_{L-1}: c_2 = α = 2, c_3 = αβ = 8. Each has absolute trace 1, which
// makes x² + x + c_L irreducible over F_{L-1}.
constexpr std::uint32_t field_c(int level) noexcept {
    return level == 1 ? 1u : level == 2 ? 2u : 8u;
}

constexpr std::uint32_t field_mul(int level, std::uint32_t x, std::uint32_t y) noexcept {
    if (level == 0) return x & y & 1u;
    const int half = 1 << (level - 1);
    const std::uint32_t low = (1u << half) - 1u;
    const std::uint32_t u = x & low, v = x >> half, u2 = y & low, v2 = y >> half;
    // (u + v·b)(u2 + v2·b) with b² = b + c.
    const std::uint32_t vv = field_mul(level - 1, v, v2);
    const std::uint32_t one = field_mul(level - 1, u, u2) ^ field_mul(level - 1, vv, field_c(level));
    const std::uint32_t b = field_mul(level - 1, u, v2) ^ field_mul(level - 1, v, u2) ^ vv;
    return one | (b << half);
}

/// A 64×64 binary matrix as column words, bit 63 = row 0 (the 64-digit analogue of gf2_matrix).
using square64 = std::array<std::uint64_t, 64>;

constexpr std::uint64_t row_bit(int row) noexcept {
    return std::uint64_t{1} << (63 - row);
}

constexpr square64 multiply(const square64& a, const square64& b) noexcept {
    square64 r{};
    for (std::size_t j = 0; j < 64; ++j)
        for (int k = 0; k < 64; ++k) r[j] ^= a[static_cast<std::size_t>(k)] & (0 - ((b[j] >> (63 - k)) & 1u));
    return r;
}

/// The Pascal matrix of τ over F_level (paper eq. 24): block (i, j) of 2^level × 2^level bits is
/// the multiplication-by-τ^(j−i) matrix where C(j, i) is odd (Lucas: i ⊆ j bitwise), else zero.
constexpr square64 pascal(int level, std::uint32_t tau) noexcept {
    const int size = 1 << level, blocks = 64 / size;
    // image[size·e + c]: coordinates of τ^e · e_c, column c of the block for τ^e (τ^0 = 1, also for τ = 0).
    std::array<std::uint32_t, 64> image{};
    std::uint32_t power = 1;
    for (int e = 0; e < blocks; ++e) {
        for (int c = 0; c < size; ++c) image[static_cast<std::size_t>(size * e + c)] = field_mul(level, power, 1u << c);
        power = field_mul(level, power, tau);
    }
    square64 m{};
    for (int j = 0; j < blocks; ++j)
        for (int i = 0; i <= j; ++i) {
            if ((i & ~j) != 0) continue;
            for (int c = 0; c < size; ++c) {
                const std::uint32_t column = image[static_cast<std::size_t>(size * (j - i) + c)];
                for (int r = 0; r < size; ++r)
                    if ((column >> r) & 1u) m[static_cast<std::size_t>(size * j + c)] |= row_bit(size * i + r);
            }
        }
    return m;
}

/// The 4D SZ set: SZ4[r] = Pascal4(s_r) with s = (0, 1, α, α²), the GF(4) element whose code is r,
/// pre-multiplied by blockdiag([1 1; 0 1]) for r = 1, 2 (the Sobol' nesting of the paper's §4.3),
/// which makes SZ4[0] = I, SZ4[1] = P and SZ4[3] = P·SZ4[2].
constexpr square64 sz4(int r) noexcept {
    square64 m = pascal(1, static_cast<std::uint32_t>(r));
    if (r == 1 || r == 2)
        for (auto& w : m) w ^= (w << 1) & 0xaaaaaaaaaaaaaaaaull; // row 2i += row 2i+1
    return m;
}

} // namespace sz_detail

/// Fills `out` with all SZ dimensions, level by level as the recipe recurses (each Pascal factor is
/// built once): about 1 ms at run time.
constexpr void sz_build_matrices(std::array<gf2_matrix64, sz_dimensions>& out) noexcept {
    using namespace sz_detail;
    std::array<square64, 16> band{}; // the 16D set, 64 rows
    for (int q1 = 0; q1 < 4; ++q1) {
        const square64 right = pascal(2, static_cast<std::uint32_t>(q1) << 2);
        for (int r = 0; r < 4; ++r) band[static_cast<std::size_t>(4 * q1 + r)] = multiply(sz4(r), right);
    }
    for (int q2 = 0; q2 < 16; ++q2) {
        const square64 right = pascal(3, static_cast<std::uint32_t>(q2) << 4);
        for (std::size_t k = 0; k < band.size(); ++k) {
            const square64 full = multiply(band[k], right);
            auto& m = out[16 * static_cast<std::size_t>(q2) + k];
            for (std::size_t j = 0; j < 64; ++j) m.columns[j] = static_cast<std::uint32_t>(full[j] >> 32);
        }
    }
}

} // namespace nile
