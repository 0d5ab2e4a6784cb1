// NILE_EXPECT: nile::spec::unknown_setting_at<2, 3>.*NILE spec: unknown setting|NILE spec: unknown setting.*nile::spec::unknown_setting_at<2, 3>
// A spec with an unknown setting must not compile; the static assertion, in a type named after the rule, states the rule and its position.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp 16;
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp_count 16;
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
