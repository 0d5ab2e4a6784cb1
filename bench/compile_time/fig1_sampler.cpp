// What a user's translation unit with the Fig. 1 sampler costs to compile: the spec parsed and
// checked (static interval order included) and every subspace instantiated. Compiled, not run,
// by scripts/measure-compile-time.
#include "../fig1_spec.hpp"
#include "nile/sampler/sampler.hpp"

using fig1 = nile::sampler<nile::bench::fig1_spec>;

float sum_of_one_sample(const fig1& s) {
    const auto smp = s.pixel(0, 0).sample(0);
    return smp.film().x + smp.get<"a">().x + smp.get<"b">().x + smp.get<"c">().x + smp.get<"d">().x + smp.get<"e">().x +
           smp.get<"time">().x + smp.get<"g">().x + smp.get<"h">().x;
}
