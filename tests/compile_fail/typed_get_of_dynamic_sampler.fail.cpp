// NILE_EXPECT: get<.+name.+>\(\) needs a typed sampler
// The front's get<"name">() is the typed sampler's: a dynamic sampler's sample says to name the
// subspace at run time instead; the control does.
#include "nile/sampler/dynamic_sampler.hpp"

float first(const nile::dynamic_sampler& d) {
#ifdef NILE_COMPILE_FAIL_CONTROL
    return std::get<nile::value2>(d.pixel(0, 0).sample(0).get("a")).x;
#else
    return d.pixel(0, 0).sample(0).get<"a">().x;
#endif
}
