#include "nile/runtime/spec_error.hpp"
#include "nile/runtime/spec_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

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

// A file saved as "UTF-8 with BOM" reads as the text after the mark, so it parses and its
// positions are the ones an editor shows; a mark anywhere else stays (and is a syntax error).
TEST(SpecFile, AByteOrderMarkBeforeTheFirstLineIsSkipped) {
    const auto path = std::filesystem::temp_directory_path() / "nile_spec_file_test_bom.nile";
    const std::string spec = "sampler bom {\n  dim 0 = start as light;\n}\n";
    {
        std::ofstream out{path, std::ios::binary};
        out << "\xEF\xBB\xBF" << spec;
    }
    EXPECT_EQ(nile::runtime::read_spec_text(path), spec);
    EXPECT_EQ(nile::runtime::read_spec_file(path).sampler.view(), "bom");
    {
        std::ofstream out{path, std::ios::binary};
        out << "sampler bom {\n  \xEF\xBB\xBF" << "dim 0 = start as light;\n}\n";
    }
    EXPECT_THROW((void)nile::runtime::read_spec_file(path), nile::spec_error);
    std::filesystem::remove(path);
}

TEST(SpecFile, AGoodFileParses) {
    const auto ast = nile::runtime::parse_spec_or_throw("sampler ok { dim 0 = start as light; }", "ok.nile");
    EXPECT_EQ(ast.sampler.view(), "ok");
    EXPECT_EQ(ast.binding_count, 1);
}

} // namespace
