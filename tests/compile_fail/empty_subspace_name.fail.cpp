// NILE_EXPECT: name<>.*subspaces<(nile::detail::)?name<'l', 'i', 'g', 'h', 't'>.*the spec defines no subspace of this name
// The empty name is no subspace either: get<"">() must not compile (and so not return void); the
// control (one_subspace.hpp) asks for the subspace the spec defines.
#include "one_subspace.hpp"

#ifndef NILE_COMPILE_FAIL_CONTROL
float first(const demo& s) {
    return s.pixel(0, 0).sample(0).get<"">().x;
}
#endif
