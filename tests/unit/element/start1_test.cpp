#include "nile/element/start1.hpp"

#include "support/element_harness.hpp"
#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

static_assert(nile::digit_map<nile::element::start1>);

std::vector<std::uint32_t> start1_values(const std::vector<std::uint32_t>& vs, const nile::element_context& c) {
    std::vector<std::uint32_t> out;
    for (std::uint32_t v : vs) out.push_back(nile::element::start1{}.sample(v, c).x);
    return out;
}

// P1 and P2: a pixel's spp samples, and an aligned block's, take every interval of their level once.
TEST(Start1, PixelsAndBlocksHitEveryIntervalOfTheirLevel) {
    const auto holds = [](const std::vector<std::uint32_t>& vs, int m, int bits) {
        return nile::test::is_stratified_1d(start1_values(vs, {m, nile::derive_seed(11, 0)}), bits);
    };
    EXPECT_EQ(nile::test::first_block_failure({.z_seed = 11, .x0 = 8, .y0 = 8, .dim = 0}, holds), "");
}

/// The first violation of 1D static interval order at levels 1..32, or "": the image of each
/// V-interval lies in one interval of its level, and distinct intervals get distinct images (with
/// nesting, which the first part implies at every level, a bijection). Every interval to level
/// 12; deeper, the 4096 intervals below each of 8 pseudo-random ancestors.
std::string first_static_order_failure_1d(const nile::element::start1& e, const nile::element_context& c) {
    std::uint64_t state = 0x13198a2e03707344ull;
    const auto random_word = [&state] { return static_cast<std::uint32_t>(state = nile::mix64(state + 1)); };
    for (int level = 1; level <= 32; ++level) {
        const int below = level < 12 ? level : 12; // the subtree's depth
        const std::uint32_t inside = level == 32 ? 0u : ~0u >> level;
        for (int ancestor = 0; ancestor < (level <= 12 ? 1 : 8); ++ancestor) {
            const std::uint32_t top = level == below ? 0u : nile::leading_bits(random_word(), level - below);
            std::set<std::uint64_t> images;
            for (std::uint32_t i = 0; i < (1u << below); ++i) {
                const std::uint32_t lo = top | (i << (32 - level));
                const std::uint64_t image = nile::test::leading_digits(e.digits(lo, c), level);
                for (std::uint32_t v : {lo | inside, lo | (random_word() & inside)})
                    if (nile::test::leading_digits(e.digits(v, c), level) != image)
                        return "level " + std::to_string(level) + ": an interval leaves its slice";
                if (!images.insert(image).second)
                    return "level " + std::to_string(level) + ": two intervals share a slice";
            }
        }
    }
    return "";
}

TEST(Start1, StaticIntervalOrderAtEveryLevel) {
    for (std::uint64_t seed : {std::uint64_t{5}, nile::derive_seed(2, 3)})
        EXPECT_EQ(first_static_order_failure_1d(nile::element::start1{}, {4, seed}), "") << "seed " << seed;
}

// Domain: the float lies in [0, 1) and in the same level-24 interval as the fixed-point value, for
// the first and last intervals of every level and for random values.
TEST(Start1, ValuesStayInTheirIntervalAndBelowOne) {
    const nile::element::start1 e;
    for (std::uint64_t i = 0; i < 64; ++i) {
        const nile::element_context c{static_cast<int>(i % 9), nile::derive_seed(i, 0)};
        for (int level = 0; level <= 32; ++level) {
            const std::uint32_t inside = level == 32 ? 0u : ~0u >> level;
            for (std::uint32_t v : {0u, inside, ~inside, ~0u, static_cast<std::uint32_t>(nile::mix64(i + 99))}) {
                const std::uint32_t fixed = e.sample(v, c).x;
                const float f = nile::to_value(e.sample(v, c)).x;
                EXPECT_GE(f, 0.0f);
                EXPECT_LT(f, 1.0f);
                EXPECT_EQ(static_cast<std::uint32_t>(f * 0x1p24f), fixed >> 8);
            }
        }
    }
}

TEST(Start1, SeedsGiveDifferentScrambles) {
    const nile::element::start1 e;
    int differ = 0;
    for (std::uint32_t v = 0; v < 256; ++v)
        differ += e.digits(v << 24, {2, nile::derive_seed(1, 0)}) != e.digits(v << 24, {2, nile::derive_seed(2, 0)});
    EXPECT_GT(differ, 200);
}

} // namespace
