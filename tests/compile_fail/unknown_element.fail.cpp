// NILE_EXPECT: spec_error_at<nile::spec::errc::unknown_element, 2, 11>
// A spec with a misspelt element must not compile; the static assertion names the error and its position.
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start;
})nile">;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = strat;
})nile">;
#endif
static_assert(spec.binding_count > 0);
