// NILE_EXPECT: no_subspace_named<nile::spec::fixed_string<5>\{"lens"\}>
// Asking a typed sampler for a subspace its spec does not define is a compile error that names it.
#include "nile/sampler/sampler.hpp"

using s = nile::sampler<"sampler s { dim 0 = start as light; }">;

int main() {
    const auto sample = s{nile::image{2, 2}}.pixel(0, 0).sample(0);
#ifdef NILE_COMPILE_FAIL_CONTROL
    return sample.get<"light">().x < 1.0f ? 0 : 1;
#else
    return sample.get<"lens">().x < 1.0f ? 0 : 1;
#endif
}
