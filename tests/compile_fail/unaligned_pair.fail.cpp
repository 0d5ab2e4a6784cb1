// NILE_EXPECT: nile::spec::unaligned_pair_at<2, 3>.*NILE spec: not an aligned pair of dimensions|NILE spec: not an aligned pair of dimensions.*nile::spec::unaligned_pair_at<2, 3>
// A spec with an O2 pair on unaligned dimensions must not compile; the static assertion, in a type named after the rule, states the rule and its position.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dims 2, 3 = o2 as bsdf;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dims 1, 2 = o2 as bsdf;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
