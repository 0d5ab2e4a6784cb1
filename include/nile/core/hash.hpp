// Hashing and mixing: the single source of pseudo-randomness in nile.
// Every seed an element, provider or scrambler uses comes from derive_seed(), so typed, dynamic and
// command-line samplers agree bit for bit.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace nile {

/// A 64-bit bijective finaliser (the SplitMix64 output function): every input bit affects every
/// output bit, and distinct inputs never collide.
constexpr std::uint64_t mix64(std::uint64_t v) noexcept {
    v ^= v >> 30;
    v *= 0xbf58476d1ce4e5b9ull;
    v ^= v >> 27;
    v *= 0x94d049bb133111ebull;
    v ^= v >> 31;
    return v;
}

/// A 32-bit bijective finaliser (lowbias32 family), for hot paths that hash 32-bit keys.
constexpr std::uint32_t mix32(std::uint32_t v) noexcept {
    v ^= v >> 16;
    v *= 0x7feb352du;
    v ^= v >> 15;
    v *= 0x846ca68bu;
    v ^= v >> 16;
    return v;
}

/// Order-dependent combination of a running hash with one more word.
constexpr std::uint64_t hash_combine(std::uint64_t h, std::uint64_t v) noexcept {
    return mix64(h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2)));
}

/// Hash of a sequence of words; the empty sequence and its prefixes all hash differently because
/// the length is mixed in last.
constexpr std::uint64_t hash_words(std::initializer_list<std::uint64_t> words) noexcept {
    std::uint64_t h = 0x6a09e667f3bcc908ull;
    std::uint64_t n = 0;
    for (std::uint64_t w : words) {
        h = hash_combine(h, w);
        ++n;
    }
    return hash_combine(h, n);
}

/// The part of every seed that depends on the global seed alone. Samplers compute it once, so
/// that a dimension's seed costs one mix per sample rather than a hash of three words.
constexpr std::uint64_t seed_key(std::uint64_t global_seed) noexcept {
    return mix64(global_seed + 0x9e3779b97f4a7c15ull);
}

/// The seed of the element bound to SZ dimension `dimension`, from seed_key(global seed). An odd
/// multiplier keeps distinct dimensions distinct and the mix is a bijection, so no two dimensions
/// of one sampler share a seed.
constexpr std::uint64_t dimension_seed(std::uint64_t key, std::uint64_t dimension) noexcept {
    return mix64(key ^ (dimension * 0xd1b54a32d192ed03ull));
}

/// The documented seed function (DESIGN §4): the seed of the element bound to SZ dimension
/// `dimension` under the sampler's global seed. A provider's seed extends its host's by one
/// hash_combine with its role per nesting level (provider_context in element/element.hpp), so the
/// seed of any node is a function of (global seed, dimension, role path) alone.
constexpr std::uint64_t derive_seed(std::uint64_t global_seed, std::uint64_t dimension) noexcept {
    return dimension_seed(seed_key(global_seed), dimension);
}

/// The word of padded request `request` (any 64-bit key, sampler/padded.hpp) of the pixel with
/// Morton code `pixel`, from seed_key(global seed). Not yet mixed: padded_value mixes it into the
/// request's seed and meanwhile starts its shuffle on it. Odd multipliers spread the pixel and the
/// request over the whole word, so neighbouring pixels and small requests (0, 1, 2, ...) differ
/// in many bits; for a fixed pixel (or request) it is a bijection.
constexpr std::uint64_t padding_word(std::uint64_t key, std::uint64_t pixel, std::uint64_t request) noexcept {
    return key ^ (pixel * 0x9e3779b97f4a7c15ull) ^ (request * 0xd1b54a32d192ed03ull);
}

/// The seed of frame `frame` of an animation rendered under `global_seed` (sampler::with_frame):
/// frame 0 is the still image's own seed, every other frame a hash of both, so frames decorrelate
/// and a frame's values are as stable across versions as a seed's.
constexpr std::uint64_t frame_seed(std::uint64_t global_seed, std::uint64_t frame) noexcept {
    return frame == 0 ? global_seed : hash_words({global_seed, frame});
}

} // namespace nile
