// Determinism (DESIGN §2: every value is a pure function of pixel, sample index and seed): the
// typed and the dynamic sampler of examples/specs/fig1.nile give bit-identical values whether one
// thread walks the image in scanline order or eight threads of a pool take interleaved tiles, in
// any tile split and any order within a tile; and the two samplers agree with each other.
#include "example_specs.hpp"

#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"
#include "support/thread_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace {

namespace examples = nile::test::examples;
using fig1 = nile::sampler<examples::fig1>;

// A non-power-of-two image (padded to 32 × 32) and two passes, so tiles cross the padding and the
// pass border.
constexpr std::uint32_t width = 21, height = 13;
constexpr std::uint64_t passes = 2;
constexpr std::uint64_t seed = 29;

/// Where a sample's words go in the image's buffer: per (pixel, sample), film then every
/// subspace's floats as bits (bit identity, not float equality).
struct layout {
    std::uint64_t samples;
    std::size_t words;
    std::size_t at(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        return ((std::size_t{y} * width + x) * samples + s) * words;
    }
};

std::size_t words_per_sample(const std::vector<nile::subspace_entry>& entries, const nile::dynamic_sampler& d) {
    std::size_t words = 2;
    const auto smp = d.pixel(0, 0).sample(0);
    for (const auto& e : entries)
        words += std::visit([](const auto& v) { return sizeof v / sizeof(float); }, smp.get(e));
    return words;
}

template <class Sampler>
void write_pixel(const Sampler& sampler, const std::vector<nile::subspace_entry>& entries, const layout& l,
                 std::uint32_t x, std::uint32_t y, bool reversed, std::vector<std::uint32_t>& out) {
    const auto px = sampler.pixel(x, y);
    for (std::uint64_t i = 0; i < l.samples; ++i) {
        const std::uint64_t s = reversed ? l.samples - 1 - i : i;
        const auto smp = px.sample(s);
        std::size_t w = l.at(x, y, s);
        const nile::value2 film = smp.film();
        out[w++] = std::bit_cast<std::uint32_t>(film.x);
        out[w++] = std::bit_cast<std::uint32_t>(film.y);
        for (const auto& e : entries)
            std::visit(
                [&](const auto& v) {
                    const float* f = &v.x;
                    for (std::size_t k = 0; k < sizeof v / sizeof(float); ++k)
                        out[w++] = std::bit_cast<std::uint32_t>(f[k]);
                },
                smp.get(e));
    }
}

/// One thread, scanline order: the reference.
template <class Sampler>
std::vector<std::uint32_t> single_pass(const Sampler& sampler, const std::vector<nile::subspace_entry>& entries,
                                       const layout& l) {
    std::vector<std::uint32_t> out(l.at(0, height, 0));
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x) write_pixel(sampler, entries, l, x, y, false, out);
    return out;
}

struct tiling {
    std::uint32_t tile_w, tile_h;
    bool dynamic_schedule; // tiles handed out by an atomic counter (timing decides) or interleaved
};

/// A pool of eight threads over tile_w × tile_h tiles: with the static schedule thread t takes
/// tiles t, t + 8, ...; with the dynamic one the next free tile. Odd tiles run their pixels
/// backwards and their samples in reverse, so the call order differs from the reference everywhere.
/// Each thread works on its own copy of the sampler, as a renderer's workers do.
template <class Sampler>
std::vector<std::uint32_t> pooled_pass(const Sampler& sampler, const std::vector<nile::subspace_entry>& entries,
                                       const layout& l, tiling t) {
    constexpr unsigned threads = 8;
    const std::uint32_t tiles_x = (width + t.tile_w - 1) / t.tile_w, tiles_y = (height + t.tile_h - 1) / t.tile_h;
    const std::uint32_t tiles = tiles_x * tiles_y;
    std::vector<std::uint32_t> out(l.at(0, height, 0));
    std::atomic<std::uint32_t> next{0};
    const auto run_tile = [&](const Sampler& own, std::uint32_t tile) {
        const std::uint32_t x0 = tile % tiles_x * t.tile_w, y0 = tile / tiles_x * t.tile_h;
        const std::uint32_t x1 = std::min(x0 + t.tile_w, width), y1 = std::min(y0 + t.tile_h, height);
        const bool reversed = tile % 2 == 1;
        for (std::uint32_t i = 0; i < (x1 - x0) * (y1 - y0); ++i) {
            const std::uint32_t k = reversed ? (x1 - x0) * (y1 - y0) - 1 - i : i;
            write_pixel(own, entries, l, x0 + k % (x1 - x0), y0 + k / (x1 - x0), reversed, out);
        }
    };
    nile::test::on_threads(threads, [&](unsigned id) {
        const Sampler own = sampler;
        if (t.dynamic_schedule)
            for (std::uint32_t tile; (tile = next.fetch_add(1)) < tiles;) run_tile(own, tile);
        else
            for (std::uint32_t tile = id; tile < tiles; tile += threads) run_tile(own, tile);
    });
    return out;
}

constexpr tiling tilings[] = {{1, 1, false}, {8, 8, false}, {5, 3, true}, {width, 1, true}, {3, 13, false}};

/// "" when the two buffers are equal, else where they first differ: pixel, sample and word.
std::string first_difference(const std::vector<std::uint32_t>& got, const std::vector<std::uint32_t>& want,
                             const layout& l) {
    if (got.size() != want.size()) return "sizes differ";
    const auto at = std::mismatch(got.begin(), got.end(), want.begin()).first - got.begin();
    if (at == static_cast<std::ptrdiff_t>(got.size())) return "";
    const auto word = static_cast<std::size_t>(at) % l.words, sample = static_cast<std::size_t>(at) / l.words;
    const std::size_t s = sample % l.samples, pixel = sample / l.samples;
    return "first difference at pixel (" + std::to_string(pixel % width) + ", " + std::to_string(pixel / width) +
           "), sample " + std::to_string(s) + ", word " + std::to_string(word) + " (0, 1: film)";
}

template <class Sampler>
void expect_deterministic(const Sampler& sampler, const std::vector<nile::subspace_entry>& entries, const layout& l,
                          const std::vector<std::uint32_t>& reference) {
    EXPECT_EQ(first_difference(single_pass(sampler, entries, l), reference, l), "") << "a second single-threaded pass";
    for (const tiling& t : tilings)
        EXPECT_EQ(first_difference(pooled_pass(sampler, entries, l, t), reference, l), "")
            << "8 threads, " << t.tile_w << " x " << t.tile_h << " tiles, "
            << (t.dynamic_schedule ? "dynamic" : "interleaved") << " schedule";
}

TEST(SamplerDeterminism, TypedAndDynamicSamplersAreBitIdenticalAcrossThreadsAndTileSplits) {
    const nile::image img{width, height};
    const fig1 typed{img, seed};
    const nile::dynamic_sampler dynamic{nile::load(examples::fig1_path), img, seed};
    const auto entries = nile::list_subspaces(dynamic.plan());
    ASSERT_EQ(entries.size(), 29u); // a .. h, time, bsdf, bounce[0..15], glossy[0..3]
    const layout l{passes * typed.spp(), words_per_sample(entries, dynamic)};

    const std::vector<std::uint32_t> reference = single_pass(typed, entries, l);
    EXPECT_EQ(first_difference(single_pass(dynamic, entries, l), reference, l), "")
        << "the dynamic sampler against the typed one";
    expect_deterministic(typed, entries, l, reference);
    expect_deterministic(dynamic, entries, l, reference);
}

} // namespace
