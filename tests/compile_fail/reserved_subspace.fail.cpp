// NILE_EXPECT: nile::spec::reserved_subspace_at<2, 20>.*NILE spec: subspace name is reserved|NILE spec: subspace name is reserved.*nile::spec::reserved_subspace_at<2, 20>
// A spec with the reserved subspace name film must not compile; the static assertion, in a type named after the rule, states the rule and its position.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start as lens;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start as film;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
