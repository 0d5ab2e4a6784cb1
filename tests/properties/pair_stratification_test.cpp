// P3 (DESIGN §5; paper Fig. 1, "all 16×16 combinations of intervals for each pair of elements"):
// two elements nested in an SZ pair (2j, 2j + 1) cover, over each aligned block, every
// combination of their slices whose counts multiply to the block's sample count; and any two
// elements of one 16-dimension band do so on aligned blocks of 16^M samples, for slices at whole
// base-16 digits. Through the typed and the dynamic sampler.
#include "catalogue_sampler.hpp"

#include <gtest/gtest.h>

#include <bit>

namespace {

using nile::test::catalogue_elements;
using nile::test::catalogue_samples;
using nile::test::digit_bits;
using nile::test::element_subspace;
using nile::test::front;
using nile::test::sample_table;

/// The first aligned side × side block on which A's slices of `bits_a` binary digits and B's of
/// `bits_b` (each a whole number of its slice digits) miss a combination or repeat one unevenly.
std::string combinations_failure(nile::test::slice_cache& cache, const element_subspace& a, int bits_a,
                                 const element_subspace& b, int bits_b, std::uint32_t side) {
    const sample_table& t = cache.table();
    const std::size_t ca = t.column(a.label), cb = t.column(b.label);
    return nile::test::first_failing_block(t, side, [&](const auto& rows) {
        return nile::test::combination_failure(cache, ca, a.slices, bits_a / digit_bits(a.slices), cb, b.slices,
                                               bits_b / digit_bits(b.slices), rows);
    });
}

// Every split of a block's m + 2i binary digits between the two elements of an SZ pair, A taking a
// whole number of its slice digits and B the rest rounded down to its own (a 2D element's odd
// remainder leaves two samples per combination).
TEST(PairStratification, ElementsOfAnSzPairCoverEveryCombinationOfTheirSlices) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : nile::test::property_spps) {
            nile::test::slice_cache cache{catalogue_samples(f, spp)};
            const int m = std::countr_zero(spp);
            for (const auto& a : catalogue_elements)
                for (const auto& b : catalogue_elements) {
                    if (a.dimension % 2 != 0 || b.dimension != a.dimension + 1) continue;
                    for (std::uint32_t side = 1; side <= 16; side *= 2) {
                        const int bits = m + 2 * std::countr_zero(side);
                        for (int bits_a = digit_bits(a.slices); bits_a < bits; bits_a += digit_bits(a.slices)) {
                            const int bits_b = (bits - bits_a) / digit_bits(b.slices) * digit_bits(b.slices);
                            if (bits_b == 0) continue;
                            const std::string failure = combinations_failure(cache, a, bits_a, b, bits_b, side);
                            ASSERT_EQ(failure, "") << name(f) << ", spp " << spp << ", " << a.label << " (" << bits_a
                                                   << " digits) x " << b.label << " (" << bits_b << " digits)";
                        }
                    }
                }
        }
}

// SZ's aligned 16-tuples are a base-16 (0, 16)-sequence (DESIGN §3): any two of dimensions 0–15,
// paired or not, on blocks of 16^M samples (M = 2, 3, 4), with A taking M_a base-16 digits (4·M_a
// binary digits) and B the other M − M_a.
TEST(PairStratification, AnyTwoElementsOfABandCoverEveryCombinationAtWholeBase16Digits) {
    for (front f : {front::typed, front::dynamic})
        for (std::uint64_t spp : nile::test::property_spps) {
            nile::test::slice_cache cache{catalogue_samples(f, spp)};
            const int m = std::countr_zero(spp);
            for (std::uint32_t side = 1; side <= 16; side *= 2) {
                const int bits = m + 2 * std::countr_zero(side);
                if (bits % 4 != 0 || bits < 8) continue;
                for (std::size_t i = 0; i < catalogue_elements.size(); ++i)
                    for (std::size_t j = i + 1; j < catalogue_elements.size(); ++j)
                        for (int bits_a = 4; bits_a < bits; bits_a += 4) {
                            const auto &a = catalogue_elements[i], &b = catalogue_elements[j];
                            const std::string failure = combinations_failure(cache, a, bits_a, b, bits - bits_a, side);
                            ASSERT_EQ(failure, "") << name(f) << ", spp " << spp << ", " << a.label << " (" << bits_a
                                                   << " digits) x " << b.label << " (" << bits - bits_a << " digits)";
                        }
            }
        }
}

} // namespace
