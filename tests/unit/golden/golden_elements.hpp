// The first values of every catalogue element, with its default providers, for a fixed context:
// computed here once for both scripts/regenerate-golden (which stores them in golden_data.hpp) and
// golden_test.cpp (which compares), so the two cannot drift apart.
#pragma once

#include "golden_inputs.hpp"

#include "nile/core/hash.hpp"
#include "nile/element/bn.hpp"
#include "nile/element/cmj.hpp"
#include "nile/element/disc.hpp"
#include "nile/element/jg.hpp"
#include "nile/element/o2.hpp"
#include "nile/element/raw.hpp"
#include "nile/element/start.hpp"
#include "nile/element/start1.hpp"
#include "nile/element/triangle.hpp"
#include "nile/element/whitenet.hpp"
#include "nile/sequence/sz.hpp"

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

namespace nile::golden {

struct element_values {
    std::string name;
    std::vector<std::uint32_t> words;
};

namespace detail {

// The words an element computes: fixed-point fractions as they are (all 32 bits, more than the
// float keeps), the float bit patterns of the elements whose domain is not the unit square.
inline void append(std::vector<std::uint32_t>& out, fixed1 f) {
    out.push_back(f.x);
}
inline void append(std::vector<std::uint32_t>& out, fixed2 f) {
    out.insert(out.end(), {f.x, f.y});
}
inline void append(std::vector<std::uint32_t>& out, fixed3 f) {
    out.insert(out.end(), {f.x, f.y, f.z});
}
inline void append(std::vector<std::uint32_t>& out, value2 v) {
    out.insert(out.end(), {std::bit_cast<std::uint32_t>(v.x), std::bit_cast<std::uint32_t>(v.y)});
}

/// The indices whose SZ values feed the elements: the first element_samples, then `indices`
/// (deep digits, beyond 2^32, the top of the 64-bit range).
inline std::vector<std::uint64_t> element_indices() {
    std::vector<std::uint64_t> n;
    for (std::uint64_t i = 0; i < element_samples; ++i) n.push_back(i);
    n.insert(n.end(), indices.begin(), indices.end());
    return n;
}

template <class Element>
element_values dim_values(const char* name, const Element& e) {
    const element_context c{element_log2_spp, derive_seed(seed, element_dimension)};
    element_values out{name, {}};
    for (const std::uint64_t n : element_indices()) append(out.words, e.sample(sz_sample(n, element_dimension), c));
    return out;
}

template <class Element>
element_values pair_values(const char* name, const Element& e) {
    const element_context c{element_log2_spp, derive_seed(seed, element_dimension)};
    element_values out{name, {}};
    for (const std::uint64_t n : element_indices())
        append(out.words, e.sample(sz_sample(n, element_dimension), sz_sample(n, element_dimension + 1), c));
    return out;
}

} // namespace detail

/// Every element of DESIGN §4's catalogue that a spec may bind (sobol2 exists only to be
/// rejected), with the spec's defaults: StART providers, bn resolution 16, whitenet points = spp.
inline std::vector<element_values> all_element_values() {
    using namespace nile::element;
    return {
        detail::dim_values("start", start{}),
        detail::dim_values("start1", start1{}),
        detail::dim_values("raw", raw{}),
        detail::dim_values("jg", jg{}),
        detail::dim_values("cmj", cmj{}),
        detail::dim_values("bn", bn{}),
        detail::dim_values("whitenet", whitenet{std::uint32_t{1} << element_log2_spp}),
        detail::dim_values("triangle", triangle<>{}),
        detail::dim_values("disc", disc<>{}),
        detail::dim_values("o2", o2{}),
        detail::pair_values("o2_pair", o2{}),
    };
}

} // namespace nile::golden
