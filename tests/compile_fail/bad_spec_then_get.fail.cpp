// NILE_EXPECT: unknown_element_at<3, 11>
// NILE_EXPECT_NOT: defines no subspace|no C\+\+ implementation|incomplete type|non-class type [^ ]*void|invalid use of [^ ]*void
// A typed sampler of a bad spec reports the spec's one error; the gets of the code that uses it
// add no second one: no name is checked against a spec in error, nor an element built for it.
// (An unknown element leaves its binding without an element, which drew three more errors.)
#include "nile/sampler/sampler.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
using camera = nile::sampler<R"nile(sampler camera {
  spp 16;
  dim 0 = start as lens;
})nile">;
#else
using camera = nile::sampler<R"nile(sampler camera {
  spp 16;
  dim 0 = strat as lens;
})nile">;
#endif

float lens_x(const camera& s) {
    const auto [u, v] = s.pixel(0, 0).sample(0).get<"lens">();
    return u + v;
}
