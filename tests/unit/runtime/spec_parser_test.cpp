#include "nile/element/catalogue.hpp"
#include "nile/load.hpp"
#include "nile/runtime/spec_parser.hpp"
#include "nile/spec/parse.hpp"

#include "support/small_stack.hpp"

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
spec_ast parse_checked(std::string_view text) {
    return parse<nile::catalogue_rules>(text);
}

const fs::path repo = fs::path(__FILE__).parent_path().parent_path().parent_path().parent_path();

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".nile") out.push_back(e.path());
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
        // One input per syntax rule not reached above: both parsers name the same rule.
        "sampler s { dim x = start; }",
        "sampler s { pairs 0.. = o2; }",
        "sampler s { dim 0 start; }",
        "sampler s { dim 0 = start as lens\n}",
        "sampler s { dim 0 = bn(a 1); }",
        "sampler s { dim 0 = bn(a = ); }",
        "sampler s { dim 0 = jg { ; }; }",
        "sampler s { dim 0 = jg { order = ; }; }",
        "sampler s { spp 16 dim 0 = start; }",
    };
    for (const std::string& c : cases) {
        const spec_ast x3 = nile::runtime::parse_spec(c);
        const spec_ast ce = parse_checked(c);
        EXPECT_TRUE(x3 == ce) << '"' << c << "\": x3 " << code_name(x3.err.code) << ' ' << x3.err.at.line << ':'
                              << x3.err.at.column << " (" << x3.err.message() << "), constexpr "
                              << code_name(ce.err.code) << ' ' << ce.err.at.line << ':' << ce.err.at.column << " ("
                              << ce.err.message() << ')';
    }
}

// `levels` elements, each the order provider of the one before: `sampler s { dim 0 = jg { order =
// jg { order = ... start ...`, closed when `balanced`, else cut off after the innermost element.
std::string nested(std::size_t levels, bool balanced) {
    std::string text = "sampler s { dim 0 = ";
    for (std::size_t k = 1; k < levels; ++k) text += "jg { order = ";
    text += "start";
    if (balanced)
        for (std::size_t k = 1; k < levels; ++k) text += "; }";
    return text + "; }";
}

// Where the element at level capacity::nesting + 1 starts: after the 20 characters before the
// first element and 13 per level.
constexpr location first_too_deep{1, 21 + 13 * capacity::nesting};

// Neither parser recurses past capacity::nesting whatever the input: the first element deeper is
// a capacity error at its name, and parsing stops there (it used to go on to the end, 40,000
// levels deep, and overflow the stack: SIGSEGV). A host's worker thread with a 256 KiB stack
// parses a spec nested to the limit, and is told of one nested 40,000 levels.
TEST(SpecParsers, NestingPastTheLimitIsACapacityErrorAtTheFirstElementTooDeepOnASmallStack) {
    constexpr std::size_t small_stack = 256 * 1024;
    nile::test::run_with_stack(small_stack, [] {
        const std::string at_limit = nested(capacity::nesting, true);
        const spec_ast ok = nile::runtime::parse_spec(at_limit);
        EXPECT_TRUE(ok.ok()) << code_name(ok.err.code) << " at " << ok.err.at.line << ':' << ok.err.at.column;
        EXPECT_EQ(ok.element_count, capacity::nesting);
        EXPECT_TRUE(ok == parse_checked(at_limit));
        EXPECT_NO_THROW((void)nile::load_text(at_limit));

        for (const std::string& deep :
             {nested(capacity::nesting + 1, true), nested(30'000, true), nested(40'000, false)}) {
            for (const spec_ast& ast : {nile::runtime::parse_spec(deep), parse_checked(deep)}) {
                EXPECT_EQ(ast.err.code, errc::capacity_exceeded);
                EXPECT_EQ(ast.err.at, first_too_deep);
            }
            try {
                (void)nile::load_text(deep, "deep.nile");
                ADD_FAILURE() << "no exception";
            } catch (const nile::spec_error& e) {
                EXPECT_EQ(e.code(), errc::capacity_exceeded);
                EXPECT_EQ(e.column(), first_too_deep.column);
            }
        }
    });
}

// An element past the nesting limit stops the parse, so it is the error even when a syntax error
// follows; an earlier capacity error (here a name too long) still comes first.
TEST(SpecParsers, NestingPastTheLimitStopsTheParseAndKeepsAnEarlierCapacityError) {
    const std::string deep = nested(capacity::nesting + 1, false) + " ) ";
    const std::string long_name = "sampler s { dim 1 = a_very_long_element_name_beyond_32_chars; " + deep.substr(12);
    for (const std::string& text : {deep, long_name}) {
        const spec_ast x3 = nile::runtime::parse_spec(text);
        EXPECT_TRUE(x3 == parse_checked(text)) << text;
        EXPECT_EQ(x3.err.code, errc::capacity_exceeded) << text;
    }
    EXPECT_EQ(nile::runtime::parse_spec(deep).err.at, first_too_deep);
    EXPECT_EQ(nile::runtime::parse_spec(long_name).err.at, (location{1, 21}));
}

} // namespace
