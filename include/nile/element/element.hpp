// The element concept (DESIGN §4, paper Algorithm 1): an element turns V, one SZ dimension's value
// read as a digit stream, into a sample of its domain, each digit picking a child slice. Elements
// are small immutable values; everything per-sample arrives in V and the element_context.
#pragma once

#include "nile/core/hash.hpp"
#include "nile/element/digits.hpp"
#include "nile/element/value.hpp"
#include "nile/spec/registry.hpp"

#include <array>
#include <concepts>
#include <cstdint>
#include <type_traits>

namespace nile {

/// How an element's static interval order (DESIGN §4) is guaranteed.
enum class order_proof : std::uint8_t {
    by_construction, ///< hash-scrambled tree maps: a trait, confirmed by run-time property tests
    linear,          ///< GF(2) matrices on V's digits: checked at compile time (finite-row + rank)
    table,           ///< table trees: a constexpr walk down to the design resolution
    violated,        ///< sobol2: exists so that the checker's rejection can be shown
};

/// The roles a provider plays (DESIGN §4), numbered as they enter the seed's role path.
enum class provider_role : std::uint8_t { order = 1, sequence = 2, jitter = 3 };

/// The seeds of an element's providers, by role (order, sequence, jitter): hash_combine(seed,
/// role) of the element's seed, as provider_context derives them.
struct provider_seeds {
    std::array<std::uint64_t, 3> by_role;
};

static_assert(static_cast<int>(provider_role::jitter) == 3, "provider_seeds holds one seed per role");

constexpr provider_seeds provider_seeds_of(std::uint64_t seed) noexcept {
    return {{hash_combine(seed, static_cast<std::uint64_t>(provider_role::order)),
             hash_combine(seed, static_cast<std::uint64_t>(provider_role::sequence)),
             hash_combine(seed, static_cast<std::uint64_t>(provider_role::jitter))}};
}

/// What an element knows besides V: the design spp = 2^log2_spp (its first log2_spp bits of V
/// are the order digits) and its own seed: derive_seed(global seed, dimension) for an element,
/// extended by provider_context for each level of providers below it. `providers`, when set,
/// holds provider_seeds_of(seed): a sampler derives them once rather than on every sample, where
/// they were a tenth of the Fig. 1 composite's instructions (docs/BENCHMARKS.md). The fields are
/// const so that they stay each other's: an element that wants another seed makes a new context,
/// whose providers are then derived.
struct element_context {
    const int log2_spp;
    const std::uint64_t seed;
    const provider_seeds* const providers = nullptr;
};

/// An element bound with `dim`: sample(V, context) returns fixed1 / fixed2 for the unit interval
/// or square (converted to float by to_value), or value2 for other domains (triangle, disc).
template <class E>
concept dim_element = requires(const E& e, std::uint32_t v, const element_context& c) {
    { E::digit_base } -> std::convertible_to<int>; // 2 for 1D elements, 4 for 2D ones
    { E::order } -> std::convertible_to<order_proof>;
    e.sample(v, c);
    to_value(e.sample(v, c));
};

/// An element (optionally) sharing work among a pixel's samples (DESIGN §7's per-pixel state).
/// In a pixel's first pass its samples' V's differ only in their first log2_spp binary digits, the
/// order digits (the sequences' matrices are upper triangular), so whatever an element derives
/// from the digits after them is the same for all of them: JG's offset, CMJ's code. Such an
/// element names it `shared_part`, computes it with `shared(V, context)` from V's digits
/// [log2_spp, 32) alone, and takes it back in `sample(V, context, part)`, which must equal
/// `sample(V, context)` whenever part = shared(V', context) for a V' with those digits of V. The
/// samplers compute it once per pixel, and keep it in one 64-bit word: it must be trivially
/// copyable and at most 8 bytes.
template <class E>
concept pixel_sharing = dim_element<E> &&
    requires(const E& e, std::uint32_t v, const element_context& c, const typename E::shared_part& part) {
    { e.shared(v, c) } -> std::same_as<typename E::shared_part>;
    { e.sample(v, c, part) } -> std::same_as<decltype(e.sample(v, c))>;
};

/// Whether a shared part fits the 64-bit word a pixel handle keeps it in.
template <class Part>
inline constexpr bool fits_pixel_word = std::is_trivially_copyable_v<Part> && sizeof(Part) <= sizeof(std::uint64_t);

/// An element bound with `dims 2j, 2j+1` or `pairs`: both V's of the aligned SZ pair in, a 3D
/// sample out.
template <class E>
concept pair_element = requires(const E& e, std::uint32_t v0, std::uint32_t v1, const element_context& c) {
    { E::order } -> std::convertible_to<order_proof>;
    { to_value(e.sample(v0, v1, c)) } -> std::same_as<value3>;
};

/// A catalogue element (catalogue.hpp) also declares itself to the spec language:
///  - `spec_entry`, a spec::element_declaration: its name, the provider roles it accepts, its
///    parameters (a choice parameter names catalogue elements: disc's and triangle's `base`) and
///    where its design digits come from;
///  - with providers or an element-valued parameter, `with_providers<A...>`: its template with
///    these arguments, the providers of its roles in role order, then the chosen elements;
///  - a constructor (or aggregate) taking its integer parameters in declaration order, then those
///    providers and elements; default-constructed, it is the spec's element with no parameters
///    and no providers given (sampler/element_factory.hpp builds every element by this rule).

/// What can act as a provider (any catalogue element but o2, sobol2, disc and triangle, or a provider chosen at
/// run time): `digits(V, context)` is its map from V's digit string to
/// the digit string of its output slices (interleaved for 2D, digits.hpp), a bijective tree map:
/// its first ℓ output digits depend only on the first ℓ input digits, bijectively at each level.
template <class E>
concept digit_map = requires(const E& e, std::uint32_t v, const element_context& c) {
    { E::digit_base } -> std::convertible_to<int>;
    { e.digits(v, c) } -> std::same_as<std::uint32_t>;
};

/// A provider whose samples lie in the unit square: what a host may take its jitter from.
template <class E>
concept square_provider = digit_map<E> && requires(const E& e, std::uint32_t v, const element_context& c) {
    { e.sample(v, c) } -> std::same_as<fixed2>;
};

/// The context a provider runs in: the host's spp, and the seed of the host's role path extended
/// by this role: one hash per nesting level (or the host's precomputed one), so a seed is a
/// function of (global seed, dimension, role path) alone.
constexpr element_context provider_context(const element_context& host, provider_role role) noexcept {
    const auto r = static_cast<std::uint64_t>(role);
    return {host.log2_spp, host.providers != nullptr ? host.providers->by_role[r - 1] : hash_combine(host.seed, r)};
}

/// The binary digits [first, last) of a word (0 = the most significant), as a mask.
constexpr std::uint32_t digit_mask(int first, int last) noexcept {
    return leading_bits(~0u, last) & ~leading_bits(~0u, first);
}

/// What a provider sees of the host's digits (DESIGN §4, notes/elements.md §8).
enum class provider_scope : std::uint8_t {
    /// Only the digits it replaces, moved to the front: keyed by them alone (order and sequence
    /// roles; JG's jitter, which must be common to the pixel).
    range,
    /// Every digit before the end of its range: each replaced digit is keyed by the full prefix
    /// (StART-style jitter).
    prefix,
};

/// Replaces V's binary digits [first, last) by the provider's digit map of them. Because the
/// provider is a bijective tree map, so is the result, and digits outside the range stay put.
template <digit_map P>
constexpr std::uint32_t apply_provider(const P& provider, std::uint32_t v, int first, int last, provider_scope scope,
                                       const element_context& c) noexcept {
    if (first >= last) return v;
    const std::uint32_t mask = digit_mask(first, last);
    const std::uint32_t replaced = scope == provider_scope::range
                                       ? (leading_bits(provider.digits(v << first, c), last - first) >> first)
                                       : provider.digits(leading_bits(v, last), c) & mask;
    return (v & ~mask) | replaced;
}

} // namespace nile
