// NILE_EXPECT: a spec with `sequence sobol` needs #include <nile/sequence/sobol.hpp>
// <nile/nile.hpp> leaves the Sobol' table out: a typed sampler whose spec uses it must say which
// header to include, where the sampler is named; the control includes it.
#include "nile/nile.hpp"
#ifdef NILE_COMPILE_FAIL_CONTROL
#include "nile/sequence/sobol.hpp"
#endif

using s = nile::sampler<"sampler s { sequence sobol; dim 0 = start as a; }">;

int main() {
    return static_cast<int>(s{nile::image{2, 2}}.spp()) - 16;
}
