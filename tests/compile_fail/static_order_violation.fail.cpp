// NILE_EXPECT: nile::spec::static_order_violation_at<2, 11>.*NILE spec: element violates static interval order|NILE spec: element violates static interval order.*nile::spec::static_order_violation_at<2, 11>
// A C++ spec that binds sobol2 must not compile once the catalogue's static-order hook checks it.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 1 = o2 as lens;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 1 = sobol2 as lens;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
