// P6 (DESIGN §5; paper §4.6, the "One-Three" element): the 3D samples of an O2 pair, bound to an
// aligned SZ pair, form a (1, 3)-net in base 2 on every aligned block of pixels: every box of
// 2^-a × 2^-b × 2^-c with a + b + c = m + 2i − 1 holds two of the block's 2^(m+2i) samples.
// Checked for every box shape up to the block's size (at most 16 digits per axis here), for the
// catalogue's pair at every spp and for the Fig. 1 sampler's pairs in two bands.
#include "catalogue_sampler.hpp"
#include "example_specs.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <vector>

namespace {

using nile::test::front;
using nile::test::sample_table;

/// The first aligned block (side 1 to 16) on which `column`'s 3D samples are not a (1, 3)-net.
std::string first_block_not_a_one_three_net(const sample_table& t, std::size_t column) {
    const int m = std::countr_zero(t.per_pixel);
    for (std::uint32_t side = 1; side <= t.width && side <= t.height && side <= 16; side *= 2) {
        const std::string failure = nile::test::first_failing_block(t, side, [&](const auto& rows) {
            std::vector<nile::value3> points;
            for (std::size_t r : rows) points.push_back(std::get<nile::value3>(t.values[column][r]));
            return nile::test::net3_failure(points, m + 2 * std::countr_zero(side), 1);
        });
        if (!failure.empty()) return failure;
    }
    return "";
}

TEST(OneThreeNet, AnO2PairIsAOneThreeNetOnEveryAlignedBlock) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : nile::test::property_spps) {
            const sample_table& t = nile::test::catalogue_samples(f, spp);
            EXPECT_EQ(first_block_not_a_one_three_net(t, t.column("one_three")), "") << name(f) << ", spp " << spp;
        }
}

// The Fig. 1 sampler's pair in dimensions (8, 9) and its array of pairs in dimensions 32–39 (a
// later band, where SZ's dimensions come from the recursive recipe).
TEST(OneThreeNet, TheFig1SamplersPairsAreOneThreeNetsOnEveryAlignedBlock) {
    using fig1 = nile::sampler<nile::test::examples::fig1>;
    for (std::uint64_t spp : {16u, 64u}) {
        const fig1 s{nile::image{16, 16}, 7, nile::samples_per_pixel{spp}};
        const sample_table t = nile::test::collect_samples(s, nile::list_subspaces(fig1::plan));
        for (const char* label : {"bsdf", "glossy[0]", "glossy[1]", "glossy[2]", "glossy[3]"})
            EXPECT_EQ(first_block_not_a_one_three_net(t, t.column(label)), "") << label << ", spp " << spp;
    }
}

} // namespace
