// docs/REFERENCE.md cannot drift from the registry: every setting, element, parameter and role the
// registry knows has a row in the reference's table for it, and every row names one of them.
#include "nile/spec/registry.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#ifndef NILE_SOURCE_DIR
#error "NILE_SOURCE_DIR must name the source tree"
#endif

namespace {

using namespace nile::spec;

/// The first backquoted cells of each row of the table under `## heading` (the first `columns`
/// cells, joined by '/'), e.g. "whitenet/points" for the parameter table.
std::set<std::string> table_keys(const std::string& heading, int columns) {
    std::ifstream in(std::string{NILE_SOURCE_DIR} + "/docs/REFERENCE.md");
    std::string line;
    bool inside = false;
    int row = 0;
    std::set<std::string> keys;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) {
            inside = line == "## " + heading;
            row = 0;
            continue;
        }
        if (!inside || line.rfind("|", 0) != 0 || row++ < 2) continue; // header and rule rows
        std::stringstream cells(line.substr(1));
        std::string cell, key;
        for (int c = 0; c < columns && std::getline(cells, cell, '|'); ++c) {
            const auto open = cell.find('`'), close = cell.find('`', open + 1);
            if (open == std::string::npos || close == std::string::npos) return {line}; // a row with no name
            // Appended piece by piece: g++ 12 warns spuriously (-Wrestrict) on "literal" + string.
            if (c) key += '/';
            key += cell.substr(open + 1, close - open - 1);
        }
        keys.insert(key);
    }
    return keys;
}

TEST(Reference, SettingsMatchTheRegistry) {
    std::set<std::string> registry;
    for (const auto& s : settings) registry.insert(std::string{s.name});
    EXPECT_EQ(table_keys("Settings", 1), registry);
}

TEST(Reference, ElementsMatchTheRegistry) {
    std::set<std::string> registry;
    for (const auto& e : elements) registry.insert(std::string{e.name});
    EXPECT_EQ(table_keys("Elements", 1), registry);
}

TEST(Reference, ParametersMatchTheRegistry) {
    std::set<std::string> registry;
    for (const auto& e : elements)
        for (std::size_t i = 0; i < e.param_count; ++i)
            registry.insert(std::string{e.name} + "/" + std::string{e.params[i].name});
    EXPECT_EQ(table_keys("Parameters", 2), registry);
}

TEST(Reference, RolesMatchTheRegistry) {
    std::set<std::string> registry;
    for (auto r : role_names) registry.insert(std::string{r});
    EXPECT_EQ(table_keys("Provider roles", 1), registry);
}

} // namespace
