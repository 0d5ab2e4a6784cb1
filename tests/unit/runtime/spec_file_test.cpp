#include "nile/runtime/spec_error.hpp"
#include "nile/runtime/spec_file.hpp"

#include <gtest/gtest.h>

namespace {

using nile::spec::errc;

TEST(SpecFile, DiagnosticHasPositionSourceLineAndCaret) {
    const std::string text = "sampler s {\n  dim 0 = start as ;\n}\n";
    EXPECT_EQ(nile::runtime::format_diagnostic("a.nile", text, {errc::syntax_error, {2, 20}}),
              "a.nile:2:20: error: syntax error\n"
              "  dim 0 = start as ;\n"
              "                   ^\n");
}

TEST(SpecFile, CaretKeepsTabsAndDropsTheCarriageReturn) {
    const std::string text = "sampler s {\r\n\tdim 0 = nope;\r\n}\r\n";
    EXPECT_EQ(nile::runtime::format_diagnostic("t.nile", text, {errc::unknown_element, {2, 10}}),
              "t.nile:2:10: error: unknown element\n"
              "\tdim 0 = nope;\n"
              "\t        ^\n");
}

TEST(SpecFile, ErrorAtTheEndOfTheText) {
    EXPECT_EQ(nile::runtime::format_diagnostic("e.nile", "sampler s {", {errc::syntax_error, {1, 12}}),
              "e.nile:1:12: error: syntax error\nsampler s {\n           ^\n");
}

TEST(SpecFile, ABadSpecThrowsSpecErrorWithFileAndPosition) {
    try {
        (void)nile::runtime::parse_spec_or_throw("sampler s {\n  dim 0 = start as film;\n}", "x.nile");
        FAIL() << "no exception";
    } catch (const nile::spec_error& e) {
        EXPECT_EQ(e.file(), "x.nile");
        EXPECT_EQ(e.line(), 2u);
        EXPECT_EQ(e.column(), 20u);
        EXPECT_EQ(e.code(), errc::reserved_subspace);
        EXPECT_EQ(std::string(e.what()).rfind("x.nile:2:20: error: subspace name is reserved\n", 0), 0u);
    }
}

TEST(SpecFile, AMissingFileIsASpecErrorWithoutPosition) {
    try {
        (void)nile::runtime::read_spec_file("/nonexistent/dir/none.nile");
        FAIL() << "no exception";
    } catch (const nile::spec_error& e) {
        EXPECT_EQ(e.code(), errc::none);
        EXPECT_EQ(e.line(), 0u);
        EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/none.nile: error: cannot read the file\n");
    }
}

TEST(SpecFile, AGoodFileParses) {
    const auto ast = nile::runtime::parse_spec_or_throw("sampler ok { dim 0 = start as light; }", "ok.nile");
    EXPECT_EQ(ast.sampler.view(), "ok");
    EXPECT_EQ(ast.binding_count, 1);
}

} // namespace
