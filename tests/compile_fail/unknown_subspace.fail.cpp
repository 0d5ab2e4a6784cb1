// NILE_EXPECT: no_subspace_named<.*("lens"|108, 101, 110, 115, 0)
// Asking a typed sampler for a subspace its spec does not define must not compile; the static
// assertion's instantiation names the subspace (g++ spells the string, clang its character codes).
#include "one_subspace.hpp"

#ifndef NILE_COMPILE_FAIL_CONTROL
float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"lens">().x;
}
#endif
