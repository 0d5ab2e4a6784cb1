// Golden values: the first values of every baseline, both sequences, every scrambler, the Z-index,
// film positions, the hashes and every element, for fixed seeds, stored under a version tag (golden_data.hpp).
// Any unintended change to a sequence fails here; an intentional one regenerates the data with
// scripts/regenerate-golden, bumps the version and records it in CHANGELOG.md.
#include "unit/golden/golden_data.hpp"
#include "unit/golden/golden_elements.hpp"
#include "unit/golden/golden_inputs.hpp"

#include "nile/baseline/by_name.hpp"
#include "nile/core/hash.hpp"
#include "nile/pixel/film.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/scramble/bit_permutation.hpp"
#include "nile/scramble/fast_owen.hpp"
#include "nile/scramble/fast_owen4.hpp"
#include "nile/scramble/owen.hpp"
#include "nile/scramble/owen4.hpp"
#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace g = nile::golden;

template <class T, std::size_t N>
void expect_golden(const std::vector<T>& got, const std::array<T, N>& want, const std::string& what) {
    ASSERT_EQ(got.size(), N) << what;
    std::size_t differ = 0, first = N;
    for (std::size_t i = 0; i < N; ++i)
        if (got[i] != want[i]) {
            ++differ;
            if (first == N) first = i;
        }
    EXPECT_EQ(differ, 0u) << what << ": " << differ << " of " << N << " values changed, first at " << first
                          << " (golden version " << g::version << ")";
}

const std::array<std::uint32_t, 192>& stored_baseline(std::size_t k) {
    static const std::array<const std::array<std::uint32_t, 192>*, 7> all{
        &g::baseline_independent, &g::baseline_stratified,  &g::baseline_sobol, &g::baseline_owensobol,
        &g::baseline_zsobol,      &g::baseline_paddedsobol, &g::baseline_zsz};
    return *all[k];
}

TEST(Golden, Baselines) {
    ASSERT_EQ(g::baselines.size(), nile::baseline_names.size());
    for (std::size_t k = 0; k < g::baselines.size(); ++k) {
        ASSERT_EQ(std::string_view{g::baselines[k]}, nile::baseline_names[k]);
        const auto any = nile::make_baseline(g::baselines[k], nile::image{g::width, g::height}, g::spp, g::seed);
        std::vector<std::uint32_t> v;
        std::visit(
            [&](const auto& b) {
                for (std::uint32_t y = 0; y < g::height; ++y)
                    for (std::uint32_t x = 0; x < g::width; ++x)
                        for (std::uint64_t s = 0; s < g::samples; ++s) {
                            const auto f = b.film(x, y, s);
                            v.push_back(f.x);
                            v.push_back(f.y);
                            for (int d = 0; d < g::dims; ++d) v.push_back(b.value(x, y, s, d));
                        }
            },
            any);
        expect_golden(v, stored_baseline(k), std::string{"baseline "} + g::baselines[k]);
    }
}

TEST(Golden, Sequences) {
    std::vector<std::uint32_t> sz, sobol;
    for (int d : g::sz_dims)
        for (auto i : g::indices) sz.push_back(nile::sz_sample(i, d));
    for (int d : g::sobol_dims)
        for (auto i : g::indices) sobol.push_back(nile::sobol_sample(i, d));
    expect_golden(sz, g::sz, "sz_sample");
    expect_golden(sobol, g::sobol, "sobol_sample");
}

TEST(Golden, Scramblers) {
    std::vector<std::uint32_t> owen, owen4, fast_owen, fast_owen4;
    std::vector<std::uint64_t> permuted;
    const auto seed32 = static_cast<std::uint32_t>(g::scramble_seed);
    for (auto v : g::scramble_inputs) {
        owen.push_back(nile::owen_scrambler{g::scramble_seed}(v));
        owen4.push_back(nile::owen4_scrambler{g::scramble_seed}(v));
        fast_owen.push_back(nile::fast_owen_scrambler{seed32}(v));
        fast_owen4.push_back(nile::fast_owen4_scrambler{seed32}(v));
        permuted.push_back(nile::permute_bits(v, g::permute_bits_width, g::scramble_seed));
    }
    expect_golden(owen, g::owen, "owen_scrambler");
    expect_golden(owen4, g::owen4, "owen4_scrambler");
    expect_golden(fast_owen, g::fast_owen, "fast_owen_scrambler");
    expect_golden(fast_owen4, g::fast_owen4, "fast_owen4_scrambler");
    expect_golden(permuted, g::permute_bits, "permute_bits");
}

TEST(Golden, ZIndexFilmAndHashes) {
    std::vector<std::uint64_t> codes;
    for (auto order : {nile::pixel_order::zorder, nile::pixel_order::morton}) {
        const nile::zindex z{nile::image{g::zindex_width, g::zindex_height}, g::zindex_spp, g::seed, order};
        for (std::uint32_t y = 0; y < g::zindex_height; ++y)
            for (std::uint32_t x = 0; x < g::zindex_width; ++x)
                for (std::uint64_t s = 0; s < g::zindex_samples; ++s) codes.push_back(z.index(x, y, s));
    }
    expect_golden(codes, g::zindex, "zindex");

    std::vector<std::uint32_t> film;
    for (int m : g::film_log2_spp)
        for (std::uint64_t s = 0; s < (std::uint64_t{1} << m); ++s) {
            const auto f = nile::film_position(s, m, nile::film_net_key(g::seed, static_cast<std::uint64_t>(m)));
            film.push_back(f.x);
            film.push_back(f.y);
        }
    expect_golden(film, g::film, "film_position");

    std::vector<std::uint64_t> hashes;
    for (auto i : g::indices) {
        hashes.push_back(nile::mix64(i));
        hashes.push_back(nile::hash_words({g::seed, i}));
        hashes.push_back(nile::derive_seed(g::seed, i));
        hashes.push_back(nile::mix32(static_cast<std::uint32_t>(i)));
    }
    expect_golden(hashes, g::hashes, "hashes");
}

TEST(Golden, Elements) {
    const auto elements = g::all_element_values();
    ASSERT_EQ(elements.size(), g::element_names.size());
    for (std::size_t k = 0; k < elements.size(); ++k) {
        ASSERT_EQ(elements[k].name, g::element_names[k]);
        const std::size_t first = g::element_offsets[k];
        const std::size_t end = k + 1 < elements.size() ? g::element_offsets[k + 1] : g::elements.size();
        const std::vector<std::uint32_t> stored(g::elements.begin() + static_cast<std::ptrdiff_t>(first),
                                                g::elements.begin() + static_cast<std::ptrdiff_t>(end));
        EXPECT_EQ(elements[k].words, stored)
            << "element " << elements[k].name << " (golden version " << g::version << ")";
    }
}

// The changelog's newest golden entry names the version the data carries, so a regeneration
// without a changelog entry fails.
TEST(Golden, ChangelogNamesTheCurrentVersion) {
    const auto changelog = std::filesystem::path{__FILE__}.parent_path() / "../../../CHANGELOG.md";
    std::ifstream in{changelog};
    ASSERT_TRUE(in) << "cannot read " << changelog;
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    const std::string marker = "Golden values version ";
    const auto at = s.find(marker);
    ASSERT_NE(at, std::string::npos) << "CHANGELOG.md has no \"" << marker << "N\" entry";
    EXPECT_EQ(std::stoi(s.substr(at + marker.size())), g::version)
        << "the first \"" << marker << "\" in CHANGELOG.md must be the current one";
}

} // namespace
