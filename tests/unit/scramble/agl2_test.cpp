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

} // namespace
