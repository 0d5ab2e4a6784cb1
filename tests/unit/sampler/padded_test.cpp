// Padded dimensions past the spec (padded.hpp, DESIGN §7): per pixel and key a net in s for every
// pass, keys paired like random permutations, the same values from both samplers, a pure function
// of (pixel, s, seed, key).
#include "nile/core/hash.hpp"
#include "nile/load.hpp"
#include "nile/sampler/padded.hpp"
#include "nile/sampler/sampler.hpp"
#include "nile/scramble/bit_permutation.hpp"
#include "nile/scramble/fast_owen.hpp"
#include "nile/sequence/sz.hpp"
#include "support/nets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace {

constexpr char spec_text[] = "sampler padded { spp 16; dim 0 = start as lens; }";
using sampler16 = nile::sampler<spec_text>;

std::uint32_t fixed(float v) {
    return static_cast<std::uint32_t>(static_cast<double>(v) * 4294967296.0);
}

// Odd and even m, spp 1, and passes past the first.
TEST(Padded, EveryPassOfEveryPixelIsANetForEveryKey) {
    for (const std::uint64_t spp : {1u, 2u, 16u, 32u, 256u}) {
        const int m = nile::log2_floor(spp);
        const sampler16 s{nile::image{3, 2}, 11, nile::samples_per_pixel{spp}};
        for (std::uint32_t y = 0; y < 2; ++y)
            for (std::uint32_t x = 0; x < 3; ++x)
                for (const std::uint64_t key : {0ull, 1ull, 0xdeadbeefull, ~0ull})
                    for (std::uint64_t pass = 0; pass < 3; ++pass) {
                        const auto px = s.pixel(x, y);
                        std::vector<std::uint32_t> one;
                        std::vector<std::array<std::uint32_t, 2>> two;
                        for (std::uint64_t i = pass * spp; i < (pass + 1) * spp; ++i) {
                            const auto smp = px.sample(i);
                            one.push_back(fixed(smp.padded<1>(key).x));
                            const nile::value2 v = smp.padded<2>(key);
                            two.push_back({fixed(v.x), fixed(v.y)});
                        }
                        EXPECT_TRUE(nile::test::is_stratified_1d(one, m))
                            << "spp " << spp << ", pixel (" << x << ", " << y << "), key " << key << ", pass " << pass;
                        EXPECT_TRUE(nile::test::is_dyadic_02_net(two, m))
                            << "spp " << spp << ", pixel (" << x << ", " << y << "), key " << key << ", pass " << pass;
                    }
    }
}

// Two keys' strata pair like a random permutation. Over 4096 pixels of 16 samples, the joint
// level-2 strata (4 × 4) of two keys are uniform: χ² with 9 degrees of freedom below 27.88
// (p = 0.001; measured 11.8, 14.4, 4.3 for seeds 3, 4, 5). Within a pixel the table has fixed
// margins (4 per stratum), and under a uniformly random pairing its χ² has mean
// (r − 1)(c − 1) · N / (N − 1) = 9.6; one shuffle for every key gives 48 and a jointly stratified
// (Latin) pairing 0. The hashed shuffle (permute_bits, the paddedsobol baseline's) measures
// 10.2–10.4, slightly more clumped than a uniform permutation, so the bound is [8, 12].
TEST(Padded, TwoKeysPairTheirStrataLikeARandomPermutation) {
    const sampler16 s{nile::image{64, 64}, 3};
    std::array<double, 16> joint{};
    double per_pixel = 0;
    for (std::uint32_t y = 0; y < 64; ++y)
        for (std::uint32_t x = 0; x < 64; ++x) {
            std::array<int, 16> table{};
            const auto px = s.pixel(x, y);
            for (std::uint64_t i = 0; i < 16; ++i) {
                const auto smp = px.sample(i);
                const auto a = nile::test::leading_digits(fixed(smp.padded<1>(0x1234).x), 2);
                const auto b = nile::test::leading_digits(fixed(smp.padded<1>(0x5678).x), 2);
                ++table[a * 4 + b];
                ++joint[a * 4 + b];
            }
            for (const int c : table) per_pixel += (c - 1.0) * (c - 1.0);
        }
    double chi_square = 0;
    for (const double c : joint) chi_square += (c - 4096.0) * (c - 4096.0) / 4096.0;
    EXPECT_LT(chi_square, 27.88);
    const double mean = per_pixel / (64 * 64);
    EXPECT_GT(mean, 8.0) << "mean per-pixel chi-square " << mean;
    EXPECT_LT(mean, 12.0) << "mean per-pixel chi-square " << mean;
}

// padded_value as DESIGN §7 defines it, read the slow way: SZ dimensions 0 and 1 from their tables
// (all 64 index columns) at the shuffled index, each scrambled by a fast Owen scramble with its own
// reversals, against the fast path, which reads the pair bit-reversed without tables and adds
// the high columns' part only past 2^32 (sequence/reversed_sobol_pair.hpp).
nile::value2 padded_the_slow_way(std::uint64_t request, int m, std::uint64_t s) {
    const std::uint64_t pass = s >> m, seed_of_request = nile::mix64(request);
    const std::uint64_t second_key = pass == 0 ? seed_of_request : nile::mix64(seed_of_request ^ pass);
    const std::uint64_t index = (pass << m) | nile::permute_bits_by_rounds(s, m, request ^ pass, second_key);
    const auto axis = [&](int d) {
        const std::uint32_t seed = static_cast<std::uint32_t>(seed_of_request >> (32 * d));
        return nile::fast_owen_scrambler{seed}(nile::sz_sample(index, d));
    };
    return nile::to_value(nile::fixed2{axis(0), axis(1)});
}

TEST(Padded, TheFastPathEqualsTheSequenceReadByItsTablesAtEveryIndex) {
    for (const int m : {0, 1, 4, 9})
        for (const std::uint64_t request : {0x0123456789abcdefull, 0xfedcba9876543210ull})
            for (const std::uint64_t first : {0ull, 1000ull << m, (1ull << 32) - 3, (1ull << 40) + 77, ~0ull - 40})
                for (std::uint64_t s = first; s - first < 40; ++s) {
                    const nile::value2 fast = nile::padded_value<2>(request, m, s);
                    const nile::value2 slow = padded_the_slow_way(request, m, s);
                    ASSERT_EQ(fast.x, slow.x) << "m " << m << ", s " << s;
                    ASSERT_EQ(fast.y, slow.y) << "m " << m << ", s " << s;
                    ASSERT_EQ(nile::padded_value<1>(request, m, s).x, slow.x) << "m " << m << ", s " << s;
                }
}

TEST(Padded, KeysSeedsAndPixelsGiveOtherValuesAndCallsRepeat) {
    const sampler16 s{nile::image{4, 4}, 5}, other_seed{nile::image{4, 4}, 6};
    const auto px = s.pixel(1, 1), other_pixel = s.pixel(2, 1), same_pixel = other_seed.pixel(1, 1);
    int differ_by_key = 0, differ_by_pixel = 0, differ_by_seed = 0;
    for (std::uint64_t i = 0; i < 16; ++i) {
        const auto smp = px.sample(i);
        EXPECT_EQ(smp.padded<2>(7).x, smp.padded<2>(7).x);
        EXPECT_EQ(smp.padded<2>(7).x, s.pixel(1, 1).sample(i).padded<2>(7).x);
        differ_by_key += smp.padded<2>(7).x != smp.padded<2>(8).x;
        differ_by_pixel += smp.padded<2>(7).x != other_pixel.sample(i).padded<2>(7).x;
        differ_by_seed += smp.padded<2>(7).x != same_pixel.sample(i).padded<2>(7).x;
    }
    EXPECT_GE(differ_by_key, 15);
    EXPECT_GE(differ_by_pixel, 15);
    EXPECT_GE(differ_by_seed, 15);
}

TEST(Padded, TypedAndDynamicSamplersAgree) {
    const sampler16 t{nile::image{5, 3}, 9};
    const nile::dynamic_sampler d{nile::load_text(spec_text), nile::image{5, 3}, 9};
    for (std::uint32_t y = 0; y < 3; ++y)
        for (std::uint32_t x = 0; x < 5; ++x)
            for (std::uint64_t i = 0; i < 40; ++i) {
                const auto a = t.pixel(x, y).sample(i);
                const auto b = d.pixel(x, y).sample(i);
                for (const std::uint64_t key : {0ull, 42ull}) {
                    EXPECT_EQ(a.padded<1>(key).x, b.padded<1>(key).x);
                    EXPECT_EQ(a.padded<2>(key).x, b.padded<2>(key).x);
                    EXPECT_EQ(a.padded<2>(key).y, b.padded<2>(key).y);
                }
            }
}

} // namespace
