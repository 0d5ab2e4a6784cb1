// NILE_EXPECT: nile::spec::value_must_be_one_of<nile::spec::word<'s', 'z'>, nile::spec::word<'s', 'o', 'b', 'o', 'l'> ?>::at<2, 12>
// A setting's value that is none of its choices must not compile; the assertion's type spells the choices.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  sequence sobol;
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  sequence halton;
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
