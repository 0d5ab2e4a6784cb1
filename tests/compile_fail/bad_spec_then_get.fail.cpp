// NILE_EXPECT: value_must_be_a_power_of_two_in<1, 1048576>::at<2, 7>
// NILE_EXPECT_NOT: defines no subspace|incomplete type|non-class type [^ ]*void|invalid use of [^ ]*void
// A typed sampler of a bad spec reports the spec's one error; the gets of the code that uses it
// add no second one (the spec's names are not checked against a spec that has none).
#include "nile/sampler/sampler.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
using camera = nile::sampler<R"nile(sampler camera {
  spp 32;
  dim 0 = start as lens;
})nile">;
#else
using camera = nile::sampler<R"nile(sampler camera {
  spp 24;
  dim 0 = start as lens;
})nile">;
#endif

float lens_x(const camera& s) {
    const auto [u, v] = s.pixel(0, 0).sample(0).get<"lens">();
    return u + v;
}
