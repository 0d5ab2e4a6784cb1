#include "nile/element/o2.hpp"

#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"
#include "support/element_harness.hpp"
#include "support/gf2_nets.hpp"
#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using nile::gf2_matrix32;
using nile::element::o2;

// ξ_u and ξ'_u in the closed form of notes/elements.md §3.3: with e_k = (Pascal column k) >> k,
// ξ_u has columns e_k, e_k >> 1 and ξ'_u has columns e_k, e_k ^ (e_k >> 1) at 2k, 2k + 1.
constexpr gf2_matrix32 xi_factor(bool prime) {
    gf2_matrix32 m;
    for (std::size_t k = 0; k < 16; ++k) {
        const std::uint32_t e = nile::gf2_pascal().columns[k] >> k;
        m.columns[2 * k] = e;
        m.columns[2 * k + 1] = prime ? e ^ (e >> 1) : e >> 1;
    }
    return m;
}
constexpr gf2_matrix32 xi_u = xi_factor(false);
constexpr gf2_matrix32 xi_u_prime = xi_factor(true);

// Sobol' S2 (x^2 + x + 1, m = (1, 3)) from the direction-number recurrence m_k = m_(k-2) ^
// (m_(k-2) << 2) ^ (m_(k-1) << 1); column k = m_k / 2^(k+1).
constexpr gf2_matrix32 sobol_s2 = [] {
    gf2_matrix32 s;
    std::array<std::uint64_t, 32> m{1, 3};
    for (std::size_t k = 2; k < 32; ++k) m[k] = m[k - 2] ^ (m[k - 2] << 2) ^ (m[k - 1] << 1);
    for (std::size_t k = 0; k < 32; ++k) s.columns[k] = static_cast<std::uint32_t>(m[k] << (31 - k));
    return s;
}();

// The NILE identity (paper Eq. 14): (I, P, S2)·ξ_u = (ξ_u, ξ'_u, P), over all 32 digits.
static_assert(nile::gf2_identity() * xi_u == xi_u);
static_assert(nile::gf2_pascal() * xi_u == xi_u_prime);
static_assert(sobol_s2 * xi_u == nile::gf2_pascal());
static_assert(nile::gf2_is_unit_upper_triangular(xi_u) && nile::gf2_is_unit_upper_triangular(xi_u_prime));

// The element's matrices are L·ξ_u and L·ξ'_u with one unit lower triangular L (o2.hpp).
constexpr gf2_matrix32 lower = o2::matrix_x * nile::gf2_inverse(xi_u).inverse;
constexpr bool is_unit_lower_triangular(const gf2_matrix32& m) {
    for (int j = 0; j < 32; ++j) {
        if (!m.at(j, j)) return false;
        for (int r = 0; r < j; ++r)
            if (m.at(r, j)) return false;
    }
    return true;
}
static_assert(nile::gf2_inverse(xi_u).invertible);
static_assert(is_unit_lower_triangular(lower));
static_assert(lower * xi_u_prime == o2::matrix_y);
static_assert(lower.columns[0] == 0x80000000u && lower.columns[1] == 0x68808000u && lower.columns[2] == 0x28808000u &&
              lower.columns[3] == 0x1cc0c000u);

TEST(O2, TheRecurrenceGivesJoeKuoS2) {
    EXPECT_EQ(sobol_s2, nile::gf2_leading_columns(nile::sobol_matrix(2)));
}

// The self-similar construction of notes §3.2 (a = (1/2, 1/2), first point 0): base-4 digit k of
// the index, LSB first, XORs u[digit] >> k. V's digit j is index bit j, so V = reverse(n).
nile::fixed2 xi_point(std::uint32_t n) {
    const auto xi_mul = [](std::uint32_t x) { return (x >> 1) ^ (x >> 2) ^ (x >> 4) ^ (x >> 8) ^ (x >> 16); };
    const std::uint32_t ax = 0x80000000u, ay = 0x80000000u;
    const std::uint32_t bx = xi_mul(ax), by = xi_mul(ay) ^ ay;
    const std::array<std::uint32_t, 4> ux{0, ax, bx, ax ^ bx}, uy{0, ay, by, ay ^ by};
    nile::fixed2 p{0, 0};
    for (int k = 0; k < 16; ++k) {
        const std::uint32_t d = (n >> (2 * k)) & 3u;
        p.x ^= ux[d] >> k;
        p.y ^= uy[d] >> k;
    }
    return p;
}

TEST(O2, IsTheSelfSimilarXiSequenceAndItsMatrices) {
    std::mt19937 rng(5);
    for (int i = 0; i < 4096; ++i) {
        const std::uint32_t v = i < 1024 ? static_cast<std::uint32_t>(i) << 22 : static_cast<std::uint32_t>(rng());
        const nile::fixed2 p = o2::unscrambled(v);
        ASSERT_EQ(p, xi_point(nile::reverse_bits(v))) << v;
        ASSERT_EQ(p.x, nile::gf2_apply_digits(o2::matrix_x, v)) << v;
        ASSERT_EQ(p.y, nile::gf2_apply_digits(o2::matrix_y, v)) << v;
    }
}

// The matrices composed with the SZ dimension that feeds them: columns = index bits of n.
std::array<nile::gf2_matrix64, 2> composed_2d(int dim) {
    const nile::gf2_matrix64& sz = nile::sz_matrix(dim);
    return {o2::matrix_x * sz, o2::matrix_y * sz};
}

// P1 and P2, rank-based: every aligned block of 2^m composite indices (a pixel, or an aligned
// pixel block within a pass) is a digitally shifted copy of the first one, so (0,m,2)-nets of the
// composed matrices for m up to 32 cover every pixel and block in every SZ dimension.
TEST(O2, EveryAlignedBlockInEveryDimensionIsA02Net) {
    for (int dim = 0; dim < nile::sz_dimensions; ++dim) {
        const auto c = composed_2d(dim);
        for (int m = 1; m <= 32; ++m)
            ASSERT_TRUE(nile::test::is_digital_net<64>(c, 1, m)) << "dim " << dim << " m " << m;
    }
}

// P6, rank-based: (C_x·SZ_2j, C_y·SZ_2j, SZ_2j+1) is a (1,m,3)-net for m up to 32 (boxes up to 31
// digits per axis) in every aligned pair, and not a (0,m,3)-net, as 3D Sobol' is not.
TEST(O2, EveryAlignedPairIsAOneThreeNetOnEveryAlignedBlock) {
    for (int dim = 0; dim < nile::sz_dimensions; dim += 2) {
        const auto xy = composed_2d(dim);
        const std::array<nile::gf2_matrix64, 3> c{xy[0], xy[1], nile::sz_matrix(dim + 1)};
        for (int m = 1; m <= 32; ++m)
            ASSERT_TRUE(nile::test::is_digital_net<64>(c, 1, m, 1)) << "dims " << dim << " m " << m;
        EXPECT_FALSE(nile::test::is_digital_net<64>(c, 1, 3, 0)) << "dims " << dim;
    }
}

using points2 = std::vector<std::array<std::uint32_t, 2>>;
using points3 = std::vector<std::array<std::uint32_t, 3>>;

// 2^m points, two in every elementary box of volume 2^-(m-1).
bool is_13_net(const points3& p, int m) {
    if (p.size() != (std::size_t{1} << m)) return false;
    const int d = m - 1;
    for (int dx = 0; dx <= d; ++dx)
        for (int dy = 0; dx + dy <= d; ++dy) {
            const int dz = d - dx - dy;
            std::vector<int> count(std::size_t{1} << d, 0);
            for (const auto& q : p)
                ++count[(nile::test::leading_digits(q[0], dx) << (dy + dz)) |
                        (nile::test::leading_digits(q[1], dy) << dz) | nile::test::leading_digits(q[2], dz)];
            for (int c : count)
                if (c != 2) return false;
        }
    return true;
}

constexpr int spp_exponents[] = {0, 1, 2, 3, 4, 5, 6, 8};

// P1 and P2 through the Z-index and the scrambled samples: each pixel's spp samples and each
// aligned block's are a (0,m,2)-net (m = log2 of their count).
TEST(O2, PixelsAndBlocksOfSamplesAreDyadicNets) {
    const o2 e{9};
    for (int m : spp_exponents) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 21};
        const int dim = 5;
        const nile::element_context c{m, nile::derive_seed(21, dim)};
        for (std::uint32_t side = 1; side <= 16 && m + 2 * nile::log2_floor(side) <= 16; side *= 2)
            for (std::uint32_t corner : {0u, 16u - side}) {
                points2 p;
                for (std::uint32_t v : nile::test::block_v(z, corner, 0, side, dim)) {
                    const nile::fixed2 f = e.sample(v, c);
                    p.push_back({f.x, f.y});
                }
                EXPECT_TRUE(nile::test::is_dyadic_02_net(p, m + 2 * nile::log2_floor(side)))
                    << "m " << m << " side " << side << " corner " << corner;
            }
    }
}

// P6 through the Z-index: the scrambled 3D samples of a few blocks are (1,m,3)-nets.
TEST(O2, PairSamplesOfBlocksAreOneThreeNets) {
    const o2 e{};
    for (int m : spp_exponents) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 4};
        const int dim = 8;
        const nile::element_context c{m, nile::derive_seed(4, dim)};
        for (std::uint32_t side = 1; side <= 16 && m + 2 * nile::log2_floor(side) <= 14; side *= 2) {
            const int bits = m + 2 * nile::log2_floor(side);
            if (bits == 0) continue;
            points3 p;
            for (const auto& v : nile::test::block_pair_v(z, 16 - side, 16 - side, side, dim)) {
                const nile::fixed3 f = e.sample(v[0], v[1], c);
                p.push_back({f.x, f.y, f.z});
            }
            EXPECT_TRUE(is_13_net(p, bits)) << "m " << m << " side " << side;
        }
    }
}

// The randomisation: a base-2 Owen scramble per output axis, keyed by the derived seed and the
// `seed` parameter, so each scrambled axis is a nested bijection of the unscrambled one.
TEST(O2, OutputsAreOwenScrambledPerAxis) {
    const nile::element_context c{4, nile::derive_seed(1, 2)};
    std::mt19937 rng(8);
    int moved = 0;
    for (int i = 0; i < 2000; ++i) {
        const std::uint32_t v = static_cast<std::uint32_t>(rng()), w = static_cast<std::uint32_t>(rng());
        const nile::fixed2 a = o2{}.sample(v, c), b = o2{}.sample(w, c);
        const nile::fixed2 ua = o2::unscrambled(v), ub = o2::unscrambled(w);
        const int kx = std::countl_zero(ua.x ^ ub.x), ky = std::countl_zero(ua.y ^ ub.y);
        ASSERT_EQ(std::countl_zero(a.x ^ b.x), kx); // same prefix in, same prefix out, then a split
        ASSERT_EQ(std::countl_zero(a.y ^ b.y), ky);
        moved += a != ua;
        ASSERT_EQ(o2{}.sample(v, w, c).z == o2{}.sample(v, v, c).z, w == v);
    }
    EXPECT_GT(moved, 1900);
    int differ = 0;
    for (std::uint32_t v = 0; v < 256; ++v) differ += o2{1}.sample(v << 24, c) != o2{2}.sample(v << 24, c);
    EXPECT_GT(differ, 200);
    const auto f = nile::to_value(o2{}.sample(0xffffffffu, 0xffffffffu, c));
    EXPECT_LT(f.x, 1.0f);
    EXPECT_LT(f.y, 1.0f);
    EXPECT_LT(f.z, 1.0f);
}

} // namespace
