// NILE_EXPECT: nile::spec::bit_budget_exceeded_at<3, 3>.*NILE spec: bit budget exceeded|NILE spec: bit budget exceeded.*nile::spec::bit_budget_exceeded_at<3, 3>
// A spec with more order and design digits than CMJ has must not compile; the static assertion, in a type named after the rule, states the rule and its position.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp 65536;
  dim 0 = cmj as c;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp 1048576;
  dim 0 = cmj as c;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
