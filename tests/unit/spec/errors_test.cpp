#include "nile/spec/errors.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

TEST(Errors, EveryCodeHasItsOwnNameAndAMessage) {
    std::set<std::string> names;
    std::set<std::string> messages;
    for (unsigned c = 0; c <= static_cast<unsigned>(nile::spec::errc::capacity_exceeded); ++c) {
        const auto code = static_cast<nile::spec::errc>(c);
        EXPECT_TRUE(names.insert(std::string(nile::spec::code_name(code))).second) << c;
        EXPECT_TRUE(messages.insert(std::string(nile::spec::message(code))).second) << c;
    }
    EXPECT_EQ(nile::spec::code_name(nile::spec::errc::unknown_role), "unknown_role");
    EXPECT_FALSE(nile::spec::error{});
    EXPECT_TRUE((nile::spec::error{nile::spec::errc::bad_value, {1, 1}}));
}

// A rule's message says more than its code's (the message of a syntax error says what was
// expected), so each is its own and belongs to a code that has several.
TEST(Errors, EveryRuleHasItsOwnMessageAndACode) {
    using nile::spec::rule;
    std::set<std::string> messages;
    int rules = 0;
    for (int r = 1; nile::spec::code_of(static_cast<rule>(r)) != nile::spec::errc::none; ++r, ++rules) {
        const auto broken = static_cast<rule>(r);
        EXPECT_FALSE(nile::spec::message(broken).empty()) << r;
        EXPECT_TRUE(messages.insert(std::string(nile::spec::message(broken))).second) << r;
        const nile::spec::error e{nile::spec::code_of(broken), {1, 1}, broken};
        EXPECT_EQ(e.message(), nile::spec::message(broken));
    }
    EXPECT_GT(rules, 20);
    EXPECT_EQ(nile::spec::message(rule::none), "");
    EXPECT_EQ((nile::spec::error{nile::spec::errc::unknown_element, {1, 1}}).message(), "unknown element");
}

} // namespace
