// The one catalogue list (element/catalogue.hpp) and everything folded from it agree: the table
// the spec checks read, the element the typed and the dynamic factories build for a spec that
// gives no parameters and no providers (the declared defaults are the type's defaults). The
// evaluation's configurations: eval/configurations_test.cpp; docs/REFERENCE.md: reference_test.cpp.
#include "nile/element/catalogue.hpp"
#include "nile/runtime/spec_parser.hpp"
#include "nile/sampler/compile.hpp"
#include "nile/sampler/dynamic_elements.hpp"
#include "nile/sampler/element_factory.hpp"
#include "nile/spec/diagnose.hpp"
#include "nile/spec/fixed_string.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>

namespace {

using nile::catalogue;
using nile::catalogue_rules;
using nile::element::start;

template <class... Elements>
constexpr bool checker_table_is_the_list(nile::element_list<Elements...>) {
    std::size_t i = 0;
    return ((catalogue_rules::find_element(Elements::spec_entry.name) == &catalogue_rules::elements[i++]) && ...);
}
// Every choice of an element's choice parameter names a catalogue element: the factories build it
// (a name outside the list would be an obscure error deep in the typed factory).
constexpr bool choices_name_elements() {
    for (const auto& e : catalogue_rules::elements)
        for (std::size_t i = 0; i != e.param_count; ++i)
            if (e.params[i].type == nile::spec::value_type::choice)
                for (const std::string_view c : e.params[i].choices)
                    if (!c.empty() && catalogue_rules::find_element(c) == nullptr) return false;
    return true;
}
static_assert(choices_name_elements());

// The table is built from the list, so this holds exactly when no two elements share a name.
static_assert(checker_table_is_the_list(catalogue{}), "each name is found, as its own entry: no two share a name");

// A spec naming an element alone builds the catalogue's default instance in the typed factory,
// with its providers held const (element_factory.hpp's typed_node).
template <nile::spec::fixed_string Text>
inline constexpr nile::sampler_plan
    plan_of = nile::compile<catalogue_rules>(nile::spec::checked_ast<Text, catalogue_rules>);
template <const nile::sampler_plan& Plan>
using built = decltype(nile::detail::make_element<Plan, 0>());
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = raw; }">>, nile::element::raw>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = start1; }">>, nile::element::start1>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = start; }">>, nile::element::start>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = jg; }">>, nile::element::jg<const start, const start>>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = cmj; }">>,
                             nile::element::cmj<const start, const start, const start>>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = bn; }">>, nile::element::bn<const start>>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = whitenet; }">>, nile::element::whitenet<const start>>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = triangle; }">>, nile::element::triangle<>>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = disc; }">>, nile::element::disc<>>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = o2; }">>, nile::element::o2>);
// Its parameters and providers as the spec gives them.
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = disc(base = start); }">>,
                             nile::element::disc<nile::element::start>>);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = jg { jitter = bn(resolution = 64); }; }">>,
                             nile::element::jg<const start, const nile::element::bn<const start>>>);
static_assert(nile::detail::make_element<plan_of<"sampler s { dim 0 = bn(resolution = 64); }">, 0>().resolution() ==
              64);
static_assert(
    nile::detail::make_element<plan_of<"sampler s { dim 0 = whitenet(points = 256, seed = 9); }">, 0>().seed() == 9);
static_assert(nile::detail::make_element<plan_of<"sampler s { dims 0, 1 = o2(seed = 5); }">, 0>().seed == 5);
static_assert(nile::detail::make_element<plan_of<"sampler s { dim 0 = whitenet(points = 256, seed = 9); }">, 0>()
                  .points() == 256);
// The largest net the checks admit is one the element accepts.
static_assert(nile::detail::make_element<plan_of<"sampler s { spp 1; dim 0 = whitenet(points = 65536); }">, 0>()
                  .points() == 65536);
static_assert(std::is_same_v<built<plan_of<"sampler s { dim 0 = triangle(base = cmj); }">>,
                             nile::element::triangle<nile::element::cmj<>>>);

/// The type the dynamic factory builds for the spec's first binding.
std::string dynamic_type(const std::string& spec) {
    const nile::spec::spec_ast ast = nile::runtime::parse_spec(spec);
    EXPECT_TRUE(ast.ok()) << spec;
    const nile::sampler_plan plan = nile::compile<catalogue_rules>(ast);
    return nile::visit_dynamic_element(plan, 0, [](const auto& e) -> std::string { return typeid(e).name(); });
}

// The dynamic factory builds the list's own types (plain providers where the typed factory holds
// them const), and the spec's parameters and providers.
TEST(Catalogue, TheDynamicFactoryBuildsTheCataloguesTypes) {
    for (std::size_t i = 0; i < catalogue_rules::elements.size(); ++i) {
        const std::string_view name = catalogue_rules::elements[i].name;
        if (name == "sobol2") continue; // rejected by the checks: no spec builds it
        const std::string spec = "sampler s { dim 0 = " + std::string{name} + "; }";
        const std::string expected = [&] {
            std::string out;
            [&]<class... Elements>(nile::element_list<Elements...>) {
                std::size_t k = 0;
                ((k++ == i ? (out = typeid(Elements).name(), 0) : 0), ...);
            }(catalogue{});
            return out;
        }();
        EXPECT_EQ(dynamic_type(spec), expected) << name;
    }
    EXPECT_EQ(dynamic_type("sampler s { dim 0 = disc(base = start); }"),
              typeid(nile::element::disc<nile::element::start>).name());
    EXPECT_EQ(dynamic_type("sampler s { dim 0 = triangle(base = cmj); }"),
              typeid(nile::element::triangle<nile::element::cmj<>>).name());
    EXPECT_EQ(dynamic_type("sampler s { spp 1; dim 0 = whitenet(points = 65536); }"),
              typeid(nile::element::whitenet<>).name());
    // Providers other than StART go through dynamic_provider.
    EXPECT_EQ(dynamic_type("sampler s { dim 0 = jg { jitter = bn; }; }"),
              (typeid(nile::element::jg<nile::dynamic_provider, nile::dynamic_provider>).name()));
    EXPECT_EQ(dynamic_type("sampler s { dim 0 = jg { jitter = start; }; }"), typeid(nile::element::jg<>).name());
}

} // namespace
