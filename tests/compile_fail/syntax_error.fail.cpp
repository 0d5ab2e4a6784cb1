// NILE_EXPECT: spec_error_at<nile::spec::errc::syntax_error, 2, 19>
// A spec with a missing subspace name after as must not compile; the static assertion names the error and its position.
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start;
})nile">;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start as;
})nile">;
#endif
static_assert(spec.binding_count > 0);
