#include "nile/element/raw.hpp"

#include "support/element_harness.hpp"
#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

using nile::element::raw;

static_assert(nile::digit_map<raw>);
static_assert(raw::matrix == nile::gf2_identity());

TEST(Raw, IsVItself) {
    for (std::uint32_t v : {0u, 1u, 0x80000000u, 0x12345678u, 0xffffffffu}) {
        EXPECT_EQ(raw{}.sample(v, {3, 9}).x, v);
        EXPECT_EQ(raw{}.digits(v, {3, 9}), v);
        EXPECT_EQ(nile::gf2_apply_digits(raw::matrix, v), v);
    }
    EXPECT_LT(nile::to_value(raw{}.sample(0xffffffffu, {0, 0})).x, 1.0f);
}

// P1 and P2: the spp samples of a pixel, and the 4^i·spp samples of an aligned 2^i × 2^i block,
// take every interval of the level with that many intervals exactly once.
TEST(Raw, PixelsAndBlocksStratifyTheirLevel) {
    for (int m : {0, 1, 2, 3, 4, 5, 6, 8}) {
        const nile::zindex z{nile::image{16, 16}, std::uint64_t{1} << m, 17};
        for (int dim : {0, 3, 200})
            for (std::uint32_t side = 1; side <= 16; side *= 2)
                for (std::uint32_t corner : {0u, 16u - side}) {
                    const nile::element_context c{m, nile::derive_seed(17, static_cast<std::uint64_t>(dim))};
                    std::vector<std::uint32_t> x;
                    for (std::uint32_t v : nile::test::block_v(z, corner, corner, side, dim))
                        x.push_back(raw{}.sample(v, c).x);
                    EXPECT_TRUE(nile::test::is_stratified_1d(x, m + 2 * nile::log2_floor(side)))
                        << "m " << m << " dim " << dim << " side " << side << " corner " << corner;
                }
    }
}

} // namespace
