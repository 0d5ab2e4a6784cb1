// The headline's ties (dsl/eval/headline.hpp) on small tables whose answers are worked out by hand.
#include "headline.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using nile::eval::comparison;
using nile::eval::measurement;

TEST(Headline, TiesAreWithinOneStandardErrorOfTheDifference) {
    // |1.0 - 1.4| = 0.4 against hypot(0.3, 0.3) = 0.42: a tie; against hypot(0.2, 0.2) = 0.28: not.
    EXPECT_TRUE(nile::eval::tied({"a", 1.0, 0.3}, {"b", 1.4, 0.3}));
    EXPECT_FALSE(nile::eval::tied({"a", 1.0, 0.2}, {"b", 1.4, 0.2}));
    // Seven samplers with one RMSE and no spread are one tie, whatever their order.
    std::vector<measurement> equal;
    for (const char* name : {"g", "c", "a", "f", "b", "e", "d"}) equal.push_back({name, 0.000359, 0});
    const auto groups = nile::eval::ranked_with_ties(equal);
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].size(), 7u);
}

TEST(Headline, RankingsMergeTiesWithTheLowestOfEachGroup) {
    // Sorted: x 1.0, y 1.1, z 1.3, w 2.0 (each ±0.1, so a tie is a difference <= 0.141): y ties
    // x; z ties neither (0.3, 0.2); w is alone.
    const std::vector<measurement> table{{"w", 2.0, 0.1}, {"z", 1.3, 0.1}, {"x", 1.0, 0.1}, {"y", 1.1, 0.1}};
    EXPECT_EQ(nile::eval::ranking_text(nile::eval::ranked_with_ties(table)), "x = y, z, w");
    // A group is anchored at its lowest member: u 1.0 and v 1.12 tie (0.12 <= 0.141), t 1.24 ties
    // v (0.12) but not u (0.24 > 0.141), so it is not merged through v.
    const std::vector<measurement> chain{{"t", 1.24, 0.1}, {"u", 1.0, 0.1}, {"v", 1.12, 0.1}};
    EXPECT_EQ(nile::eval::ranking_text(nile::eval::ranked_with_ties(chain)), "u = v, t");
}

TEST(Headline, TheBestOfEachSideDecides) {
    const std::vector<measurement> nile{
        {"nile-start", 0.0030, 0.0001}, {"nile-o2", 0.0028, 0.0001}, {"nile-cmj", 0.00281, 0.0001}};
    const std::vector<measurement> lower_baselines{{"zsobol", 0.0032, 0.0001}, {"zsz", 0.0036, 0.0001}};
    const comparison win = nile::eval::compare_best(nile, lower_baselines);
    EXPECT_EQ(win.outcome, comparison::verdict::nile_lower);
    EXPECT_EQ(nile::eval::tie_text(win.nile), "nile-o2 = nile-cmj");
    EXPECT_EQ(nile::eval::tie_text(win.baseline), "zsobol");
    EXPECT_DOUBLE_EQ(win.ratio(), 0.0028 / 0.0032);
    // 0.0028 against 0.0029 (±0.0001 each): a tie, not a win.
    EXPECT_EQ(nile::eval::compare_best(nile, {{"paddedsobol", 0.0029, 0.0001}}).outcome, comparison::verdict::tie);
    EXPECT_EQ(nile::eval::compare_best(nile, {{"sobol", 0.0020, 0.0001}}).outcome, comparison::verdict::baseline_lower);
}

} // namespace
