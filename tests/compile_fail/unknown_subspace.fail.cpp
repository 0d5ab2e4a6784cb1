// NILE_EXPECT: name<'l', 'e', 'n', 's'>.*subspaces<(nile::detail::)?name<'l', 'i', 'g', 'h', 't'>.*the spec defines no subspace of this name
// NILE_EXPECT_NOT: incomplete type|non-class type [^ ]*void|base type [^ ]*void|invalid use of [^ ]*void|cannot decompose|from [^ ]*void
// Asking a typed sampler for a subspace its spec does not define must not compile; the first line
// of the diagnostic names the subspace asked for and lists the spec's, as types whose arguments
// are characters (g++ 12 and clang 14 both print them as text). It is the only error: the ways
// code uses a get's value (a member, a structured binding, a conversion) add none.
#include "one_subspace.hpp"

#ifndef NILE_COMPILE_FAIL_CONTROL
float first(const demo& s) {
    const auto smp = s.pixel(0, 0).sample(0);
    const auto [u, v] = smp.get<"lens">();
    const nile::value2 p = smp.get<"lens">();
    return smp.get<"lens">().x + u + v + p.y;
}
#endif
