// NILE_EXPECT: this subspace is not an array: use get<.+name.+>\(\) without an index
// A scalar subspace asked for with an index must not compile, with the static assertion saying
// how to ask for it.
#include "one_subspace.hpp"

#ifndef NILE_COMPILE_FAIL_CONTROL
float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"light">(0).x;
}
#endif
