// NILE_EXPECT: nile::spec::unknown_element_at<2, 11>.*NILE spec: unknown element|NILE spec: unknown element.*nile::spec::unknown_element_at<2, 11>
// A spec with a misspelt element must not compile; the static assertion, in a type named after the rule, states the rule and its position.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = strat;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
