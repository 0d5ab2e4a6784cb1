// NILE_EXPECT: nile::spec::expected_semicolon_after_binding_at<3, 1>.*NILE spec: expected ..' after the binding|NILE spec: expected ..' after the binding.*nile::spec::expected_semicolon_after_binding_at<3, 1>
// A binding without its ';' must not compile; the static assertion, in a type named after the
// rule, says what was expected after what, at the token where it was expected.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start as lens;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = start as lens
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
