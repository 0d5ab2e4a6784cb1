// NILE_EXPECT: nile::spec::value_must_be_a_power_of_four_in<4, 65536>::at<3, 27>.*NILE spec: bad value: it must be a power of four in|NILE spec: bad value: it must be a power of four in.*nile::spec::value_must_be_a_power_of_four_in<4, 65536>::at<3, 27>
// A parameter value outside its element's rule must not compile; the assertion's type carries the parameter's range.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start;
  dim 1 = bn(resolution = 16);
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start;
  dim 1 = bn(resolution = 8);
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
