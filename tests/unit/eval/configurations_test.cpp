// The evaluation's NILE configurations come from the catalogue (element/catalogue.hpp): every
// element that fills a 2D subspace of the square and keeps static interval order.
#include "sources.hpp"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace {

TEST(Configurations, AreTheCataloguesSquareElementsInItsOrder) {
    const std::vector<std::string_view> names(nile::eval::nile_elements.begin(), nile::eval::nile_elements.end());
    EXPECT_EQ(names, (std::vector<std::string_view>{"start", "jg", "cmj", "bn", "whitenet", "o2"}));
}

} // namespace
