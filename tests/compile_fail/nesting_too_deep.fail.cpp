// NILE_EXPECT: nile::spec::capacity_exceeded_at<2, 219>.*NILE spec: spec larger than the parser.s capacity|NILE spec: spec larger than the parser.s capacity.*nile::spec::capacity_exceeded_at<2, 219>
// Elements nest at most 16 levels (capacity::nesting): the constexpr parser stops at the 17th,
// a capacity error at its name, rather than recurse on (past the compiler's constexpr depth).
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = start; }; }; }; }; }; }; }; }; }; }; }; }; }; }; };
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler s {
  dim 0 = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = jg { order = start; }; }; }; }; }; }; }; }; }; }; }; }; }; }; }; };
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
