#include "nile/runtime/spec_error.hpp"
#include "nile/runtime/spec_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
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
        out << "sampler bom {\n  \xEF\xBB\xBF"
            << "dim 0 = start as light;\n}\n";
    }
    EXPECT_THROW((void)nile::runtime::read_spec_file(path), nile::spec_error);
    std::filesystem::remove(path);
}

TEST(SpecFile, AGoodFileParses) {
    const auto ast = nile::runtime::parse_spec_or_throw("sampler ok { dim 0 = start as light; }", "ok.nile");
    EXPECT_EQ(ast.sampler.view(), "ok");
    EXPECT_EQ(ast.binding_count, 1);
}

// A long line is cut around the caret: at most 120 columns of it, "..." where it is cut, and the
// caret still under the offending byte (an error at the end of a 10 MB line used to print it
// whole, twice over with the caret line).
TEST(SpecFile, ALongLineIsCutAroundTheCaret) {
    const std::string text = "sampler s {" + std::string(100'000, ' ') + "?" + std::string(100'000, ' ') + "}";
    const std::string shown = "..." + std::string(60, ' ') + "?" + std::string(59, ' ') + "...";
    EXPECT_EQ(nile::runtime::format_diagnostic("l.nile", text, {errc::syntax_error, {1, 100'012}}),
              "l.nile:1:100012: error: syntax error\n" + shown + "\n" + std::string(63, ' ') + "^\n");
}

// Near either end of a long line the whole width goes to the side that has text.
TEST(SpecFile, ALongLineCutNearItsEndsShowsMoreOfTheOtherSide) {
    const std::string text = "sampler s { spp ?" + std::string(500, ' ');
    EXPECT_EQ(nile::runtime::format_diagnostic("l.nile", text, {errc::syntax_error, {1, 17}}),
              "l.nile:1:17: error: syntax error\nsampler s { spp ?" + std::string(103, ' ') + "...\n" +
                  std::string(16, ' ') + "^\n");
    const std::string end = "sampler s {" + std::string(500, ' ');
    EXPECT_EQ(nile::runtime::format_diagnostic("e.nile", end, {errc::syntax_error, {1, 512}}),
              "e.nile:1:512: error: syntax error\n..." + std::string(120, ' ') + "\n" + std::string(123, ' ') + "^\n");
}

// Control characters and bytes that are not UTF-8 are shown as \xNN, and the caret counts the
// columns they take; UTF-8 text is shown as it is, a character per column.
TEST(SpecFile, NonPrintableBytesAreShownEscaped) {
    const std::string text = std::string("sampler s { spp \x01\x7f\xff\xc3\xa9\0\r;\t}", 26);
    EXPECT_EQ(nile::runtime::format_diagnostic("b.nile", text, {errc::syntax_error, {1, 17}}),
              "b.nile:1:17: error: syntax error\n"
              "sampler s { spp \\x01\\x7f\\xff\xc3\xa9\\x00\\x0d;\t}\n"
              "                ^\n");
    // The caret after an escaped byte moves by the columns it takes: under `16`, at column 17.
    const std::string after = "sampler\x01s { spp 16; }";
    EXPECT_EQ(nile::runtime::format_diagnostic("a.nile", after, {errc::bad_value, {1, 17}}),
              "a.nile:1:17: error: bad value\n"
              "sampler\\x01s { spp 16; }\n"
              "                   ^\n");
    // A long run of escaped bytes is cut by the columns it takes, not by its bytes.
    const std::string binary = "sampler s { spp " + std::string(1000, '\x02');
    EXPECT_EQ(
        nile::runtime::format_diagnostic("r.nile", binary, {errc::syntax_error, {1, 17}}),
        "r.nile:1:17: error: syntax error\nsampler s { spp " +
            [] {
                std::string escaped;
                for (int i = 0; i < 26; ++i) escaped += "\\x02";
                return escaped;
            }() +
            "...\n" + std::string(16, ' ') + "^\n");
}

// File names are shown the same way, so a name cannot start a line of its own.
TEST(SpecFile, AFileNameWithAControlCharacterIsShownEscaped) {
    EXPECT_EQ(nile::runtime::format_diagnostic("a\nb.nile", "sampler", {errc::syntax_error, {1, 8}}),
              "a\\x0ab.nile:1:8: error: syntax error\nsampler\n       ^\n");
}

// A spec holds at most 1 MiB (spec_file.hpp, max_spec_bytes), read from a file or given as text;
// a device that never ends is read no further than that.
TEST(SpecFile, ASpecLargerThanOneMebibyteIsASpecErrorWithoutPosition) {
    const std::string spec = "sampler s { dim 0 = start; }\n";
    std::string at_limit = spec + std::string(nile::runtime::max_spec_bytes - spec.size() - 1, '#') + "\n";
    EXPECT_NO_THROW((void)nile::runtime::parse_spec_or_throw(at_limit, "limit.nile"));
    for (const auto& read :
         {std::function<void()>([&] { (void)nile::runtime::parse_spec_or_throw(at_limit + " ", "big.nile"); }),
          std::function<void()>([] { (void)nile::runtime::read_spec_file("/dev/zero"); })}) {
        try {
            read();
            ADD_FAILURE() << "no exception";
        } catch (const nile::spec_error& e) {
            EXPECT_EQ(e.code(), errc::capacity_exceeded);
            EXPECT_EQ(e.line(), 0u);
            EXPECT_TRUE(std::string(e.what()).ends_with(": error: larger than 1 MiB, the most a spec file holds\n"))
                << e.what();
        }
    }
}

} // namespace
