// The plan (sampler/plan.hpp) as compile (sampler/compile.hpp) builds it from a checked spec:
// settings as enums, each binding's facts and name, the element tree with resolved parameters,
// catalogue indices and provider links; the subspace lookup on it; and the spp re-check it holds,
// which must give exactly what the full spec check gives with that spp, for every spp.
#include "example_specs.hpp"

#include "nile/element/catalogue.hpp"
#include "nile/runtime/spec_parser.hpp"
#include "nile/sampler/compile.hpp"
#include "nile/sampler/plan.hpp"
#include "nile/spec/diagnose.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace {

using nile::catalogue_rules;
using nile::plan_node;
using nile::sampler_plan;

template <nile::spec::fixed_string Text>
inline constexpr sampler_plan plan_of = nile::compile<catalogue_rules>(nile::spec::checked_ast<Text, catalogue_rules>);

constexpr std::size_t listed(std::string_view name) noexcept {
    return catalogue_rules::index(name);
}

// Settings: decoded into enums and numbers, defaults where the spec gives none.
constexpr const sampler_plan& with_settings =
    plan_of<"sampler s { sequence sobol; pixels morton; spp 64; seed 9; dims 0, 1 = o2; }">;
static_assert(with_settings.settings.sequence == nile::sequence_kind::sobol);
static_assert(with_settings.settings.pixels == nile::pixel_order::morton);
static_assert(with_settings.settings.spp == 64 && with_settings.settings.seed == 9);
constexpr const sampler_plan& defaults = plan_of<"sampler s { dim 0 = start; }">;
static_assert(defaults.settings.sequence == nile::sequence_kind::sz);
static_assert(defaults.settings.pixels == nile::pixel_order::zorder);
static_assert(defaults.settings.spp == 16 && defaults.settings.seed == 0);
static_assert(defaults.sampler.view() == "s");

// Bindings: where their elements' dimensions start and step, how many, pairs, names, arrays.
constexpr const sampler_plan& layout = plan_of<"sampler s { dim 0 = start as lens; pairs 2..5 = o2 as pair; "
                                               "dims 6..9 = start; dims 10..12 = start1 as bounce; }">;
static_assert(layout.binding_count == 4);
static_assert(layout.bindings[0].facts.first == 0 && layout.bindings[0].facts.count == 1 &&
              !layout.bindings[0].facts.pair && layout.bindings[0].named && !layout.bindings[0].array);
static_assert(layout.bindings[1].facts.first == 2 && layout.bindings[1].facts.step == 2 &&
              layout.bindings[1].facts.count == 2 && layout.bindings[1].facts.pair && layout.bindings[1].array);
static_assert(layout.bindings[2].facts.first == 6 && layout.bindings[2].facts.step == 1 &&
              layout.bindings[2].facts.count == 4 && !layout.bindings[2].named && !layout.bindings[2].array);
static_assert(layout.bindings[3].subspace.view() == "bounce" && layout.bindings[3].array &&
              layout.bindings[3].facts.count == 3);
static_assert(layout.dimensions_read == 13);
static_assert(plan_of<"sampler s { dims 4, 5 = o2; dim 0 = start; }">.dimensions_read == 6);

// The element tree: catalogue indices, every parameter resolved (the declared default where the
// spec gives none; a choice as the catalogue index of the element it names), providers by role.
constexpr const sampler_plan& tree =
    plan_of<"sampler s { dim 0 = jg { jitter = bn(resolution = 64); }; dim 1 = triangle(base = cmj); "
            "dim 2 = bn; dim 3 = whitenet(seed = 4); }">;
static_assert(tree.node_count == 5);
static_assert(tree.nodes[0].catalogue_index == listed("jg") && tree.nodes[0].kind.view() == "jg");
static_assert(tree.nodes[0].providers[static_cast<std::size_t>(nile::spec::role::jitter)] == 1);
static_assert(tree.nodes[0].providers[static_cast<std::size_t>(nile::spec::role::order)] == plan_node::none);
static_assert(tree.nodes[1].catalogue_index == listed("bn") && tree.nodes[1].params[0] == 64);
static_assert(tree.bindings[1].root == 2 && tree.nodes[2].params[0] == listed("cmj"));
constexpr const nile::spec::parameter_info& disc_base = catalogue_rules::find_element("disc")->params[0];
static_assert(plan_of<"sampler s { dim 0 = disc; }">.nodes[0].params[0] ==
              listed(disc_base.choices[disc_base.fallback]));
static_assert(tree.nodes[3].params[0] == catalogue_rules::find_element("bn")->params[0].fallback);
static_assert(tree.nodes[4].catalogue_index == listed("whitenet") && tree.nodes[4].params[1] == 4);

// Subspace lookup: `as` names, default names of unnamed bindings (the first dimension of each
// element only, without leading zeros), arrays by their name alone.
static_assert(nile::find_subspace(layout, "lens").binding == 0);
static_assert(nile::find_subspace(layout, "pair").binding == 1 && nile::find_subspace(layout, "pair").count == 2);
static_assert(nile::find_subspace(layout, "d8").binding == 2 && nile::find_subspace(layout, "d8").first == 2);
static_assert(!nile::find_subspace(layout, "d0").found()); // bound, but named lens
static_assert(!nile::find_subspace(layout, "d08").found() && !nile::find_subspace(layout, "d13").found());
static_assert(!nile::find_subspace(layout, "bounce[0]").found());
constexpr const sampler_plan& unnamed_pairs = plan_of<"sampler s { pairs 0..5 = o2; }">;
static_assert(nile::find_subspace(unnamed_pairs, "d4").first == 2);
static_assert(!nile::find_subspace(unnamed_pairs, "d3").found()); // the second dimension of a pair

// The re-check at another spp, against the full check with that spp, at every spp from 1 to the
// largest the setting allows and one past it, at 0 and at a few that are not powers of two.
void expect_recheck_agrees(const std::string& text, const std::string& where) {
    SCOPED_TRACE(where);
    const nile::spec::spec_ast ast = nile::runtime::parse_spec(text);
    ASSERT_TRUE(ast.ok()) << ast.err.message();
    const sampler_plan plan = nile::compile<catalogue_rules>(ast);
    for (unsigned m = 0; m <= 21; ++m) {
        const std::uint64_t spp = std::uint64_t{1} << m;
        const nile::spec::error full =
            spp == plan.settings.spp ? nile::spec::error{} : nile::spec::check<catalogue_rules>(ast, spp);
        const nile::spec::error rechecked = nile::spp_override_error(plan, spp);
        EXPECT_EQ(rechecked.code, full.code) << "spp " << spp;
        EXPECT_EQ(rechecked.at, full.at) << "spp " << spp;
        EXPECT_EQ(rechecked.broken, full.broken) << "spp " << spp;
    }
    // 0 stands for the spec's own spp in both; the rest are no design spp.
    EXPECT_EQ(nile::spp_override_error(plan, 0), nile::spec::check<catalogue_rules>(ast, 0));
    for (const std::uint64_t spp : {3u, 24u, 1000u})
        EXPECT_EQ(nile::spp_override_error(plan, spp).code, nile::spec::errc::bad_value) << "spp " << spp;
    // Default names: the plan's rule (binding_facts) and the checks' (spec::detail::names_dimension)
    // give every unnamed binding the same dimensions.
    for (std::size_t b = 0; b < ast.binding_count; ++b)
        for (std::uint64_t d = 0; d < 300; ++d)
            EXPECT_EQ(plan.bindings[b].facts.starts_element_at(d),
                      nile::spec::detail::names_dimension(ast.bindings[b], d))
                << "binding " << b << ", dimension " << d;
}

TEST(Plan, TheSppRecheckIsTheFullCheckAtEverySpp) {
    // Budgets that break at different spp: cmj's code digits grow with spp as its order digits
    // do; bn's and whitenet's are fixed unless they follow spp; nested providers add theirs.
    expect_recheck_agrees("sampler s { dim 0 = cmj; dim 1 = start; }", "cmj");
    expect_recheck_agrees("sampler s { spp 4; dim 0 = start; dim 1 = bn(resolution = 4096); dim 2 = cmj; }", "bn");
    expect_recheck_agrees("sampler s { dim 0 = whitenet; dim 1 = whitenet(points = 256); }", "whitenet");
    expect_recheck_agrees("sampler s { dim 0 = cmj { order = cmj; jitter = bn(resolution = 256); }; }", "nested");
    expect_recheck_agrees("sampler s { dim 0 = triangle(base = cmj); dim 1 = disc; }", "bases");
    expect_recheck_agrees("sampler s { dims 0, 1 = o2; dims 2..5 = start1; pairs 6..11 = o2; }", "o2");
#define NILE_EXAMPLE(stem) expect_recheck_agrees(nile::test::examples::stem, #stem);
    NILE_EXAMPLE_SPECS(NILE_EXAMPLE)
#undef NILE_EXAMPLE
}

// A budget the plan records, by hand: cmj at m uses (m + 1) / 2 order and as many code digits of
// its 16, so it holds to m = 16 and breaks at 2^17 with the binding's location.
TEST(Plan, RecordsTheLargestSppEachBindingHolds) {
    constexpr const sampler_plan& p = plan_of<"sampler s { dim 0 = start; dim 1 = cmj; }">;
    static_assert(p.bindings[0].max_log2_spp == 20 && p.bindings[1].max_log2_spp == 16);
    EXPECT_FALSE(nile::spp_override_error(p, std::uint64_t{1} << 16));
    const nile::spec::error e = nile::spp_override_error(p, std::uint64_t{1} << 17);
    EXPECT_EQ(e.code, nile::spec::errc::bit_budget_exceeded);
    EXPECT_EQ(e.at.line, 1u);
    EXPECT_EQ(e.at.column, 28u);
}

} // namespace
