// NILE_EXPECT: nile::spec::dimension_bound_twice_at<3, 3>.*NILE spec: a dimension is bound twice|NILE spec: a dimension is bound twice.*nile::spec::dimension_bound_twice_at<3, 3>
// A spec with a dimension bound twice must not compile; the static assertion, in a type named after the rule, states the rule and its position.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dims 0..3 = start as a;
  dim 4 = jg as b;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dims 0..3 = start as a;
  dim 2 = jg as b;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
