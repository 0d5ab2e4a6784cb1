// The Fig. 1 sampler of the NILE paper, eight elements in SZ dimensions 0-7: the spec the composite
// benchmark (sampler_bench.cpp) and the compile-time measurement (compile_time/fig1_sampler.cpp)
// share.
#pragma once

namespace nile::bench {

inline constexpr char fig1_spec[] = R"nile(sampler fig1 {
  spp 16; seed 7;
  dim 0 = start as a;
  dim 1 = jg { order = start; } as b;
  dim 2 = cmj as c;
  dim 3 = bn(resolution = 16) as d;
  dim 4 = whitenet(points = 16) as e;
  dim 5 = start1 as time;
  dim 6 = triangle as g;
  dim 7 = disc as h;
})nile";

} // namespace nile::bench
