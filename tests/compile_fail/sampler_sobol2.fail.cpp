// NILE_EXPECT: static_order_violation<nile::element::sobol2, 3, 1>
// A typed sampler with sobol2 in dimension 3 must not compile, and the error names the element
// type, its dimension and the first failing level; the control binds start there instead.
#include "nile/sampler/sampler.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
using s = nile::sampler<"sampler s { dim 0 = start; dim 3 = start as bad; }">;
#else
using s = nile::sampler<"sampler s { dim 0 = start; dim 3 = sobol2 as bad; }">;
#endif

int main() {
    return static_cast<int>(s{nile::image{2, 2}}.spp()) - 16;
}
