// The sampler the DESIGN §5 property tests run on: every catalogue element but sobol2 (which
// violates static order on purpose), with default providers and with deep nesting, in SZ pairs
// so that P3 sees a pair of different elements in each, all inside the first 16-dimension band.
// Its samples are collected once per configuration, through the typed sampler (the spec parsed
// while compiling) and the dynamic one (the same text parsed at run time by nile::load_text).
#pragma once

#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"

#include "support/sampler_samples.hpp"
#include "support/slices.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>

namespace nile::test {

inline constexpr char catalogue_spec[] = R"nile(sampler catalogue {
  spp 16;
  seed 5;
  dim 0 = start as start;
  dim 1 = jg as jg;
  dim 2 = cmj as cmj;
  dim 3 = bn as bn;
  dim 4 = whitenet as whitenet;
  dim 5 = triangle as triangle;
  dim 6 = disc as disc;
  dim 7 = start1 as start1;
  dim 8 = raw as raw;
  dim 9 = o2 as o2;
  dims 10, 11 = o2 as one_three;
  dim 12 = jg { order = cmj; jitter = bn; } as jg_nested;
  dim 13 = cmj { order = jg; sequence = whitenet; jitter = bn; } as cmj_nested;
  dim 14 = bn(resolution = 64) { jitter = whitenet; } as bn_nested;
  dim 15 = whitenet(seed = 9) { jitter = cmj { order = bn; }; } as whitenet_nested;
})nile";

using catalogue_sampler = nile::sampler<catalogue_spec>;

/// A subspace made by one element (`dim` binding), its SZ dimension and how its slices are read.
struct element_subspace {
    const char* label;
    int dimension;
    domain slices;
};

/// Every `dim` subspace of the catalogue sampler (the O2 pair, one_three, is P6's).
inline constexpr std::array<element_subspace, 14> catalogue_elements{{
    {"start", 0, domain::square},
    {"jg", 1, domain::square},
    {"cmj", 2, domain::square},
    {"bn", 3, domain::square},
    {"whitenet", 4, domain::square},
    {"triangle", 5, domain::triangle},
    {"disc", 6, domain::disc},
    {"start1", 7, domain::interval},
    {"raw", 8, domain::interval},
    {"o2", 9, domain::square},
    {"jg_nested", 12, domain::square},
    {"cmj_nested", 13, domain::square},
    {"bn_nested", 14, domain::square},
    {"whitenet_nested", 15, domain::square},
}};

/// Which front end computes the samples: the same property must hold through both.
enum class front { typed, dynamic };

inline const char* name(front f) {
    return f == front::typed ? "typed" : "dynamic";
}

/// The samples [first, first + spp) of every pixel of a width × height image under seed 5, spp
/// replacing the spec's 16: computed once per configuration and kept for the whole run.
inline const sample_table& catalogue_samples(front f, std::uint64_t spp, std::uint32_t width = 16,
                                             std::uint32_t height = 16, std::uint64_t first = 0) {
    static std::map<std::tuple<front, std::uint64_t, std::uint32_t, std::uint32_t, std::uint64_t>, sample_table> cache;
    const auto key = std::make_tuple(f, spp, width, height, first);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
    const nile::image img{width, height};
    const auto subspaces = nile::list_subspaces(catalogue_sampler::plan);
    sample_table t = f == front::typed
                         ? collect_samples(catalogue_sampler{img, 5, nile::samples_per_pixel{spp}}, subspaces, first)
                         : collect_samples(nile::dynamic_sampler{nile::load_text(catalogue_spec), img, 5,
                                                                 nile::samples_per_pixel{spp}},
                                           subspaces, first);
    return cache.emplace(key, std::move(t)).first->second;
}

/// The spp values DESIGN §5's tests run at: odd and even m, up to 256.
inline constexpr std::array<std::uint64_t, 8> property_spps{1, 2, 4, 8, 16, 32, 64, 256};

} // namespace nile::test
