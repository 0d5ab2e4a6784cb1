// NILE_EXPECT: nile::spec::value_must_be_a_power_of_two_in<1, 1048576>::at<2, 7>.*NILE spec: bad value: it must be a power of two in|NILE spec: bad value: it must be a power of two in.*nile::spec::value_must_be_a_power_of_two_in<1, 1048576>::at<2, 7>
// A spec with an spp that is not a power of two must not compile; the static assertion, in a type named after the rule and the setting's range, states the rule, the range and the position.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp 32;
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp 24;
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
