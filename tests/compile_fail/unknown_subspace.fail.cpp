// NILE_EXPECT: name<'l', 'e', 'n', 's'>.*subspaces<(nile::detail::)?name<'l', 'i', 'g', 'h', 't'>.*the spec defines no subspace of this name
// Asking a typed sampler for a subspace its spec does not define must not compile; the first line
// of the diagnostic names the subspace asked for and lists the spec's, as types whose arguments
// are characters (g++ 12 and clang 14 both print them as text).
#include "one_subspace.hpp"

#ifndef NILE_COMPILE_FAIL_CONTROL
float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"lens">().x;
}
#endif
