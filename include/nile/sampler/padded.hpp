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
#include "nile/core/hash.hpp"
#include "nile/element/value.hpp"
#include "nile/scramble/bit_permutation.hpp"
#include "nile/scramble/fast_owen.hpp"
#include "nile/sequence/reversed_sobol_pair.hpp"
#include "nile/sequence/sz.hpp"

#include <cstdint>

namespace nile {

namespace detail {

/// SZ dimensions 0 and 1 at an index past 2^32 (4 billion samples of a pixel), bit-reversed: the
/// low 32 bits' part as on the hot path, the high columns' part from the tables.
NILE_HOST_DEVICE inline reversed_pair reversed_sz_pair(std::uint64_t index) noexcept {
    const std::uint64_t high = index & ~std::uint64_t{0xffffffffu};
    const reversed_pair low = reversed_sobol_pair(static_cast<std::uint32_t>(index));
    return {low.x ^ reverse_bits(sz_sample(high, 0)), low.y ^ reverse_bits(sz_sample(high, 1))};
}

} // namespace detail

/// Padded value of `Dims` (1 or 2) dimensions for sample s of one pixel's request, whose word is
/// `request` (padding_word: the sampler's seed, the pixel and the caller's key, not yet mixed),
/// with 2^log2_spp samples per pass.
template <int Dims>
NILE_HOST_DEVICE auto padded_value(std::uint64_t request, int log2_spp, std::uint64_t s) noexcept {
    static_assert(Dims == 1 || Dims == 2, "nile: padded<Dims>(key) gives 1 or 2 dimensions");
    const std::uint64_t pass = s >> log2_spp;
    // The request's seed is its word mixed. The shuffle's first round takes the word itself
    // (spread, not mixed), so it runs while the mix does; its second round takes the seed, mixed
    // again with the pass after the first. Every pass gets its own shuffle; the scramble's seeds
    // stay, so consecutive passes continue one scrambled sequence.
    const std::uint64_t seed_of_request = mix64(request);
    const std::uint64_t second_key = pass == 0 ? seed_of_request : mix64(seed_of_request ^ pass);
    const std::uint64_t index = (pass << log2_spp) | permute_bits_by_rounds(s, log2_spp, request ^ pass, second_key);
    // Both dimensions are read bit-reversed, the order the scramble hashes in (fast_owen.hpp), so
    // the sequence costs no reversal and no table: reversed_sobol_pair is SZ 0 and 1 on the low 32
    // index bits; past 2^32 samples the high columns' part is added from the tables.
    const reversed_pair v =
        index >> 32 == 0 ? reversed_sobol_pair(static_cast<std::uint32_t>(index)) : detail::reversed_sz_pair(index);
    // The two axes take the two halves of the request's seed as their fast Owen scramble seeds;
    // one 64-bit reversal brings both back (it swaps the halves as it reverses them, core/bits.hpp).
    const auto seed = [&](int d) { return static_cast<std::uint32_t>(seed_of_request >> (32 * d)); };
    if constexpr (Dims == 1) {
        return to_value(fixed1{reverse_bits(fast_owen_reversed(v.x, seed(0)))});
    } else {
        const std::uint64_t out =
            reverse_bits((std::uint64_t{fast_owen_reversed(v.y, seed(1))} << 32) | fast_owen_reversed(v.x, seed(0)));
        return to_value(fixed2{static_cast<std::uint32_t>(out >> 32), static_cast<std::uint32_t>(out)});
    }
}

} // namespace nile
