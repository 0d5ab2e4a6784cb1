// NILE_EXPECT: spec_error_at<nile::spec::errc::unknown_setting, 2, 3>
// A spec with an unknown setting must not compile; the static assertion names the error and its position.
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp 16;
  dim 0 = start;
})nile">;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  spp_count 16;
  dim 0 = start;
})nile">;
#endif
static_assert(spec.binding_count > 0);
