#include "nile/spec/parse.hpp"
#include "nile/spec/parser.hpp"
#include "support/catalogue_spec.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

using namespace nile::spec;
using nile::test::check;
using nile::test::checked_ast;
using nile::test::parse;

TEST(Parser, BuildsTheAstInSourceOrder) {
    const spec_ast ast = parse_syntax(R"(sampler demo {
  spp 64;
  dim 1 = jg(x = 3, y = z) { order = cmj { jitter = start; }; jitter = start1; } as lens;
  dims 2, 3 = o2;
  dims 4..7 = start as bounce;
  pairs 8..11 = o2 as glossy;
})");
    ASSERT_TRUE(ast.ok()) << code_name(ast.err.code);
    EXPECT_EQ(ast.sampler.view(), "demo");
    EXPECT_EQ(ast.sampler_at, (location{1, 9}));
    ASSERT_EQ(ast.setting_count, 1);
    EXPECT_EQ(ast.settings[0].key.view(), "spp");
    EXPECT_EQ(ast.settings[0].val.kind, value_kind::integer);
    EXPECT_EQ(ast.settings[0].val.integer.value, 64u);
    EXPECT_EQ(ast.settings[0].val.at, (location{2, 7}));

    ASSERT_EQ(ast.binding_count, 4);
    const binding& b = ast.bindings[0];
    EXPECT_EQ(b.target, target_kind::dim);
    EXPECT_EQ(b.first.value, 1u);
    EXPECT_EQ(b.at, (location{3, 3}));
    EXPECT_TRUE(b.named);
    EXPECT_EQ(b.subspace.view(), "lens");
    ASSERT_EQ(ast.element_count, 7);
    const element& jg = ast.elements[b.root];
    EXPECT_EQ(jg.kind.view(), "jg");
    EXPECT_EQ(jg.parent, no_parent);
    ASSERT_EQ(jg.param_count, 2);
    EXPECT_EQ(ast.params[jg.first_param].key.view(), "x");
    EXPECT_EQ(ast.params[jg.first_param + 1].val.kind, value_kind::identifier);
    EXPECT_EQ(ast.params[jg.first_param + 1].val.word.view(), "z");
    EXPECT_EQ(ast.elements[1].kind.view(), "cmj");
    EXPECT_EQ(ast.elements[1].role.view(), "order");
    EXPECT_EQ(ast.elements[1].parent, 0);
    EXPECT_EQ(ast.elements[2].kind.view(), "start");
    EXPECT_EQ(ast.elements[2].parent, 1);
    EXPECT_EQ(ast.elements[3].kind.view(), "start1");
    EXPECT_EQ(ast.elements[3].role.view(), "jitter");
    EXPECT_EQ(ast.elements[3].parent, 0);
    EXPECT_EQ(ast.elements[3].role_at, (location{3, 63}));

    EXPECT_EQ(ast.bindings[1].target, target_kind::dims_pair);
    EXPECT_FALSE(ast.bindings[1].named);
    EXPECT_EQ(ast.bindings[2].target, target_kind::dims_range);
    EXPECT_EQ(ast.bindings[2].second.value, 7u);
    EXPECT_EQ(ast.bindings[3].target, target_kind::pairs_range);
    EXPECT_EQ(ast.elements[ast.bindings[3].root].kind.view(), "o2");
}

struct syntax_case {
    const char* text;
    location at;
    rule expected;
};

// Each syntax error names what was expected there; every rule of errc::syntax_error is reached.
TEST(Parser, SyntaxErrorsLandOnTheFirstTokenThatFitsNoRuleAndSayWhatWasExpected) {
    const syntax_case cases[] = {
        {"", {1, 1}, rule::expected_sampler},
        {"  # nothing\n", {2, 1}, rule::expected_sampler},
        {"sampler", {1, 8}, rule::expected_sampler_name},
        {"sampler dim {}", {1, 9}, rule::expected_sampler_name},
        {"sampler s", {1, 10}, rule::expected_brace_after_sampler_name},
        {"sampler s {", {1, 12}, rule::expected_statement},
        {"sampler s { dim0 = start; }", {1, 18}, rule::expected_setting_value}, // dim0 is a setting name
        {"sampler s { as 1; }", {1, 13}, rule::expected_statement},             // a keyword cannot start a statement
        {"sampler s { dim x = start; }", {1, 17}, rule::expected_dimension},
        {"sampler s { dims 1.2 = o2; }", {1, 19}, rule::expected_comma_or_range}, // '.' alone is no token
        {"sampler s { dims 1 2 = o2; }", {1, 20}, rule::expected_comma_or_range},
        {"sampler s { dims 0, = o2; }", {1, 21}, rule::expected_last_dimension},
        {"sampler s { pairs 0, 1 = o2; }", {1, 20}, rule::expected_range_after_pairs}, // a range only
        {"sampler s { pairs 0.. = o2; }", {1, 23}, rule::expected_last_dimension},
        {"sampler s { dim 0 start; }", {1, 19}, rule::expected_equals_after_dimensions},
        {"sampler s { dim 0 = ; }", {1, 21}, rule::expected_element_name},
        {"sampler s { dim 0 = start as ; }", {1, 30}, rule::expected_subspace_name},
        {"sampler s { dim 0 = start as lens }", {1, 35}, rule::expected_semicolon_after_binding},
        {"sampler s { dim 0 = start\n}", {2, 1}, rule::expected_semicolon_after_binding},
        {"sampler s { dim 0 = bn(); }", {1, 24}, rule::expected_parameter_name},
        {"sampler s { dim 0 = bn(a = 1,); }", {1, 30}, rule::expected_parameter_name},
        {"sampler s { dim 0 = bn(a 1); }", {1, 26}, rule::expected_equals_after_parameter},
        {"sampler s { dim 0 = bn(a = ); }", {1, 28}, rule::expected_parameter_value},
        {"sampler s { dim 0 = bn(a = 1 b = 2); }", {1, 30}, rule::expected_comma_or_parenthesis},
        {"sampler s { dim 0 = jg { ; }; }", {1, 26}, rule::expected_role},
        {"sampler s { dim 0 = jg { order start; }; }", {1, 32}, rule::expected_equals_after_role},
        {"sampler s { dim 0 = jg { order = ; }; }", {1, 34}, rule::expected_element_name},
        {"sampler s { dim 0 = jg { order = start }; }", {1, 40}, rule::expected_semicolon_after_provider},
        {"sampler s { spp dim; }", {1, 17}, rule::expected_setting_value},
        {"sampler s { spp 16 }", {1, 20}, rule::expected_semicolon_after_setting},
        {"sampler s { } x", {1, 15}, rule::expected_end_after_sampler},
        {"sampler s { spp 16; }\n}", {2, 1}, rule::expected_end_after_sampler},
        {"sampler s { spp \x80; }", {1, 17}, rule::expected_setting_value},
    };
    std::set<rule> reached;
    for (const auto& c : cases) {
        const spec_ast ast = parse_syntax(c.text);
        EXPECT_EQ(ast.err, (error{errc::syntax_error, c.at, c.expected})) << c.text << ": " << ast.err.message();
        reached.insert(ast.err.broken);
    }
    for (int r = 1; code_of(static_cast<rule>(r)) != errc::none; ++r) {
        if (code_of(static_cast<rule>(r)) == errc::syntax_error) {
            EXPECT_TRUE(reached.count(static_cast<rule>(r))) << message(static_cast<rule>(r));
        }
    }
}

TEST(Parser, CapacityErrorsLandOnTheTokenThatDoesNotFit) {
    std::string many = "sampler s {\n";
    for (std::size_t i = 0; i <= capacity::bindings; ++i) many += "dim " + std::to_string(i) + " = start;\n";
    many += "}";
    const spec_ast ast = parse_syntax(many);
    EXPECT_EQ(ast.err.code, errc::capacity_exceeded);
    EXPECT_EQ(ast.err.at, (location{static_cast<std::uint32_t>(capacity::bindings + 2), 1}));

    const std::string long_name(capacity::name_length + 1, 'x');
    EXPECT_TRUE(parse_syntax("sampler " + std::string(capacity::name_length, 'x') + " {}").ok());
    EXPECT_EQ(parse_syntax("sampler " + long_name + " {}").err, (error{errc::capacity_exceeded, {1, 9}}));
}

TEST(Parser, ASyntaxErrorAfterACapacityOverflowWins) {
    const std::string long_name(capacity::name_length + 1, 'x');
    EXPECT_EQ(parse_syntax("sampler " + long_name + " { ; }").err,
              (error{errc::syntax_error, {1, 45}, rule::expected_statement}));
}

TEST(Parser, IntegerOverflowIsKeptForTheChecks) {
    const spec_ast ast = parse_syntax("sampler s { seed 99999999999999999999; }");
    ASSERT_TRUE(ast.ok());
    EXPECT_TRUE(ast.settings[0].val.integer.overflow);
    EXPECT_EQ(parse(std::string_view("sampler s { seed 99999999999999999999; }")).err,
              (error{errc::bad_value, {1, 18}, rule::value_must_be_an_integer_in_range}));
}

} // namespace
