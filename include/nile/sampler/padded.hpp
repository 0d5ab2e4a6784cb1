// Padded dimensions past the spec (DESIGN §7): `sample.padded<1>(key)` and `padded<2>(key)` for
// any 64-bit key the caller picks (a hash of bounce and purpose, say), so an integrator can draw
// more dimensions than its spec declares. Per pixel and key, the samples' values are an
// Owen-scrambled (0,2)-sequence (SZ dimensions 0 and 1, whose first 32 index columns are Sobol'
// (0, 1)) at an index shuffled per pixel, key and pass, as the paddedsobol baseline does: each
// pass of spp samples is a (0,m,1)- or (0,m,2)-net, and two keys pair their strata like a random
// permutation (two keys cannot all be jointly stratified; only the spec's subspaces are designed
// together). A pure function of (pixel, s, seed, key).
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/device.hpp"
#include "nile/element/value.hpp"
#include "nile/scramble/bit_permutation.hpp"
#include "nile/scramble/fast_owen.hpp"
#include "nile/sequence/sz.hpp"

#include <cstdint>

namespace nile {

/// Padded value of `Dims` (1 or 2) dimensions for sample s of one pixel's request, whose seed is
/// `request` (sampler_core::padding_seed: the sampler's seed, the pixel and the caller's key),
/// with 2^log2_spp samples per pass.
template <int Dims>
NILE_HOST_DEVICE auto padded_value(std::uint64_t request, int log2_spp, std::uint64_t s) noexcept {
    static_assert(Dims == 1 || Dims == 2, "nile: padded<Dims>(key) gives 1 or 2 dimensions");
    const std::uint64_t pass = s >> log2_spp;
    // permute_bits mixes its key, so the request's seed plus the pass keys each pass's shuffle.
    const std::uint64_t index = (pass << log2_spp) | permute_bits(s, log2_spp, request ^ pass);
    // The two axes take the two halves of the request's seed as their fast Owen scramble seeds.
    // The scramble is reverse, hash, reverse back (fast_owen.hpp): both axes go through one
    // 64-bit reversal each way (core/bits.hpp), which swaps the halves as it reverses them.
    const auto seed = [&](int d) { return static_cast<std::uint32_t>(request >> (32 * d)); };
    if constexpr (Dims == 1) {
        return to_value(fixed1{fast_owen_scrambler{seed(0)}(sz_sample(index, 0))});
    } else {
        const std::uint64_t reversed = reverse_bits((std::uint64_t{sz_sample(index, 0)} << 32) | sz_sample(index, 1));
        const std::uint64_t hashed =
            (std::uint64_t{fast_owen_reversed(static_cast<std::uint32_t>(reversed >> 32), seed(1))} << 32) |
            fast_owen_reversed(static_cast<std::uint32_t>(reversed), seed(0));
        const std::uint64_t out = reverse_bits(hashed);
        return to_value(fixed2{static_cast<std::uint32_t>(out >> 32), static_cast<std::uint32_t>(out)});
    }
}

} // namespace nile
