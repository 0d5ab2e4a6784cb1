#include "nile/element/bn.hpp"
#include "nile/element/whitenet.hpp"

#include "support/element_harness.hpp"
#include "support/nets.hpp"

#include "support/static_order.hpp"

#include <gtest/gtest.h>

#include <bit>

namespace {

using nile::element::bn;
namespace data = nile::element::data;

static_assert(nile::digit_map<bn<>>);

unsigned thue_morse(std::uint64_t i) {
    return static_cast<unsigned>(std::popcount(i)) & 1u;
}

/// The window of length L ending at letter p of the Thue–Morse word.
unsigned window_at(std::uint64_t p) {
    unsigned w = 0;
    for (std::uint64_t j = p + 1 - data::bn_window_length; j <= p; ++j) w = (w << 1) | thue_morse(j);
    return w;
}

// The full-depth walk of the tile tree: from every root, the tile reached at depth ℓ (ℓ up to V's
// 16 base-4 digits) along any path of quadrants is the pair of windows of the Thue–Morse word
// that end at letters 2^ℓ·p + x and 2^ℓ·p + y, where p is where the root's windows end and (x, y)
// is the cell at depth ℓ: the tiling is the ART tiling at every level.
TEST(Bn, TileTreeIsTheThueMorseTilingAtEveryLevel) {
    const auto n = static_cast<unsigned>(data::bn_windows.size());
    const auto first_end = [](unsigned w) {
        for (std::uint64_t p = data::bn_window_length - 1;; ++p)
            if (window_at(p) == w) return p;
    };
    for (unsigned root = 0; root < data::bn_tiles.size(); ++root) {
        const std::uint64_t px = first_end(data::bn_windows[root % n]), py = first_end(data::bn_windows[root / n]);
        for (std::uint32_t path = 0; path < 256; ++path) {
            unsigned tile = root;
            std::uint64_t x = 0, y = 0;
            std::uint32_t quadrants = path * 0x9e3779b9u;
            for (int level = 1; level <= 16; ++level, quadrants >>= 2) {
                const unsigned q = quadrants & 3u;
                tile = static_cast<unsigned>(data::bn_tiles[tile] >> (8 + 8 * q)) & 0xffu;
                x = (x << 1) | (q >> 1);
                y = (y << 1) | (q & 1u);
                ASSERT_EQ(data::bn_windows[tile % n], window_at((px << level) + x))
                    << "root " << root << " level " << level;
                ASSERT_EQ(data::bn_windows[tile / n], window_at((py << level) + y))
                    << "root " << root << " level " << level;
            }
        }
    }
}

// P1 and P2 for spp 1..256 at resolutions 4, 16 and 64.
TEST(Bn, PixelsAndBlocksHitEverySliceOfTheirLevel) {
    const nile::test::block_walk blocks{
        .z_seed = 3, .x0 = 0, .y0 = 4, .dim = 5, .ms = {0, 1, 2, 3, 4, 5, 6, 7, 8}, .image_side = 8, .max_side = 4};
    for (std::uint32_t resolution : {4u, 16u, 64u}) {
        const bn<> e{resolution};
        const auto holds = [&e](const std::vector<std::uint32_t>& vs, int m, int bits) {
            const nile::element_context c{m, nile::derive_seed(3, 5)};
            return nile::test::is_level_stratified_2d(nile::test::sample_points(e, vs, c), bits);
        };
        EXPECT_EQ(nile::test::first_block_failure(blocks, holds), "") << "resolution " << resolution;
    }
}

// P5 at every level through the tile walk (order and design digits) and the jitter, for every root
// (seeds 0..15 pick them): the image of each V-interval of level ℓ lies in one level-ℓ slice,
// bijectively and nested, odd levels as in start_test.cpp.
TEST(Bn, StaticIntervalOrderAtEveryLevel) {
    const bn<> e;
    for (std::uint64_t seed = 0; seed < data::bn_roots.size(); ++seed) {
        const nile::element_context c{4, seed};
        const auto digits = [&](std::uint32_t v) { return e.digits(v, c); };
        EXPECT_EQ(nile::test::first_static_order_failure(digits, 14, 14), "") << "seed " << seed;
    }
}

// The same at every spp (the walk's depth follows the order digits, a half digit at odd m), at a
// larger resolution, and with a provider that is not StART (as the catalogue sampler nests one).
TEST(Bn, StaticIntervalOrderAtEverySppAndWithANestedJitter) {
    const auto context = [](int m) { return nile::element_context{m, nile::derive_seed(4, 2)}; };
    EXPECT_EQ(nile::test::first_static_order_failure_up_to_m(bn<>{16}, context, 9), "") << "resolution 16";
    EXPECT_EQ(nile::test::first_static_order_failure_up_to_m(bn<>{64}, context, 9), "") << "resolution 64";
    const bn<nile::element::whitenet<>> nested{64, nile::element::whitenet<>{}};
    EXPECT_EQ(nile::test::first_static_order_failure_up_to_m(nested, context, 8), "") << "whitenet jitter";
}

// The walk covers the order and design digits and no more; the jitter takes over after them.
TEST(Bn, WalkStopsAtTheDesignResolution) {
    const nile::element_context c{4, 9};
    const nile::element::start jitter;
    const auto jc = nile::provider_context(c, nile::provider_role::jitter);
    for (std::uint32_t resolution : {1u, 16u, 256u}) {
        const bn<> e{resolution};
        const int bits = 2 * e.walk_levels(c);
        EXPECT_EQ(bits, 4 + nile::log2_floor(resolution));
        for (std::uint32_t v = 0; v < 1024; ++v) {
            const std::uint32_t w = v * 0x9e3779b9u;
            ASSERT_EQ(e.digits(w, c) & nile::digit_mask(bits, 32), jitter.digits(w, jc) & nile::digit_mask(bits, 32));
            ASSERT_EQ(e.digits(w, c) & nile::digit_mask(0, bits),
                      nile::element::bn_tile_walk(data::bn_roots[9], w, bits / 2));
            ASSERT_EQ(nile::interleave(e.sample(w, c)), e.digits(w, c));
        }
    }
}

TEST(Bn, ResolutionMustBeAPowerOfFourAndValuesStayBelowOne) {
    EXPECT_THROW(bn<>{8}, std::invalid_argument);
    EXPECT_THROW(bn<>{0}, std::invalid_argument);
    const auto f = nile::to_value(bn<>{}.sample(0xffffffffu, {4, 2}));
    EXPECT_LT(f.x, 1.0f);
    EXPECT_LT(f.y, 1.0f);
}

} // namespace
