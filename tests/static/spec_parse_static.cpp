// The constexpr front end, checked while compiling: valid specs parse (also through checked_ast),
// bad ones return their error value, so this translation unit compiles when all hold.
#include "nile/spec/diagnose.hpp"
#include "support/catalogue_spec.hpp"

#include "example_specs.hpp" // generated from examples/specs/*.nile

namespace {

using namespace nile::spec;
using nile::test::check;
using nile::test::checked_ast;
using nile::test::parse;

constexpr spec_ast fig1 = parse<nile::test::examples::fig1>();
static_assert(fig1.ok());
static_assert(fig1.binding_count == 11 && fig1.element_count == 12 && fig1.setting_count == 4);
static_assert(fig1.elements[2].kind.view() == "start" && fig1.elements[2].role.view() == "order");
static_assert(fig1.bindings[9].target == target_kind::dims_range && fig1.bindings[9].subspace.view() == "bounce");

// checked_ast compiles for a valid spec and is the same AST.
static_assert(checked_ast<"sampler demo { spp 16; dim 0 = start as light; dims 2,3 = o2 as bsdf; }">.binding_count ==
              2);
static_assert(checked_ast<"sampler d { dim 0 = start; }"> == parse<"sampler d { dim 0 = start; }">());

template <fixed_string Text>
constexpr bool fails_with(errc code, std::uint32_t line, std::uint32_t column) {
    constexpr error e = parse<Text>().err;
    return e.code == code && e.at.line == line && e.at.column == column;
}

// Line 1, column 1 is the literal's first character.
static_assert(fails_with<"sampler s { dim 0 = start as ; }">(errc::syntax_error, 1, 30));
static_assert(fails_with<"\n  sampler s {\n\tdim 0 = nope; }">(errc::unknown_element, 3, 10));
static_assert(fails_with<"sampler s { colour 1; }">(errc::unknown_setting, 1, 13));
static_assert(fails_with<"sampler s { dim 0 = bn(res = 16); }">(errc::unknown_parameter, 1, 24));
static_assert(fails_with<"sampler s { dim 0 = jg { shuffle = start; }; }">(errc::unknown_role, 1, 26));
static_assert(fails_with<"sampler s { spp 8; spp 8; }">(errc::duplicate_setting, 1, 20));
static_assert(fails_with<"sampler s { spp 12; }">(errc::bad_value, 1, 17));
static_assert(fails_with<"sampler s { seed 18446744073709551616; }">(errc::bad_value, 1, 18));
static_assert(fails_with<"sampler s { dim 1 = start; dims 0..3 = start; }">(errc::dimension_bound_twice, 1, 28));
static_assert(fails_with<"sampler s { dim 256 = start; }">(errc::dimension_out_of_range, 1, 13));
static_assert(fails_with<"sampler s { dims 3, 4 = o2; }">(errc::unaligned_pair, 1, 13));
static_assert(fails_with<"sampler s { pairs 0..3 = jg; }">(errc::binding_kind_mismatch, 1, 13));
static_assert(fails_with<"sampler s { dim 0 = start as a; dim 1 = start as a; }">(errc::duplicate_subspace, 1, 50));
static_assert(fails_with<"sampler s { dim 0 = start as film; }">(errc::reserved_subspace, 1, 30));
static_assert(fails_with<"sampler int { }">(errc::keyword_sampler_name, 1, 9));
static_assert(fails_with<"sampler unix { }">(errc::reserved_sampler_name, 1, 9));
static_assert(fails_with<"sampler s { dim 0 = bn { order = start; }; }">(errc::role_not_accepted, 1, 26));
static_assert(fails_with<"sampler s { dim 0 = jg { order = o2; }; }">(errc::invalid_provider, 1, 34));
static_assert(fails_with<"sampler s { spp 1048576; dim 0 = cmj; }">(errc::bit_budget_exceeded, 1, 26));
static_assert(fails_with<"sampler s { dim 0 = whitenet(points = 16, points = 16); }">(errc::duplicate_parameter, 1,
                                                                                      43));
static_assert(fails_with<"sampler s { dim 0 = jg { order = start; order = start; }; }">(errc::duplicate_role, 1, 41));
static_assert(fails_with<"sampler a_name_of_thirty_three_characters { }">(errc::capacity_exceeded, 1, 9));

// The bit budget against another spp, at compile time.
static_assert(!check(parse<"sampler s { dim 0 = cmj; }">(), 1 << 16));
static_assert(check(parse<"sampler s { dim 0 = cmj; }">(), 1 << 18).code == errc::bit_budget_exceeded);

} // namespace
