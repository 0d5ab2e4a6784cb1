// NILE_EXPECT: nile::spec::reserved_sampler_name_at<1, 9>.*NILE spec: sampler name is a C\+\+ macro or reserved identifier|NILE spec: sampler name is a C\+\+ macro or reserved identifier.*nile::spec::reserved_sampler_name_at<1, 9>
// A sampler named like a macro (here `linux`, which gcc and clang predefine under -std=gnu++20)
// must not compile, as `nile compile` refuses it: its header would not compile.
#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler linux_sampler {
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#else
constexpr auto& spec = nile::spec::checked_ast<R"nile(sampler linux {
  dim 0 = start;
})nile",
                                               nile::catalogue_rules>;
#endif
static_assert(spec.binding_count > 0);
