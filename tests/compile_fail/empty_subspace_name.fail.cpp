// NILE_EXPECT: the spec defines no subspace of this name
// The empty name is no subspace either: get<"">() must not compile (and so not return void); the
// control asks for the subspace the spec defines.
#include "nile/sampler/sampler.hpp"

using demo = nile::sampler<R"nile(sampler demo { dim 0 = start as light; })nile">;

#ifdef NILE_COMPILE_FAIL_CONTROL
float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"light">().x;
}
#else
float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"">().x;
}
#endif
