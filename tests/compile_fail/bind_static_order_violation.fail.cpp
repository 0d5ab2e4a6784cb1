// NILE_EXPECT: static_order_violation<nile::element::sobol2, 2, 1>
// A user's element is held to static interval order as the catalogue's are: bound under its own
// name, sobol2 (which breaks it) is rejected with its type, dimension and first failing level; the
// control binds StART.
#include "nile/sampler/sampler.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
using mine = nile::element::start;
#else
using mine = nile::element::sobol2;
#endif

using s = nile::sampler<"sampler s { dim 0 = start; dim 2 = mine as bad; }", nile::bind<"mine", mine>>;

int main() {
    return static_cast<int>(s{nile::image{2, 2}}.spp()) - 16;
}
