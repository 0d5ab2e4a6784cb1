// The Fig. 1 sampler of the NILE paper with every setting, an O2 pair, an array of StART elements
// for the bounces and an array of O2 pairs (DESIGN §6), on a few lines: the spec the front end is
// checked on while compiling (tests/static/) and at run time (tests/unit/spec/), so that both check
// the same text. (bench/fig1_spec.hpp holds the eight elements alone, the sampler the composite
// benchmark times.)
#pragma once

namespace nile::test {

inline constexpr char fig1_spec[] = R"nile(sampler fig1 {
  sequence sz; pixels zorder; spp 16; seed 7;
  dim 0 = start as a;
  dim 1 = jg { order = start; } as b;
  dim 2 = cmj as c;
  dim 3 = bn(resolution = 16) as d;
  dim 4 = whitenet(points = 16) as e;
  dim 5 = start1 as time;
  dim 6 = triangle as g;
  dim 7 = disc as h;
  dims 8, 9 = o2 as bsdf;
  dims 16..31 = start as bounce;
  pairs 32..39 = o2 as glossy;
})nile";

} // namespace nile::test
