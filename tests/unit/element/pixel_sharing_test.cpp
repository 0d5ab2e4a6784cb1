// The elements whose samples share per-pixel work (element.hpp's pixel_sharing): their shared part
// depends only on V's digits after the order digits, which a pixel's first-pass samples have in
// common (the sequences' matrices are unit upper triangular: sz_matrices_test, sobol_test), and
// sampling with it is sampling without it.
#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/element/cmj.hpp"
#include "nile/element/jg.hpp"
#include "nile/element/start.hpp"
#include "nile/element/whitenet.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace {

using nile::element::cmj;
using nile::element::jg;
using nile::element::start;
using nile::element::whitenet;

static_assert(nile::pixel_sharing<jg<>> && nile::pixel_sharing<cmj<>> && nile::pixel_sharing<whitenet<>>);
static_assert(nile::pixel_sharing<jg<start, cmj<>>>, "providers do not change what the host shares");
static_assert(!nile::pixel_sharing<start>, "an element shares nothing unless it says so");

template <class Part>
bool same_bits(const Part& a, const Part& b) {
    return std::memcmp(&a, &b, sizeof(Part)) == 0;
}

// For V's at random, at every design spp the element allows: V with its first m digits replaced
// (another sample of the same pixel) gives the same shared part, and sampling V with a pixel-mate's
// part gives sample(V, context).
template <class Element>
void expect_pixel_sharing(const Element& element, int max_log2_spp, const std::string& what) {
    for (int m = 0; m <= max_log2_spp; ++m) {
        for (std::uint64_t trial = 0; trial < 2000; ++trial) {
            const std::uint64_t h = nile::hash_words({static_cast<std::uint64_t>(m), trial});
            const auto v = static_cast<std::uint32_t>(h);
            const std::uint32_t mate = v ^ (static_cast<std::uint32_t>(h >> 32) & nile::leading_bits(~0u, m));
            const nile::element_context c{m, nile::hash_words({trial, 99})};
            const auto part = element.shared(mate, c);
            ASSERT_TRUE(same_bits(element.shared(v, c), part)) << what << " m " << m << " v " << v;
            const auto with = element.sample(v, c, part), without = element.sample(v, c);
            ASSERT_TRUE(with.x == without.x && with.y == without.y) << what << " m " << m << " v " << v;
        }
    }
}

TEST(PixelSharing, JgSharesItsOffset) {
    expect_pixel_sharing(jg<>{}, 30, "jg");
    expect_pixel_sharing(jg<start, cmj<>>{}, 16, "jg with a cmj jitter");
}

TEST(PixelSharing, CmjSharesItsCode) {
    expect_pixel_sharing(cmj<>{}, 16, "cmj");
    expect_pixel_sharing(cmj<start, jg<>, start>{}, 16, "cmj with a jg sequence");
}

TEST(PixelSharing, WhitenetSharesItsFlagKey) {
    expect_pixel_sharing(whitenet<>{16, 5}, 20, "whitenet 16");
    expect_pixel_sharing(whitenet<>{}, 20, "whitenet at spp");
}

// The shared part is what differs between pixels: it must not be a constant (else the test above
// would hold for an element that shares nothing of V).
TEST(PixelSharing, PixelsWithOtherDigitsGetOtherParts) {
    const nile::element_context c{4, 3};
    const std::uint32_t v = 0x12345678u, other_pixel = v ^ 0x00100000u; // digit 11 differs
    EXPECT_FALSE(same_bits(jg<>{}.shared(v, c), jg<>{}.shared(other_pixel, c)));
    EXPECT_NE(cmj<>{}.shared(v, c), cmj<>{}.shared(v ^ 0x01000000u, c)); // digit 7, a code digit
}

} // namespace
