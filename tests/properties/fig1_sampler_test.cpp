// The sampler of the paper's Fig. 1 (examples/specs/fig1.nile): a 4 × 4 image at 16 spp, eight
// elements in SZ dimensions 0–7 (start, jg, cmj, bn, whitenet, start1, triangle, disc). The
// caption's claims, through the typed and the dynamic sampler: each pixel's 16 samples cover all
// 16 major intervals of each element; the block's 256 samples cover all 256 sub-intervals; and
// the block's samples show all 16 × 16 combinations of major intervals for each pair of elements.
#include "example_specs.hpp"

#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"

#include "support/sampler_samples.hpp"
#include "support/slices.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numeric>
#include <vector>

namespace {

using nile::test::domain;
using nile::test::sample_table;
using fig1 = nile::sampler<nile::test::examples::fig1>;

struct fig1_element {
    const char* label;
    domain slices;
};

// In dimension order 0–7.
constexpr std::array<fig1_element, 8> elements{{{"a", domain::square},
                                                {"b", domain::square},
                                                {"c", domain::square},
                                                {"d", domain::square},
                                                {"e", domain::square},
                                                {"time", domain::interval},
                                                {"g", domain::triangle},
                                                {"h", domain::disc}}};

std::array<sample_table, 2> fig1_samples() {
    const nile::image img{4, 4};
    const auto subspaces = nile::list_subspaces(fig1::plan);
    return {nile::test::collect_samples(fig1{img}, subspaces),
            nile::test::collect_samples(nile::dynamic_sampler{nile::load_text(nile::test::examples::fig1), img},
                                        subspaces)};
}

std::vector<std::size_t> all_rows(const sample_table& t) {
    std::vector<std::size_t> rows(t.film.size());
    std::iota(rows.begin(), rows.end(), std::size_t{0});
    return rows;
}

TEST(Fig1Sampler, HasTheFiguresSppAndItsEightElementsInDimensions0To7) {
    EXPECT_EQ((fig1{nile::image{4, 4}}.spp()), 16u);
    for (std::size_t d = 0; d < elements.size(); ++d) {
        const nile::subspace_location at = nile::find_subspace(fig1::plan, elements[d].label);
        ASSERT_TRUE(at.found()) << elements[d].label;
        EXPECT_EQ(fig1::plan.bindings[static_cast<std::size_t>(at.binding)].facts.dimension(at.first), d)
            << elements[d].label;
    }
}

// 16 major intervals: 4 × 4 squares (sub-triangles, disc slices) for 2D elements, 16 intervals
// for start1: binary level 4 either way.
TEST(Fig1Sampler, EveryPixelCoversAll16MajorIntervalsOfEachElement) {
    for (const sample_table& t : fig1_samples()) {
        nile::test::slice_cache cache{t};
        for (const auto& e : elements) {
            const std::string failure = nile::test::first_failing_block(t, 1, [&](const auto& rows) {
                return nile::test::level_coverage_failure(cache, t.column(e.label), e.slices, rows, 4);
            });
            EXPECT_EQ(failure, "") << e.label;
        }
    }
}

TEST(Fig1Sampler, TheBlockCoversAll256SubIntervalsOfEachElement) {
    for (const sample_table& t : fig1_samples()) {
        nile::test::slice_cache cache{t};
        const auto rows = all_rows(t);
        for (const auto& e : elements)
            EXPECT_EQ(nile::test::level_coverage_failure(cache, t.column(e.label), e.slices, rows, 8), "") << e.label;
    }
}

/// Whether, over the block, A's slices of bits_a binary digits and B's of bits_b meet in every
/// combination equally often.
std::string combinations_failure(nile::test::slice_cache& cache, const fig1_element& a, int bits_a,
                                 const fig1_element& b, int bits_b) {
    const sample_table& t = cache.table();
    return nile::test::combination_failure(cache, t.column(a.label), a.slices,
                                           bits_a / nile::test::digit_bits(a.slices), t.column(b.label), b.slices,
                                           bits_b / nile::test::digit_bits(b.slices), all_rows(t));
}

// The caption's pairs are the SZ pairs (0, 1), (2, 3), (4, 5), (6, 7); SZ's first 16 dimensions
// being a base-16 (0, 16)-sequence, every other pair of the eight shows the 16 × 16 combinations
// of major intervals too (DESIGN §5 P3), so all 28 pairs are asserted.
TEST(Fig1Sampler, EveryPairOfElementsShowsAll16By16CombinationsOfMajorIntervals) {
    for (const sample_table& t : fig1_samples()) {
        nile::test::slice_cache cache{t};
        for (std::size_t i = 0; i < elements.size(); ++i)
            for (std::size_t j = i + 1; j < elements.size(); ++j)
                EXPECT_EQ(combinations_failure(cache, elements[i], 4, elements[j], 4), "")
                    << elements[i].label << " x " << elements[j].label;
    }
}

// The SZ pairs do more: every split of the block's 8 binary digits (4 × 64, 64 × 4, and 2 × 128 for
// start1 with the triangle), since each pair is a dyadic (0, 2)-sequence. Other pairs do not, in
// general: with this spec and seed, 4 × 64 or 64 × 4 combinations are missed by a × h, b × g,
// c × time, c × h, d × e and d × g (found by running this check on all 28 pairs); what holds for
// every pair is the whole-base-16-digit split above.
TEST(Fig1Sampler, TheSzPairsShowEveryCombinationAtEverySplitOfTheBlocksDigits) {
    for (const sample_table& t : fig1_samples()) {
        nile::test::slice_cache cache{t};
        for (std::size_t i = 0; i < elements.size(); i += 2) {
            const fig1_element &a = elements[i], &b = elements[i + 1];
            const int step_a = nile::test::digit_bits(a.slices), step_b = nile::test::digit_bits(b.slices);
            for (int bits_a = step_a; bits_a < 8; bits_a += step_a)
                if (const int bits_b = (8 - bits_a) / step_b * step_b; bits_b > 0) {
                    EXPECT_EQ(combinations_failure(cache, a, bits_a, b, bits_b), "")
                        << a.label << " (" << bits_a << " digits) x " << b.label << " (" << bits_b << " digits)";
                }
        }
    }
}

} // namespace
