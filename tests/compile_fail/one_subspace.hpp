// The sampler of the compile-fail cases that ask for its one subspace, `light`, the wrong way, and
// their common control: asked for the right way, it compiles.
#pragma once

#include "nile/sampler/sampler.hpp"

using demo = nile::sampler<R"nile(sampler demo { dim 0 = start as light; })nile">;

#ifdef NILE_COMPILE_FAIL_CONTROL
inline float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"light">().x;
}
#endif
