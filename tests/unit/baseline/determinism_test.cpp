// DESIGN §2: every value is a pure function of (pixel, sample index, seed), so many threads, any
// tile split and any sampler copy give bit-identical values. (Call order within one thread is
// covered by baselines_test.cpp.)
#include "nile/baseline/by_name.hpp"
#include "nile/pixel/zindex.hpp"

#include "support/thread_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace {

constexpr std::uint32_t side = 64;
constexpr std::uint64_t spp = 4;
constexpr std::uint64_t samples = 2 * spp; // two passes
constexpr int dims = 4;
constexpr std::size_t per_sample = 2 + dims; // film.x, film.y, d0..d3

std::size_t slot(std::uint32_t x, std::uint32_t y, std::uint64_t s) {
    return ((std::size_t{y} * side + x) * samples + s) * per_sample;
}

// Every value of pixel (x, y) into its own slots of `out`: the slots never overlap between pixels,
// so threads writing different pixels need no lock.
void fill_pixel(const nile::any_baseline& any, std::uint32_t x, std::uint32_t y, std::vector<std::uint32_t>& out,
                bool reversed) {
    std::visit(
        [&](const auto& b) {
            for (std::uint64_t i = 0; i < samples; ++i) {
                const std::uint64_t s = reversed ? samples - 1 - i : i;
                const std::size_t at = slot(x, y, s);
                const nile::film_fixed f = b.film(x, y, s);
                out[at] = f.x;
                out[at + 1] = f.y;
                for (int d = 0; d < dims; ++d) out[at + 2 + static_cast<std::size_t>(d)] = b.value(x, y, s, d);
            }
        },
        any);
}

std::vector<std::uint32_t> single_threaded(const nile::any_baseline& any) {
    std::vector<std::uint32_t> out(std::size_t{side} * side * samples * per_sample);
    for (std::uint32_t y = 0; y < side; ++y)
        for (std::uint32_t x = 0; x < side; ++x) fill_pixel(any, x, y, out, false);
    return out;
}

struct tile {
    std::uint32_t x0, y0, x1, y1;
};

std::vector<tile> tiles_of(std::uint32_t w, std::uint32_t h) {
    std::vector<tile> tiles;
    for (std::uint32_t y = 0; y < side; y += h)
        for (std::uint32_t x = 0; x < side; x += w)
            tiles.push_back({x, y, std::min(x + w, side), std::min(y + h, side)});
    return tiles;
}

nile::any_baseline make(std::string_view name) {
    return nile::make_baseline(name, nile::image{side, side}, spp, 19);
}

// A pool of 8 threads takes the 8 x 8 tiles of a 64 x 64 image in an interleaved split (thread t
// gets tiles t, t + 8, ...); each thread works on its own copy of the sampler, walks its tiles
// backwards and the samples of every other pixel in reverse. The result equals a single-threaded
// scanline pass bit for bit.
TEST(Determinism, ThreadPoolWithInterleavedTilesMatchesOneThread) {
    constexpr unsigned threads = 8;
    const auto tiles = tiles_of(8, 8);
    for (auto name : nile::baseline_names) {
        const nile::any_baseline shared = make(name);
        const auto expected = single_threaded(shared);
        std::vector<std::uint32_t> got(expected.size(), 0);
        nile::test::on_threads(threads, [&](unsigned t) {
            const nile::any_baseline mine = shared; // a copy per thread
            for (std::size_t i = tiles.size(); i-- > 0;) {
                if (i % threads != t) continue;
                const tile& tl = tiles[i];
                for (std::uint32_t y = tl.y0; y < tl.y1; ++y)
                    for (std::uint32_t x = tl.x0; x < tl.x1; ++x) fill_pixel(mine, x, y, got, ((x ^ y) & 1) != 0);
            }
        });
        EXPECT_TRUE(got == expected) << name;
    }
}

// Threads share one sampler object too (const access only), each taking whole rows modulo 8.
TEST(Determinism, ThreadsSharingOneSamplerMatchOneThread) {
    constexpr unsigned threads = 8;
    for (auto name : nile::baseline_names) {
        const nile::any_baseline shared = make(name);
        const auto expected = single_threaded(shared);
        std::vector<std::uint32_t> got(expected.size(), 0);
        nile::test::on_threads(threads, [&](unsigned t) {
            for (std::uint32_t y = t; y < side; y += threads)
                for (std::uint32_t x = side; x-- > 0;) fill_pixel(shared, x, y, got, true);
        });
        EXPECT_TRUE(got == expected) << name;
    }
}

// Tile splits of every shape (including ones that do not divide 64, and single pixels or rows),
// each tile rendered by a freshly constructed sampler, give the same image.
TEST(Determinism, AnyTileSplitWithFreshSamplersMatchesScanlineOrder) {
    const std::array<std::array<std::uint32_t, 2>, 3> shapes{{{1, 1}, {7, 5}, {64, 3}}};
    for (auto name : nile::baseline_names) {
        const auto expected = single_threaded(make(name));
        for (auto [w, h] : shapes) {
            std::vector<std::uint32_t> got(expected.size(), 0);
            for (const tile& tl : tiles_of(w, h)) {
                const nile::any_baseline fresh = make(name);
                for (std::uint32_t y = tl.y0; y < tl.y1; ++y)
                    for (std::uint32_t x = tl.x0; x < tl.x1; ++x) fill_pixel(fresh, x, y, got, false);
            }
            EXPECT_TRUE(got == expected) << name << " in " << w << " x " << h << " tiles";
        }
    }
}

// The Z-index under the same splits: 8 threads with their own copies and interleaved tiles, a
// pixel key reused or recomputed, all agree with one scanline pass.
TEST(Determinism, ZIndexCodesAgreeAcrossThreadsTilesAndPixelKeys) {
    const nile::image img{side, side - 3};
    for (std::uint64_t z_spp : {std::uint64_t{1}, std::uint64_t{8}}) {
        const nile::zindex z{img, z_spp, 23};
        const std::uint64_t count = 3 * z_spp;
        auto at = [&](std::uint32_t x, std::uint32_t y, std::uint64_t s) {
            return (std::size_t{y} * img.width + x) * count + s;
        };
        std::vector<std::uint64_t> expected(std::size_t{img.width} * img.height * count);
        for (std::uint32_t y = 0; y < img.height; ++y)
            for (std::uint32_t x = 0; x < img.width; ++x)
                for (std::uint64_t s = 0; s < count; ++s) expected[at(x, y, s)] = z.index(x, y, s);

        std::vector<std::uint64_t> got(expected.size(), 0);
        constexpr unsigned threads = 8;
        nile::test::on_threads(threads, [&](unsigned t) {
            const nile::zindex mine{img, z_spp, 23};
            std::uint32_t tile_id = 0;
            for (std::uint32_t ty = 0; ty < img.height; ty += 5)
                for (std::uint32_t tx = 0; tx < img.width; tx += 9, ++tile_id) {
                    if (tile_id % threads != t) continue;
                    for (std::uint32_t y = ty; y < std::min(ty + 5, img.height); ++y)
                        for (std::uint32_t x = tx; x < std::min(tx + 9, img.width); ++x) {
                            const auto key = mine.pixel(x, y);
                            for (std::uint64_t s = count; s-- > 0;) got[at(x, y, s)] = mine.index(key, s);
                        }
                }
        });
        EXPECT_TRUE(got == expected) << "spp " << z_spp;
    }
}

} // namespace
