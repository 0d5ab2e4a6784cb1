// The fast half-preserving base-4 scramble (fast_owen4_half.hpp): a nested bijection whose digit
// maps are the 16 half-preserving ones, each reached about equally often at every digit, with the
// node dependence its comment states.
#include "nile/scramble/fast_owen4_half.hpp"

#include "nile/core/hash.hpp"
#include "nile/scramble/agl2.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace {

/// Images of 0..3 under the map on digit k, packed two bits each; digits before k come from v.
std::uint32_t digit_map(std::uint64_t seed, std::uint32_t v, int k) {
    const int shift = 30 - 2 * k;
    const std::uint32_t prefix = k == 0 ? 0u : v & ~(~0u >> (2 * k));
    std::uint32_t packed = 0;
    for (std::uint32_t d = 0; d < 4; ++d)
        packed |= ((nile::fast_owen4_half_scrambler{seed}(prefix | (d << shift)) >> shift) & 3u) << (2 * d);
    return packed;
}

/// The 16 half-preserving maps, packed as digit_map packs them, numbered 0..15.
std::map<std::uint32_t, int> half_preserving_maps() {
    std::map<std::uint32_t, int> maps;
    for (std::uint32_t c = 0; c < 16; ++c) {
        const std::uint32_t choice = nile::agl2_half_preserving_choice(c);
        std::uint32_t packed = 0;
        for (std::uint32_t d = 0; d < 4; ++d) packed |= nile::agl2_apply(choice, d) << (2 * d);
        maps.emplace(packed, static_cast<int>(c));
    }
    return maps;
}

std::uint64_t seed_of(std::uint64_t i) {
    return nile::derive_seed(i, 5);
}
std::uint32_t prefix_of(std::uint64_t i) {
    return static_cast<std::uint32_t>(nile::mix64(~i) >> 32);
}

TEST(FastOwen4HalfScrambler, EveryDigitTakesEachHalfPreservingMapAboutEquallyOften) {
    const auto maps = half_preserving_maps();
    ASSERT_EQ(maps.size(), 16u);
    constexpr int draws = 32000; // 2000 per map: a 10% deviation is 4.6 standard deviations
    for (int k = 0; k < 16; ++k) {
        std::array<int, 16> count{};
        for (std::uint64_t i = 0; i < draws; ++i) {
            const auto it = maps.find(digit_map(seed_of(i), prefix_of(i), k));
            ASSERT_NE(it, maps.end()) << "digit " << k << ": a map that is not half-preserving";
            ++count[static_cast<std::size_t>(it->second)];
        }
        for (int c : count) {
            EXPECT_GT(c, draws / 16 * 9 / 10) << "digit " << k;
            EXPECT_LT(c, draws / 16 * 11 / 10) << "digit " << k;
        }
    }
}

TEST(FastOwen4HalfScrambler, IsANestedBijection) {
    // The first k output digits depend only on the first k input digits (whole digits: at an odd
    // level a swapped node's half is decided by the y bit) ...
    for (std::uint64_t i = 0; i < 4000; ++i) {
        const auto v = static_cast<std::uint32_t>(nile::mix64(i));
        const int bits = 2 * static_cast<int>(i % 17);
        const std::uint32_t keep = bits == 0 ? 0u : ~0u << (32 - bits);
        const std::uint32_t w = (v & keep) | (prefix_of(i) & ~keep);
        const nile::fast_owen4_half_scrambler scramble{seed_of(i / 64)};
        EXPECT_EQ(scramble(v) & keep, scramble(w) & keep) << "bits " << bits;
    }
    // ... and 8 digits map onto all 4^8 values (a bijection at every level follows from nesting).
    const nile::fast_owen4_half_scrambler scramble{seed_of(1)};
    std::vector<bool> seen(1u << 16, false);
    for (std::uint32_t v = 0; v < (1u << 16); ++v) {
        const std::uint32_t out = scramble((v << 16) | 0x5a5au) >> 16;
        ASSERT_FALSE(seen[out]);
        seen[out] = true;
    }
}

// Whether a map exchanges the axes: the input y bit moves the output x bit.
bool swaps(std::uint32_t packed) {
    return ((packed ^ (packed >> 2)) & 3u) == 2u;
}

TEST(FastOwen4HalfScrambler, SiblingNodesSwapIndependently) {
    // Taking the swap coins from the hash's output bits instead of its flip bits would make every
    // pair of siblings swap oppositely (see half_swap_coins).
    for (int k = 1; k < 16; ++k) {
        int same = 0;
        constexpr int draws = 8000;
        for (std::uint64_t i = 0; i < draws; ++i) {
            const std::uint32_t v = prefix_of(i), sibling = v ^ (1u << (32 - 2 * k));
            same += swaps(digit_map(seed_of(i), v, k)) == swaps(digit_map(seed_of(i), sibling, k));
        }
        EXPECT_GT(same, draws * 45 / 100) << "digit " << k;
        EXPECT_LT(same, draws * 55 / 100) << "digit " << k;
    }
}

TEST(FastOwen4HalfScrambler, NodeDependenceIsAsDocumented) {
    // Siblings (prefixes that differ in the last bit) show 128 of the 256 pairs of maps, the LK
    // limitation; prefixes that differ one bit earlier show all 256.
    for (int k : {1, 5, 15}) {
        for (int back : {1, 2}) {
            std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
            for (std::uint64_t i = 0; i < 30000; ++i) {
                const std::uint32_t v = prefix_of(i), other = v ^ (1u << (32 - 2 * k + back - 1));
                pairs.emplace(digit_map(seed_of(i), v, k), digit_map(seed_of(i), other, k));
            }
            EXPECT_EQ(pairs.size(), back == 1 ? 128u : 256u) << "digit " << k << ", bit " << back << " back";
        }
    }
}

} // namespace
