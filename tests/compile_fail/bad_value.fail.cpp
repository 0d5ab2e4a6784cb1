// NILE_EXPECT: spec_error_at<nile::spec::errc::bad_value, 2, 7>
// A spec with an spp that is not a power of two must not compile; the static assertion names the error and its position.
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp 32;
  dim 0 = start;
})nile">;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp 24;
  dim 0 = start;
})nile">;
#endif
static_assert(spec.binding_count > 0);
