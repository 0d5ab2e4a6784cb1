// NILE_EXPECT: this subspace is an array: use get<.+name.+>\(index\)
// An array subspace asked for without an index must not compile, with the static assertion saying
// how to ask for it.
#include "nile/sampler/sampler.hpp"

using demo = nile::sampler<R"nile(sampler demo { dims 16..19 = start as bounce; })nile">;

#ifdef NILE_COMPILE_FAIL_CONTROL
float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"bounce">(0).x;
}
#else
float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"bounce">().x;
}
#endif
