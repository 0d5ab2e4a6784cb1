// JG stays a lattice per pixel through the sampler (DESIGN §4; paper §4.2): each pixel's
// samples are its grid of G × G cells (G = 2^⌈m/2⌉) shifted by one offset common to the pixel,
// because the offset is keyed only by the digits after the order digits, which the pixel's
// samples share. At odd m the pixel has half as many samples as cells, and Bayer's map at the half
// digit puts every stratum's two samples on the same diagonal, so the occupied cells form one
// checkerboard: the set is offset + {(i, j)/G : i + j ≡ c mod 2}, again a lattice.
#include "catalogue_sampler.hpp"
#include "example_specs.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <optional>
#include <set>

namespace {

using nile::test::front;
using nile::test::sample_table;

/// "" when every pixel's samples in `column` share one offset inside their cells of the G × G
/// grid and, at odd m, occupy cells of one parity; otherwise the first pixel that does not.
std::string first_pixel_not_a_lattice(const sample_table& t, std::size_t column) {
    const int m = std::countr_zero(t.per_pixel);
    const int g = (m + 1) / 2; // log2 G
    const std::uint32_t inside = (1u << (24 - g)) - 1;
    for (std::uint32_t y = 0; y < t.height; ++y)
        for (std::uint32_t x = 0; x < t.width; ++x) {
            std::set<std::pair<std::uint64_t, std::uint64_t>> offsets;
            std::set<std::uint64_t> parities;
            for (std::uint64_t s = 0; s < t.per_pixel; ++s) {
                const auto p = std::get<nile::value2>(t.values[column][t.row(x, y, s)]);
                const std::uint64_t fx = nile::test::cell_of(p.x, 24), fy = nile::test::cell_of(p.y, 24);
                offsets.emplace(fx & inside, fy & inside);
                parities.insert(((fx >> (24 - g)) ^ (fy >> (24 - g))) & 1u);
            }
            const std::string where = "pixel " + std::to_string(x) + ", " + std::to_string(y) + ": ";
            if (offsets.size() != 1) return where + std::to_string(offsets.size()) + " offsets";
            if (m % 2 != 0 && parities.size() != 1) return where + "cells of both parities";
        }
    return "";
}

// Every spp of the property tests, odd m (8, 32: the quincunx) included; the default JG and one
// whose order and jitter come from other elements (cmj, bn).
TEST(JitteredGridLattice, EveryPixelsJgSamplesShareOneOffset) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : nile::test::property_spps) {
            const sample_table& t = nile::test::catalogue_samples(f, spp);
            for (const char* label : {"jg", "jg_nested"})
                EXPECT_EQ(first_pixel_not_a_lattice(t, t.column(label)), "")
                    << name(f) << ", spp " << spp << ", " << label;
        }
}

// The Fig. 1 sampler's JG, ordered by a StART element, at spp 8 and 32.
TEST(JitteredGridLattice, TheFig1SamplersJgIsALatticeAtOddLog2Spp) {
    using fig1 = nile::sampler<nile::test::examples::fig1>;
    for (std::uint64_t spp : {8u, 16u, 32u}) {
        const fig1 s{nile::image{8, 8}, 7, nile::samples_per_pixel{spp}};
        const sample_table t = nile::test::collect_samples(s, nile::list_subspaces(fig1::plan));
        EXPECT_EQ(first_pixel_not_a_lattice(t, t.column("b")), "") << "spp " << spp;
    }
}

// The check can tell a lattice from a jittered set: start's samples, jittered per sample, are not one.
TEST(JitteredGridLattice, StartsSamplesAreNotALattice) {
    const sample_table& t = nile::test::catalogue_samples(front::typed, 8);
    EXPECT_NE(first_pixel_not_a_lattice(t, t.column("start")), "");
}

} // namespace
