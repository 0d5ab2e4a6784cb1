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

} // namespace
