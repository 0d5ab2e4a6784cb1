#include "nile/element/static_order.hpp"

#include "nile/element/o2.hpp"
#include "nile/element/raw.hpp"
#include "nile/element/sobol2.hpp"
#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace {

using nile::gf2_matrix32;

// Linear elements that break static order where the comments say, to hold the checker to the
// definition. Each is the identity (1D) or Morton (2D: x digit r = V digit 2r, y digit r = V digit
// 2r + 1) but for one change.
constexpr gf2_matrix32 identity_with(int row, std::uint32_t row_columns) {
    gf2_matrix32 m = nile::gf2_identity();
    for (int j = 0; j < 32; ++j) m.set(row, j, static_cast<int>((row_columns >> j) & 1u));
    return m;
}
struct linear_1d {
    static constexpr int digit_base = 2;
    static constexpr nile::order_proof order = nile::order_proof::linear;
};
struct reversed : linear_1d { // digit 0 comes from V's last digit: level 1
    static constexpr gf2_matrix32 matrix = [] {
        gf2_matrix32 m;
        for (std::size_t j = 0; j < 32; ++j) m.columns[j] = 1u << j;
        return m;
    }();
};
struct pascal_1d : linear_1d { // upper triangular, but row 0 reads every digit: level 1
    static constexpr gf2_matrix32 matrix = nile::gf2_pascal();
};
struct swapped_3_4 : linear_1d { // digits 3 and 4 exchanged: digit 3 reads V's digit 4, level 4
    static constexpr gf2_matrix32 matrix = [] {
        gf2_matrix32 m = nile::gf2_identity();
        std::swap(m.columns[3], m.columns[4]);
        return m;
    }();
};
struct singular_5 : linear_1d { // digit 5 repeats digit 4: finite-row, but level 6 loses rank
    static constexpr gf2_matrix32 matrix = identity_with(5, 1u << 4);
};
struct prefix_xor : linear_1d { // digit r = V digits r ^ (r - 1): lower triangular, invertible
    static constexpr gf2_matrix32 matrix = [] {
        gf2_matrix32 m = nile::gf2_identity();
        for (int r = 1; r < 32; ++r) m.set(r, r - 1, 1);
        return m;
    }();
};

struct linear_2d {
    static constexpr int digit_base = 4;
    static constexpr nile::order_proof order = nile::order_proof::linear;
};
// Morton, with the two axes' digit rows exchanged at base-4 level swap_row (-1: none).
constexpr gf2_matrix32 morton_axis(int axis, int swap_row) {
    gf2_matrix32 m;
    for (int r = 0; r < 16; ++r) m.set(r, 2 * r + (axis ^ (r == swap_row ? 1 : 0)), 1);
    return m;
}
struct morton : linear_2d {
    static constexpr gf2_matrix32 matrix_x = morton_axis(0, -1), matrix_y = morton_axis(1, -1);
};
struct y_first : linear_2d { // base-4 order kept, but the half level 1 splits along y: level 1
    static constexpr gf2_matrix32 matrix_x = morton_axis(1, -1), matrix_y = morton_axis(0, -1);
};
struct half_level_5 : linear_2d { // only base-4 digit 2 splits along y first: binary 5, level 3
    static constexpr gf2_matrix32 matrix_x = morton_axis(0, 2), matrix_y = morton_axis(1, 2);
};

struct hashed {
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
};
struct walked_table {
    static constexpr nile::order_proof order = nile::order_proof::table;
    static constexpr int first_order_violation() { return 2; }
};

static_assert(nile::first_order_violation<reversed>() == 1);
static_assert(nile::first_order_violation<pascal_1d>() == 1);
static_assert(nile::first_order_violation<swapped_3_4>() == 4);
static_assert(nile::first_order_violation<singular_5>() == 6);
static_assert(nile::first_order_violation<prefix_xor>() == 0);
static_assert(nile::first_order_violation<morton>() == 0);
static_assert(nile::first_order_violation<y_first>() == 1);
static_assert(nile::first_order_violation<half_level_5>() == 3);
static_assert(nile::first_order_violation<hashed>() == 0);
static_assert(nile::first_order_violation<walked_table>() == 2);

/// The definition, tested directly on an element's output digit string: the first binary level
/// (up to `max_level`) at which some V-interval reaches two slices or two intervals share one.
/// Each interval is probed at its ends and at a few random points; max_level < 32.
template <class Digits>
int first_broken_level(Digits digits, int max_level) {
    std::mt19937 rng(11);
    for (int level = 1; level <= max_level; ++level) {
        std::vector<bool> taken(std::size_t{1} << level, false);
        for (std::uint32_t interval = 0; interval < (1u << level); ++interval) {
            const std::uint32_t lo = interval << (32 - level);
            const std::uint32_t below = ~0u >> level;
            const std::uint64_t slice = nile::test::leading_digits(digits(lo), level);
            for (std::uint32_t v : {lo | below, lo | (static_cast<std::uint32_t>(rng()) & below),
                                    lo | (static_cast<std::uint32_t>(rng()) & below)})
                if (nile::test::leading_digits(digits(v), level) != slice) return level;
            if (taken[slice]) return level;
            taken[slice] = true;
        }
    }
    return 0;
}

template <class E>
std::uint32_t matrix_digits(std::uint32_t v) {
    if constexpr (E::digit_base == 2)
        return nile::gf2_apply_digits(E::matrix, v);
    else
        return nile::interleave({nile::gf2_apply_digits(E::matrix_x, v), nile::gf2_apply_digits(E::matrix_y, v)});
}

TEST(StaticOrder, TheCheckerFindsTheLevelTheDefinitionBreaksAt) {
    EXPECT_EQ(first_broken_level(matrix_digits<reversed>, 12), 1);
    EXPECT_EQ(first_broken_level(matrix_digits<pascal_1d>, 12), 1);
    EXPECT_EQ(first_broken_level(matrix_digits<swapped_3_4>, 12), 4);
    EXPECT_EQ(first_broken_level(matrix_digits<singular_5>, 12), 6);
    EXPECT_EQ(first_broken_level(matrix_digits<prefix_xor>, 12), 0);
    EXPECT_EQ(first_broken_level(matrix_digits<morton>, 12), 0);
    EXPECT_EQ(first_broken_level(matrix_digits<y_first>, 12), 1);
    EXPECT_EQ(first_broken_level(matrix_digits<half_level_5>, 12), 5);
    EXPECT_EQ(first_broken_level(matrix_digits<nile::element::sobol2>, 12), 2);
}

// The catalogue's linear elements, through their evaluation paths (byte tables, the Owen scramble
// of o2's outputs), keep the order at every level the probe reaches.
TEST(StaticOrder, CatalogueSamplesKeepTheOrder) {
    const nile::element_context c{4, nile::derive_seed(5, 6)};
    EXPECT_EQ(first_broken_level([&](std::uint32_t v) { return nile::element::raw{}.sample(v, c).x; }, 16), 0);
    for (std::uint64_t seed : {0u, 1u, 77u}) {
        const nile::element::o2 e{seed};
        EXPECT_EQ(first_broken_level([&](std::uint32_t v) { return nile::interleave(e.sample(v, c)); }, 16), 0);
    }
    const auto sobol2_digits = [&](std::uint32_t v) { return nile::interleave(nile::element::sobol2{}.sample(v, c)); };
    EXPECT_EQ(first_broken_level(sobol2_digits, 16), 2);
    static_assert(nile::first_order_violation<nile::element::raw>() == 0);
    static_assert(nile::first_order_violation<nile::element::o2>() == 0);
    static_assert(nile::first_order_violation<nile::element::sobol2>() == 1);
}

} // namespace
