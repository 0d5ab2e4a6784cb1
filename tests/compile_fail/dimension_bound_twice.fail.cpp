// NILE_EXPECT: spec_error_at<nile::spec::errc::dimension_bound_twice, 3, 3>
// A spec with a dimension bound twice must not compile; the static assertion names the error and its position.
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dims 0..3 = start as a;
  dim 4 = jg as b;
})nile">;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dims 0..3 = start as a;
  dim 2 = jg as b;
})nile">;
#endif
static_assert(spec.binding_count > 0);
