// NILE_EXPECT: nile::spec::expected_subspace_name_at<2, 19>.*NILE spec: expected a subspace name after .as.|NILE spec: expected a subspace name after .as..*nile::spec::expected_subspace_name_at<2, 19>
// A spec with a missing subspace name after as must not compile; the static assertion, in a type named after the rule, states the rule and its position.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start as;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
