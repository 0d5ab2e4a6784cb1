#include "nile/spec/check.hpp"
#include "nile/spec/parse.hpp"
#include "support/catalogue_spec.hpp"

#include "nile/element/catalogue.hpp"

#include "example_specs.hpp" // generated from examples/specs/*.nile

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace {

using namespace nile::spec;
using nile::test::check;
using nile::test::checked_ast;
using nile::test::parse;

error first_error(std::string_view text) {
    return parse(text).err;
}

std::string with(const std::string& body) {
    return "sampler s {\n" + body + "\n}";
}

TEST(Check, AcceptsTheDesignExample) {
    EXPECT_TRUE(parse(nile::test::examples::fig1).ok());
}

struct error_case {
    const char* body;
    errc code;
    location at;
};

TEST(Check, EachErrorKindAtItsToken) {
    const error_case cases[] = {
        {"colour red;", errc::unknown_setting, {2, 1}},
        {"spp 16; spp 16;", errc::duplicate_setting, {2, 9}},
        {"spp 0;", errc::bad_value, {2, 5}},
        {"spp 2097152;", errc::bad_value, {2, 5}},
        {"spp sz;", errc::bad_value, {2, 5}},
        {"sequence halton;", errc::bad_value, {2, 10}},
        {"sequence 1;", errc::bad_value, {2, 10}},
        {"pixels hilbert;", errc::bad_value, {2, 8}},
        {"dim 0 = owen;", errc::unknown_element, {2, 9}},
        {"dim 0 = bn(res = 16);", errc::unknown_parameter, {2, 12}},
        {"dim 0 = bn(resolution = 16, resolution = 16);", errc::duplicate_parameter, {2, 29}},
        {"dim 0 = bn(resolution = 2);", errc::bad_value, {2, 25}},
        {"dim 0 = bn(resolution = 131072);", errc::bad_value, {2, 25}},
        {"dim 0 = bn(resolution = big);", errc::bad_value, {2, 25}},
        {"dim 0 = whitenet(points = 8);", errc::bad_value, {2, 27}},
        // The largest net whose order and design digits fit V: 4^8 points.
        {"spp 1; dim 0 = whitenet(points = 262144);", errc::bad_value, {2, 34}},
        {"dim 0 = jg { shuffle = start; };", errc::unknown_role, {2, 14}},
        {"dim 0 = jg { sequence = start; };", errc::role_not_accepted, {2, 14}},
        {"dim 0 = start { order = start; };", errc::role_not_accepted, {2, 17}},
        {"dim 0 = jg { jitter = start; jitter = start; };", errc::duplicate_role, {2, 30}},
        {"dim 0 = jg { order = sobol2; };", errc::invalid_provider, {2, 22}},
        {"dim 0 = jg { order = start1; };", errc::invalid_provider, {2, 22}},
        {"dim 0 = jg { jitter = disc; };", errc::invalid_provider, {2, 23}},
        {"dim 0 = cmj { order = triangle; };", errc::invalid_provider, {2, 23}},
        {"dim 0 = jg { order = bogus; };", errc::unknown_element, {2, 22}},
        {"dim 0 = jg { order = bn(q = 1); };", errc::unknown_parameter, {2, 25}},
        {"dim 0 = start; dim 0 = start1;", errc::dimension_bound_twice, {2, 16}},
        {"dims 0, 1 = o2; dims 1..3 = start;", errc::dimension_bound_twice, {2, 17}},
        {"pairs 0..3 = o2; dim 2 = start;", errc::dimension_bound_twice, {2, 18}},
        {"dims 5..3 = start;", errc::bad_value, {2, 9}},
        {"dim 99999999999999999999 = start;", errc::bad_value, {2, 5}},
        {"dims 250..256 = start;", errc::dimension_out_of_range, {2, 1}},
        {"dims 2, 4 = o2;", errc::unaligned_pair, {2, 1}},
        {"pairs 1..4 = o2;", errc::unaligned_pair, {2, 1}},
        {"pairs 0..2 = o2;", errc::unaligned_pair, {2, 1}},
        {"pairs 0..3 = start;", errc::binding_kind_mismatch, {2, 1}},
        {"dims 0, 1 = jg;", errc::binding_kind_mismatch, {2, 1}},
        {"dim 0 = start as x; dim 1 = start as x;", errc::duplicate_subspace, {2, 38}},
        {"dims 0..3 = start as x; pairs 4..7 = o2 as x;", errc::duplicate_subspace, {2, 44}},
        {"dim 7 = start as d2; dims 0..3 = start;", errc::duplicate_subspace, {2, 22}},
        {"pairs 0..3 = o2; dim 4 = start as d2;", errc::duplicate_subspace, {2, 35}},
        {"dim 0 = start as film;", errc::reserved_subspace, {2, 18}},
        {"dim 0 = disc(base = bn);", errc::bad_value, {2, 21}},
        {"dim 0 = triangle(base = 4);", errc::bad_value, {2, 25}},
        {"dim 0 = disc(bias = cmj);", errc::unknown_parameter, {2, 14}},
        {"spp 1048576; dim 0 = cmj;", errc::bit_budget_exceeded, {2, 14}},
        {"spp 1048576; dim 0 = disc(base = cmj);", errc::bit_budget_exceeded, {2, 14}},
        {"spp 131072; dim 0 = disc;", errc::bit_budget_exceeded, {2, 13}}, // the default base is CMJ
        {"spp 262144; dim 0 = triangle(base = cmj);", errc::bit_budget_exceeded, {2, 13}},
        {"spp 1048576; dim 0 = whitenet;", errc::bit_budget_exceeded, {2, 14}},
        {"spp 4096; dim 0 = bn(resolution = 16384) { jitter = bn(resolution = 256); };",
         errc::bit_budget_exceeded,
         {2, 11}},
    };
    for (const auto& c : cases) {
        const error e = first_error(with(c.body));
        EXPECT_EQ(code_name(e.code), code_name(c.code)) << c.body;
        EXPECT_EQ(e.at, c.at) << c.body;
    }
}

// A bad value says what the value must be, by the setting's or parameter's type.
TEST(Check, ABadValueNamesTheRuleItBreaks) {
    const std::pair<const char*, rule> cases[] = {
        {"spp 24;", rule::value_must_be_a_power_of_two},
        {"spp sz;", rule::value_must_be_a_power_of_two},
        {"dim 0 = bn(resolution = 8);", rule::value_must_be_a_power_of_four},
        {"seed 18446744073709551616;", rule::value_must_be_an_integer_in_range},
        {"sequence halton;", rule::value_must_be_one_of_the_choices},
        {"dim 99999999999999999999 = start;", rule::dimension_must_fit_64_bits},
        {"dims 5..3 = start;", rule::last_dimension_must_not_be_below_the_first},
    };
    for (const auto& [body, broken] : cases) {
        const error e = first_error(with(body));
        EXPECT_EQ(e.code, errc::bad_value) << body;
        EXPECT_EQ(e.broken, broken) << body << ": " << e.message();
    }
}

TEST(Check, NamesThatAreNotErrors) {
    EXPECT_TRUE(first_error(with("pairs 0..3 = o2; dim 4 = start as d1;")).code == errc::none);
    EXPECT_TRUE(first_error(with("dims 0..3 = start; dim 4 = start as d04;")).code == errc::none);
    EXPECT_TRUE(first_error(with("dim 0 = start as films; dim 1 = start as Film;")).code == errc::none);
    EXPECT_TRUE(first_error(with("dim 0 = o2; dims 2..5 = o2;")).code == errc::none); // o2 binds both ways
}

// A disc or triangle takes its base's bit budget: CMJ's code digits count, StART has none.
TEST(Check, ABaseBringsItsDesignDigits) {
    EXPECT_TRUE(first_error(with("spp 65536; dim 0 = disc(base = cmj); dim 1 = triangle(base = cmj);")).code ==
                errc::none);
    EXPECT_TRUE(first_error(with("spp 1048576; dim 0 = disc(base = start); dim 1 = triangle;")).code == errc::none);
}

TEST(Check, SamplerNamesThatAreCppKeywords) {
    EXPECT_EQ(first_error("sampler struct {}"), (error{errc::keyword_sampler_name, {1, 9}}));
    EXPECT_EQ(first_error("sampler co_await {}"), (error{errc::keyword_sampler_name, {1, 9}}));
    EXPECT_TRUE(parse(std::string_view("sampler structure {}")).ok());
}

// Names that are macros or reserved identifiers would break the generated header (nile compile):
// one of each list and rule of cpp_reserved_names.hpp, and names close to them that are fine.
TEST(Check, SamplerNamesThatAreCppMacrosOrReserved) {
    for (const char* name :
         {"linux",         "unix",         "NULL",         "errno",      "assert", "stdout",  "va_arg",
          "alloca",        "EOF",          "EXIT_FAILURE", "E2BIG",      "SIGINT", "SIG_IGN", "LC_ALL",
          "FE_ALL_EXCEPT", "TIME_UTC",     "FLT_MAX",      "FP_NAN",     "PRId64", "SCNxPTR", "INT_MAX",
          "UINT64_C",      "INTPTR_WIDTH", "si_pid",       "_Upper",     "a__b",   "__x",     "trailing_",
          "BIG_ENDIAN",    "PATH_MAX",     "SCHED_RR",     "BOOST_JOIN", "PRIME",  "FIG1",    "A"}) {
        const std::string spec = std::string("sampler ") + name + " {}";
        EXPECT_EQ(first_error(spec), (error{errc::reserved_sampler_name, {1, 9}})) << name;
    }
    for (const char* name : {"Linux", "unix2", "nullptr_like", "Errno", "Eof", "Signal", "Prime", "Int", "INTERIOr",
                             "_lower", "a_b", "std", "size_t", "main", "fig1", "Fig1"}) {
        const std::string spec = std::string("sampler ") + name + " {}";
        EXPECT_TRUE(parse(std::string_view(spec)).ok()) << name;
    }
}

TEST(Check, SobolHasItsTableSizeAndOnlyThePairZeroOne) {
    EXPECT_TRUE(parse(with("sequence sobol; dims 0, 1 = o2; dim 3666 = start;")).ok());
    EXPECT_EQ(first_error(with("sequence sobol; dim 3667 = start;")).code, errc::dimension_out_of_range);
    EXPECT_EQ(first_error(with("sequence sobol; pairs 0..3 = o2;")).code, errc::unaligned_pair);
    EXPECT_EQ(first_error(with("sequence sobol; dims 2, 3 = o2;")).code, errc::unaligned_pair);
    EXPECT_EQ(first_error(with("dim 256 = start;")).code, errc::dimension_out_of_range);
    // Settings apply wherever they stand: the sequence is known before any binding is checked.
    EXPECT_TRUE(parse(with("dim 300 = start; sequence sobol;")).ok());
}

TEST(Check, ErrorsComeInSourceOrderSettingsFirst) {
    EXPECT_EQ(first_error(with("dim 0 = nope; colour 1;")).code, errc::unknown_setting);
    EXPECT_EQ(first_error(with("dim 0 = nope; dim 0 = start;")).code, errc::unknown_element);
}

TEST(Check, TheBitBudgetIsRecheckedForAnotherSpp) {
    const spec_ast ast = parse(with("dim 0 = cmj; dim 1 = bn(resolution = 65536);"));
    ASSERT_TRUE(ast.ok());
    EXPECT_FALSE(check(ast, 1 << 16)); // cmj 8 + 8, bn 8 + 8 digits: fits 16
    EXPECT_EQ(check(ast, 1 << 17), (error{errc::bit_budget_exceeded, {2, 1}}));
    EXPECT_EQ(check(ast, 12), (error{errc::bad_value, {}}));
    EXPECT_EQ(check(ast, std::uint64_t{1} << 21), (error{errc::bad_value, {}}));
}

TEST(Check, WhitenetPointsDefaultToTheSpp) {
    const spec_ast ast = parse(with("dim 0 = whitenet;"));
    ASSERT_TRUE(ast.ok());
    EXPECT_FALSE(check(ast, 1 << 16));
    EXPECT_EQ(check(ast, 1 << 18).code, errc::bit_budget_exceeded); // 9 order + 9 design digits
    // Given points stay fixed when spp changes.
    EXPECT_FALSE(check(parse(with("dim 0 = whitenet(points = 16);")), 1 << 20));
}

/// The catalogue's elements without its static-order hook.
struct unhooked_catalogue : static_order_unchecked {
    static constexpr const element_info* find_element(std::string_view name) noexcept {
        return nile::catalogue_rules::find_element(name);
    }
};

// The element layer plugs its static-interval-order check in here (element/catalogue.hpp).
TEST(Check, TheStaticOrderHookRunsAfterTheRegistryChecks) {
    constexpr std::string_view text = "sampler s { dim 0 = start; dim 1 = sobol2; }";
    EXPECT_TRUE(nile::spec::parse<unhooked_catalogue>(text).ok());
    EXPECT_EQ(nile::spec::parse<nile::catalogue_rules>(text).err, (error{errc::static_order_violation, {1, 36}}));
    EXPECT_EQ(nile::spec::parse<nile::catalogue_rules>("sampler s { dim 1 = sobol2 as film; }").err.code,
              errc::reserved_subspace);
}

} // namespace
