#include "nile/scramble/agl2.hpp"

#include <gtest/gtest.h>

#include <set>

namespace {

TEST(Agl2, TheTwentyFourChoicesAreTheTwentyFourPermutationsOfADigit) {
    std::set<std::array<std::uint32_t, 4>> permutations;
    for (std::uint32_t c = 0; c < 24; ++c) {
        std::array<std::uint32_t, 4> image{};
        std::set<std::uint32_t> values;
        for (std::uint32_t d = 0; d < 4; ++d) {
            image[d] = nile::agl2_apply(c, d);
            values.insert(image[d]);
        }
        EXPECT_EQ(values.size(), 4u) << "choice " << c << " is not a bijection";
        permutations.insert(image);
    }
    EXPECT_EQ(permutations.size(), 24u);
}

TEST(Agl2, ChoiceZeroIsTheIdentityAndTranslationsAreXors) {
    for (std::uint32_t d = 0; d < 4; ++d) {
        EXPECT_EQ(nile::agl2_apply(0, d), d);
        EXPECT_EQ(nile::agl2_apply(3, d), d ^ 3u);
    }
    EXPECT_LT(nile::agl2_choice(0xffffffffu), 24u);
}

// A map keeps the odd-level halves axis-aligned iff it sends the x-half {0, 1} to {0, 1}, {2, 3}
// (x-halves) or {0, 2}, {1, 3} (y-halves). Exactly 16 of the 24 do, and the restricted choice
// reaches each of them and nothing else.
TEST(Agl2, HalfPreservingChoicesAreExactlyTheMapsThatKeepHalvesAxisAligned) {
    std::set<std::uint32_t> keeping, chosen;
    for (std::uint32_t c = 0; c < 24; ++c) {
        const std::uint32_t a = nile::agl2_apply(c, 0), b = nile::agl2_apply(c, 1);
        if ((a ^ b) == 1u || (a ^ b) == 2u) keeping.insert(c);
    }
    for (std::uint32_t h = 0; h < 64; ++h) chosen.insert(nile::agl2_half_preserving_choice(h));
    EXPECT_EQ(keeping.size(), 16u);
    EXPECT_EQ(chosen, keeping);
    EXPECT_EQ(nile::agl2_choice(5, nile::agl2_maps::all), 5u);
}

} // namespace
