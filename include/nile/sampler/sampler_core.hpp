// What the typed and the dynamic sampler share, so that both compute every value the same way:
// the Z-index, the sequence, the seeds, the film and the evaluation of one element of a binding.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/device.hpp"
#include "nile/core/hash.hpp"
#include "nile/core/wide_loop.hpp"
#include "nile/element/element.hpp"
#include "nile/pixel/film.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/sampler/plan.hpp"
#include "nile/sampler/subspace.hpp"
#include "nile/sequence/sequence.hpp"
#if defined(__CUDACC__) // the device's SZ, 220 KB of source that host-only compilers need not read
#include "nile/sequence/device_sequence.hpp"
#endif

#include <array>
#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>

namespace nile {

/// A design sample count that replaces the spec's spp (the bit budget is re-checked).
struct samples_per_pixel {
    std::uint64_t value;
};

/// The seeds of the element bound to one SZ dimension and of its providers: constant for a
/// sampler, so the samplers derive them once for every element of every binding (seeds()).
struct element_seeds {
    std::uint64_t element = 0;
    provider_seeds providers{};
};

/// The most SZ dimensions whose sequence values (and elements' shared parts) a pixel handle keeps,
/// the first ones: enough for most specs, while what a sample handle copies of it stays at most
/// 12 bytes per dimension.
inline constexpr std::size_t max_cached_dimensions = 16;

/// The SZ dimensions [0, n) whose values a plan's pixel handles keep: up to the highest one its
/// spec reads, at most max_cached_dimensions (the others are evaluated whole).
constexpr std::size_t cached_dimensions_of(const sampler_plan& plan) noexcept {
    const std::uint64_t read = plan.dimensions_read;
    return read < max_cached_dimensions ? static_cast<std::size_t>(read) : max_cached_dimensions;
}

/// The sequence values a pixel's samples share (DESIGN §7's per-pixel state), for the spec's first
/// `count` SZ dimensions (count <= Capacity; the rest are not kept). Both sequences are
/// GF(2)-linear in the index, and in a pixel's first pass the index is the pixel's part (bits
/// log2 spp and up, the same for all its samples) plus the sample's (the bits below), so
/// V_d(n) = V_d(pixel part) ⊕ V_d(n mod spp): one byte-table load for spp <= 256 rather than one
/// per index byte.
///
/// `high(d)` is V_d of the pixel part; `shared(d)` the shared part of the pixel's first pass for an
/// element of a pixel_sharing type at dimension d, packed in a word (pack_shared), which the
/// samplers set for each such element.
///
/// Built without zeroing: a pixel sets only its spec's dimensions and shared parts, and no get
/// reads another (a memcheck test watches this). The values are bytes so that copying the ones
/// never set is defined ([basic.indet]). Zeroing them cost a pixel handle 20 to 35 ns, 1.3 to
/// 2.2 ns per sample at 16 spp (docs/BENCHMARKS.md).
template <std::size_t Capacity>
class pixel_values {
public:
    NILE_HOST_DEVICE std::uint32_t high(std::size_t d) const noexcept { return load<std::uint32_t>(high_, d); }
    NILE_HOST_DEVICE std::uint64_t shared(std::size_t d) const noexcept { return load<std::uint64_t>(shared_, d); }
    NILE_HOST_DEVICE void set_high(std::size_t d, std::uint32_t v) noexcept { store(high_, d, v); }
    NILE_HOST_DEVICE void set_shared(std::size_t d, std::uint64_t word) noexcept { store(shared_, d, word); }

private:
    template <class Word, std::size_t Size>
    NILE_HOST_DEVICE static Word load(const std::array<std::byte, Size>& bytes, std::size_t d) noexcept {
        assert((d + 1) * sizeof(Word) <= Size);
        Word w;
        std::memcpy(&w, bytes.data() + d * sizeof(Word), sizeof(Word));
        return w;
    }
    template <class Word, std::size_t Size>
    NILE_HOST_DEVICE static void store(std::array<std::byte, Size>& bytes, std::size_t d, Word w) noexcept {
        assert((d + 1) * sizeof(Word) <= Size);
        std::memcpy(bytes.data() + d * sizeof(Word), &w, sizeof(Word));
    }

    std::array<std::byte, sizeof(std::uint32_t) * Capacity> high_;
    std::array<std::byte, sizeof(std::uint64_t) * Capacity> shared_;
};

/// An element's shared part as a pixel handle keeps it, and back.
template <class Part>
NILE_HOST_DEVICE std::uint64_t pack_shared(const Part& part) noexcept {
    static_assert(fits_pixel_word<Part>,
                  "nile: an element's shared_part must be trivially copyable and at most 8 bytes");
    std::uint64_t word = 0;
    std::memcpy(&word, &part, sizeof part);
    return word;
}

template <class Part>
NILE_HOST_DEVICE Part unpack_shared(std::uint64_t word) noexcept {
    std::array<std::byte, sizeof(Part)> bytes;
    std::memcpy(bytes.data(), &word, sizeof(Part));
    return std::bit_cast<Part>(bytes); // a Part need not be default-constructible
}

/// Where a sample lies: its sample number s in its pixel, its composite index n and, in the
/// pixel's first pass, n's bits below log2 spp. With its pixel's values, all a get reads.
struct sample_position {
    std::uint64_t s;
    std::uint64_t n;
    std::uint64_t below;
    bool first_pass;
};

class sampler_core {
public:
    /// Throws std::invalid_argument when spp is not a valid design spp or, differing from the
    /// plan's own, breaks its spec's bit budget (spp_override_error). `sequence` is the tables of
    /// the spec's sequence (sequence_of).
    sampler_core(const sampler_plan& plan, const sequence_tables& sequence, image img, std::uint64_t seed,
                 std::uint64_t spp)
        : zindex_{img, rechecked_spp(plan, spp), seed, plan.settings.pixels},
          seed_key_{seed_key(seed)},
          film_seed_{film_seed(seed)},
          sequence_{sequence} {}

    NILE_HOST_DEVICE const zindex& indexer() const noexcept { return zindex_; }
    NILE_HOST_DEVICE std::uint64_t seed() const noexcept { return zindex_.seed(); }

    /// The key of the film net of the pixel's first pass, which its pixel handle keeps: one mix
    /// per pixel instead of one per sample.
    NILE_HOST_DEVICE std::uint64_t first_pass_film_key(const zindex::pixel_key& key) const noexcept {
        return film_net_key(film_seed_, key.pass0_digits >> zindex_.log2_spp());
    }

    /// The film position of the sample at `at`, of the pixel whose first pass has the film key
    /// first_pass_key.
    NILE_HOST_DEVICE value2 film(const sample_position& at, std::uint64_t first_pass_key) const noexcept {
        const int m = zindex_.log2_spp();
        return film_value(at.s, m, film_key(at, first_pass_key));
    }

    /// The seeds of the element at SZ dimension d, for a sampler to keep.
    element_seeds seeds(std::uint64_t d) const noexcept {
        const std::uint64_t seed = dimension_seed(seed_key_, d);
        return {seed, provider_seeds_of(seed)};
    }

    /// The word of padded request `request` of the pixel with this Morton code (padded.hpp).
    NILE_HOST_DEVICE std::uint64_t padding_word(std::uint64_t pixel, std::uint64_t request) const noexcept {
        return nile::padding_word(seed_key_, pixel, request);
    }

    /// The values of the pixel with this key for SZ dimensions [0, count), count <= Capacity:
    /// count is the least of Capacity and dimensions_read, so no get reads a value not kept.
    template <std::size_t Capacity>
    NILE_HOST_DEVICE pixel_values<Capacity> pixel(const zindex::pixel_key& key, std::size_t count) const noexcept {
        assert(count <= Capacity);
        pixel_values<Capacity> p;
        for (std::size_t d = 0; d < count; ++d) p.set_high(d, sequence_value(key.pass0_digits, d));
        return p;
    }

    /// Keeps in p the shared parts of a binding's elements (of type Element) at its dimensions
    /// below `count`, the ones p keeps, element i from seeds[i], the binding's seeds. Pairs, and
    /// elements that are not pixel_sharing, keep nothing.
    template <class Element, std::size_t Capacity>
    NILE_HOST_DEVICE void share(const Element& element, const binding_facts& f, const element_seeds* seeds,
                                std::size_t count, pixel_values<Capacity>& p) const {
        if constexpr (pixel_sharing<Element>) {
            if (f.pair) return;
            for (std::size_t i = 0; i < f.count && f.dimension(i) < count; ++i) {
                const std::uint64_t d = f.dimension(i);
                p.set_shared(d, pack_shared(element.shared(p.high(d), context(seeds[i]))));
            }
        }
    }

    /// Sample s of the pixel with this key.
    NILE_HOST_DEVICE sample_position position(const zindex::pixel_key& key, std::uint64_t s) const {
        const int m = zindex_.log2_spp();
        const std::uint64_t n = zindex_.index(key, s);
        return {s, n, n & low_mask(m), (s >> m) == 0};
    }

    /// The element at SZ dimension d (the first of a pair, Pair), whose seeds are `seeds`, for
    /// the sample at `at` of the pixel with values p.
    template <bool Pair, class Element, std::size_t Capacity>
    NILE_HOST_DEVICE auto evaluate(const Element& element, std::uint64_t d, const element_seeds& seeds,
                                   const pixel_values<Capacity>& p, const sample_position& at) const {
        const element_context c = context(seeds);
        return element_value<Pair>(element, inputs_of<Pair>(element, d, c, p, at), c);
    }

    /// The most samples fill and fill_film take at once (a sample_batch's capacity): enough for
    /// the wide loop, small enough for the stack.
    static constexpr std::size_t batch_capacity = 64;

    /// The element at SZ dimension d (as evaluate) for the samples at `at` (at most
    /// batch_capacity) into out, bit for bit what evaluate gives each: their inputs one sample at
    /// a time (the Z-index and the byte tables are loads and branches), then the element over
    /// them in a wide loop (core/wide_loop.hpp), which the compiler vectorises.
    template <bool Pair, class Element, std::size_t Capacity, class Value>
    void fill(const Element& element, std::uint64_t d, const element_seeds& seeds, const pixel_values<Capacity>& p,
              std::span<const sample_position> at, Value* out) const {
        assert(at.size() <= batch_capacity);
        const element_context c = context(seeds);
        std::array<element_inputs, batch_capacity> in;
        for (std::size_t i = 0; i < at.size(); ++i) in[i] = inputs_of<Pair>(element, d, c, p, at[i]);
        wide_for(at.size(), [&](std::size_t i) { out[i] = element_value<Pair>(element, in[i], c); });
    }

    /// What one sample of an element reads besides its context: the sequence value of its
    /// dimension, a pair's of the next, a pixel_sharing element's shared part (packed).
    struct element_inputs {
        std::uint32_t v, w;
        std::uint64_t shared;
    };

    /// The element's sample from its inputs (to_value'd): the part of evaluate that is arithmetic
    /// alone, so fill runs it in a wide loop.
    template <bool Pair, class Element>
    NILE_HOST_DEVICE static auto element_value(const Element& element, const element_inputs& in,
                                               const element_context& c) noexcept {
        if constexpr (Pair)
            return to_value(element.sample(in.v, in.w, c));
        else if constexpr (pixel_sharing<Element>)
            return to_value(element.sample(in.v, c, unpack_shared<typename Element::shared_part>(in.shared)));
        else
            return to_value(element.sample(in.v, c));
    }

    /// The film positions of the samples at `at` (at most batch_capacity) into out, as film gives
    /// each.
    void fill_film(std::span<const sample_position> at, std::uint64_t first_pass_key, value2* out) const {
        assert(at.size() <= batch_capacity);
        const int m = zindex_.log2_spp();
        std::array<std::uint64_t, batch_capacity> net_key;
        for (std::size_t i = 0; i < at.size(); ++i) net_key[i] = film_key(at[i], first_pass_key);
        wide_for(at.size(), [&](std::size_t i) { out[i] = film_value(at[i].s, m, net_key[i]); });
    }

private:
    template <bool Pair, class Element, std::size_t Capacity>
    [[gnu::always_inline]] NILE_HOST_DEVICE element_inputs inputs_of(const Element& element, std::uint64_t d,
                                                                     const element_context& c,
                                                                     const pixel_values<Capacity>& p,
                                                                     const sample_position& at) const noexcept {
        element_inputs in{sequence_value(p, at, d), 0, 0};
        if constexpr (Pair)
            in.w = sequence_value(p, at, d + 1);
        else if constexpr (pixel_sharing<Element>)
            in.shared = kept_in_pixel<Capacity>(at, d) ? p.shared(d) : pack_shared(element.shared(in.v, c));
        return in;
    }

    /// The key of the film net of the sample at `at`'s pixel and pass.
    NILE_HOST_DEVICE std::uint64_t film_key(const sample_position& at, std::uint64_t first_pass_key) const noexcept {
        return at.first_pass ? first_pass_key : film_net_key(film_seed_, at.n >> zindex_.log2_spp());
    }

    /// Sample s's film position in the net with this key, at spp = 2^m.
    NILE_HOST_DEVICE static value2 film_value(std::uint64_t s, int m, std::uint64_t net_key) noexcept {
        // m <= 20 (checked_log2_spp): a 32-bit mask, without low_mask's case for 64 bits.
        const film_fixed f = film_position(static_cast<std::uint32_t>(s) & ~(~0u << m), m, net_key);
        return to_value(fixed2{f.x, f.y});
    }

    /// Whether the pixel's values hold dimension d for this sample: a cached dimension, in the
    /// pixel's first pass (later passes index other pixel parts).
    template <std::size_t Capacity>
    NILE_HOST_DEVICE static bool kept_in_pixel(const sample_position& at, std::uint64_t d) noexcept {
        return d < Capacity && at.first_pass;
    }

    NILE_HOST_DEVICE element_context context(const element_seeds& seeds) const noexcept {
        return {zindex_.log2_spp(), seeds.element, &seeds.providers};
    }

    static std::uint64_t rechecked_spp(const sampler_plan& plan, std::uint64_t spp) {
        (void)checked_log2_spp(spp);
        if (const spec::error e = spp_override_error(plan, spp))
            throw std::invalid_argument("nile: spp " + std::to_string(spp) +
                                        " does not fit this spec: " + std::string{e.message()} + " (line " +
                                        std::to_string(e.at.line) + ", column " + std::to_string(e.at.column) + ")");
        return spp;
    }

    // Inlined by force: g++ 12 calls them from the dynamic sampler's evaluators otherwise, about
    // 115 more instructions per Fig. 1 composite sample (callgrind).
    // On a GPU the sequence is SZ (the typed sampler asserts it) and sequence_ is host memory.
    [[gnu::always_inline]] NILE_HOST_DEVICE std::uint32_t sequence_value(std::uint64_t n,
                                                                         std::uint64_t dim) const noexcept {
#if defined(__CUDA_ARCH__)
        return sz_sample_by_columns(n, static_cast<std::size_t>(dim));
#else
        assert(dim < sequence_tabled_dimensions || sequence_.beyond != nullptr); // the spec check: SZ has 256
        return dim < sequence_tabled_dimensions ? sequence_.tables->apply(n, static_cast<std::size_t>(dim))
                                                : sequence_.beyond(n, static_cast<int>(dim));
#endif
    }

    template <std::size_t Capacity>
    [[gnu::always_inline]] NILE_HOST_DEVICE std::uint32_t
    sequence_value(const pixel_values<Capacity>& p, const sample_position& at, std::uint64_t d) const noexcept {
        if (kept_in_pixel<Capacity>(at, d)) return p.high(d) ^ sequence_value(at.below, d);
        return sequence_value(at.n, d);
    }

    zindex zindex_;
    std::uint64_t seed_key_;  // seed_key(seed): each get's seed is one mix away
    std::uint64_t film_seed_; // film_seed(seed)
    // The tables of the spec's sequence (sz_sample's or sobol_sample's, the same values), found
    // once rather than through a function-local static on every get.
    sequence_tables sequence_;
};

} // namespace nile
