// docs/REFERENCE.md cannot drift from the registry: every setting, element, parameter and role the
// registry knows has a row in the reference's table for it, and every row names one of them; each
// element's row says how it binds, its parameters and its roles as the catalogue (element/
// catalogue.hpp, the table the spec checks read) declares them.
#include "nile/element/catalogue.hpp"
#include "nile/spec/registry.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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
    for (const auto& e : nile::catalogue_rules::elements) registry.insert(std::string{e.name});
    EXPECT_EQ(table_keys("Elements", 1), registry);
}

/// The cells of each row of the table under `## heading`, by the row's first backquoted name.
std::map<std::string, std::vector<std::string>> table_rows(const std::string& heading) {
    std::ifstream in(std::string{NILE_SOURCE_DIR} + "/docs/REFERENCE.md");
    std::string line;
    bool inside = false;
    int row = 0;
    std::map<std::string, std::vector<std::string>> rows;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) {
            inside = line == "## " + heading;
            row = 0;
            continue;
        }
        if (!inside || line.rfind("|", 0) != 0 || row++ < 2) continue;
        std::stringstream cells(line.substr(1));
        std::vector<std::string> out;
        for (std::string cell; std::getline(cells, cell, '|');) out.push_back(cell);
        const auto open = out[0].find('`'), close = out[0].find('`', open + 1);
        rows[out[0].substr(open + 1, close - open - 1)] = out;
    }
    return rows;
}

/// The backquoted words of a cell, e.g. {"order", "jitter"} of "`order`, `jitter`".
std::set<std::string> quoted(const std::string& cell) {
    std::set<std::string> words;
    for (std::size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open + 1)) {
        const std::size_t close = cell.find('`', open + 1);
        words.insert(cell.substr(open + 1, close - open - 1));
        open = close;
    }
    return words;
}

TEST(Reference, EachElementsBindingParametersAndRolesAreTheCatalogues) {
    const auto rows = table_rows("Elements");
    for (const element_info& e : nile::catalogue_rules::elements) {
        const auto row = rows.find(std::string{e.name});
        ASSERT_NE(row, rows.end()) << e.name;
        ASSERT_EQ(row->second.size(), 5u) << e.name; // element | binds | domain | parameters | provider roles
        const std::string& binds_cell = row->second[1];
        EXPECT_EQ(quoted(binds_cell), std::set<std::string>{"dim"}) << e.name;
        EXPECT_EQ(binds_cell.find("pair") != std::string::npos, e.binding == binds::both) << e.name;
        std::set<std::string> params, roles;
        for (std::size_t i = 0; i < e.param_count; ++i) params.insert(std::string{e.params[i].name});
        for (std::size_t r = 0; r < std::size(role_names); ++r)
            if (e.accepts(static_cast<role>(r))) roles.insert(std::string{role_names[r]});
        EXPECT_EQ(quoted(row->second[3]), params) << e.name;
        EXPECT_EQ(quoted(row->second[4]), roles) << e.name;
    }
}

TEST(Reference, ParametersMatchTheRegistry) {
    std::set<std::string> registry;
    for (const auto& e : nile::catalogue_rules::elements)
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
