#include "nile/element/catalogue_order.hpp"
#include "nile/runtime/spec_parser.hpp"
#include "nile/spec/parse.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace nile::spec;

// The constexpr parser with the checks the X3 parser runs, static interval order included.
spec_ast parse_checked(std::string_view text) { return parse<nile::catalogue_order>(text); }

const fs::path repo = fs::path(__FILE__).parent_path().parent_path().parent_path().parent_path();

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".nile")
            out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(SpecParsers, EveryExampleGivesEqualAstsFromBothParsers) {
    const auto files = files_in(repo / "examples" / "specs");
    EXPECT_GE(files.size(), 8u);
    for (const auto& f : files) {
        const std::string text = read(f);
        const spec_ast x3 = nile::runtime::parse_spec(text);
        const spec_ast ce = parse_checked(text);
        EXPECT_TRUE(x3.ok()) << f << ": " << code_name(x3.err.code) << " at " << x3.err.at.line << ':'
                             << x3.err.at.column;
        EXPECT_TRUE(ce.ok()) << f;
        EXPECT_GT(ce.binding_count, 0) << f;
        EXPECT_TRUE(x3 == ce) << f;
    }
}

// Each invalid spec names its expected error on its first line: `# expect: CODE LINE:COLUMN`.
TEST(SpecParsers, EveryInvalidSpecFailsWhereItsHeaderSays) {
    const std::regex header(R"(^# expect: (\w+) (\d+):(\d+))");
    std::set<std::string> covered;
    for (const auto& f : files_in(repo / "tests" / "specs" / "invalid")) {
        const std::string text = read(f);
        std::smatch m;
        ASSERT_TRUE(std::regex_search(text, m, header)) << f;
        const location at{static_cast<std::uint32_t>(std::stoul(m[2])), static_cast<std::uint32_t>(std::stoul(m[3]))};
        for (const spec_ast& ast : {nile::runtime::parse_spec(text), parse_checked(text)}) {
            EXPECT_EQ(code_name(ast.err.code), m[1].str()) << f;
            EXPECT_EQ(ast.err.at.line, at.line) << f;
            EXPECT_EQ(ast.err.at.column, at.column) << f;
        }
        covered.insert(m[1]);
    }
    // One file per error kind.
    for (unsigned c = 1; c <= static_cast<unsigned>(errc::capacity_exceeded); ++c) {
        const auto code = static_cast<errc>(c);
        EXPECT_TRUE(covered.count(std::string(code_name(code)))) << code_name(code);
    }
}

// Inputs where a careless grammar would put the error elsewhere: both parsers must agree.
TEST(SpecParsers, AgreeOnAwkwardInputs) {
    const std::string cases[] = {
        "",
        "   ",
        "# only a comment",
        "sampler",
        "sampler s",
        "sampler s {",
        "sampler s {}",
        "sampler s {} # trailing comment",
        "sampler s {} x",
        "sampler s {}}",
        "samplers s {}",
        "sampler sampler {}",
        "sampler s { dim0 = start; }",
        "sampler s { dim 0 = start as assoc; }",
        "sampler s { dim 0 = start as as; }",
        "sampler s { dim 0 = start as film }",
        "sampler s { dims 1.2 = o2; }",
        "sampler s { dims 1 . . 2 = o2; }",
        "sampler s { dims 0 .. 3 = start; }",
        "sampler s { dims 0,1 = o2; }",
        "sampler s { dims 0, = o2; }",
        "sampler s { pairs 0, 1 = o2; }",
        "sampler s { pairs 0..1 = o2 }",
        "sampler s { dim 0 = bn(); }",
        "sampler s { dim 0 = bn(a=1,); }",
        "sampler s { dim 0 = bn(a=1 b=2); }",
        "sampler s { dim 0 = bn(a=dim); }",
        "sampler s { dim 0 = jg { order start; }; }",
        "sampler s { dim 0 = jg { order = start }; }",
        "sampler s { dim 0 = jg { order = jg { order = start; }; }; }",
        "sampler s { dim 0 = jg { }; }",
        "sampler s { dim 0 = jg () ; }",
        "sampler s { dim 0 = start; ; }",
        "sampler s { spp 16abc; }",
        "sampler s { spp 16 # comment\n; }",
        "sampler s { spp\t\t16\r\n; }",
        "sampler s { spp -1; }",
        "sampler s { seed 99999999999999999999; dim 0 = }",
        std::string("sampler s { spp \0; }", 20),
        "sampler s { spp \x80; }",
        "sampler s { sp\xc3\xa9 1; }",
        "sampler s {\r\n  dim 0 = start\r\n}",
        "sampler s { dim 1 = a_very_long_element_name_beyond_32_chars; }",
        "sampler s { dim 1 = a_very_long_element_name_beyond_32_chars; ; }",
    };
    for (const std::string& c : cases) {
        const spec_ast x3 = nile::runtime::parse_spec(c);
        const spec_ast ce = parse_checked(c);
        EXPECT_TRUE(x3 == ce) << '"' << c << "\": x3 " << code_name(x3.err.code) << ' ' << x3.err.at.line << ':'
                              << x3.err.at.column << ", constexpr " << code_name(ce.err.code) << ' ' << ce.err.at.line
                              << ':' << ce.err.at.column;
    }
}

} // namespace
