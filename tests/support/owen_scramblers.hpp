// What every Owen scrambler of a 32-bit word promises, in base 2 and in base 4 alike: its leading
// output digits depend on the leading input digits alone, it is a bijection on 16-bit prefixes,
// and different seeds give different maps. Shared by the tests of the exact and the fast
// scramblers of both bases, each drawing its inputs from its own stream of random words.
#pragma once

#include "nile/core/hash.hpp"

#include "support/nets.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace nile::test {

/// The i-th scrambler of a test, from a well-mixed seed (the fast scramblers' documented input).
template <class Scrambler>
Scrambler make_scrambler(std::uint64_t i) {
    using seed_type = decltype(Scrambler::seed);
    return Scrambler{static_cast<seed_type>(derive_seed(i, 0))};
}

/// Of 20000 draws of a scrambler (one of eight), a word v and a word w that shares v's first d
/// digits of `digit_bits` bits (d from none to all 32 bits), how many scramble v and w to words
/// whose first d digits differ: 0 for an Owen scrambler in base 2^digit_bits.
template <class Scrambler, class Words>
int leading_digit_mismatches(int digit_bits, Words random_word) {
    const std::uint64_t digit_counts = 32 / static_cast<std::uint64_t>(digit_bits) + 1; // 0 to 32 bits
    int mismatches = 0;
    for (std::uint64_t i = 0; i < 20000; ++i) {
        const auto scramble = make_scrambler<Scrambler>(i % 8);
        const int bits = digit_bits * static_cast<int>(i % digit_counts);
        const std::uint32_t v = random_word(2 * i);
        const std::uint32_t low = bits == 32 ? 0u : ~0u >> bits;
        const std::uint32_t w = v ^ (random_word(2 * i + 1) & low);
        if (leading_digits(scramble(v), bits) != leading_digits(scramble(w), bits)) ++mismatches;
    }
    return mismatches;
}

/// How many distinct 16-bit prefixes `scramble` gives the 2^16 words with every 16-bit prefix and
/// the low half `tail`: all 2^16 when it is a bijection on prefixes (16 digits in base 2, 8 in
/// base 4).
template <class Scrambler>
std::size_t distinct_prefix_images(const Scrambler& scramble, std::uint32_t tail) {
    std::vector<bool> seen(1u << 16, false);
    std::size_t distinct = 0;
    for (std::uint32_t prefix = 0; prefix < (1u << 16); ++prefix) {
        const std::uint32_t image = scramble((prefix << 16) | tail) >> 16;
        if (!seen[image]) ++distinct;
        seen[image] = true;
    }
    return distinct;
}

/// "" when the scramblers of seeds 0, 1, 2, 3, the top bit, the top bit and 1, and of the first 32
/// make_scrambler seeds differ pairwise on the first 256 random words; otherwise the first two
/// seeds that give the same map there.
template <class Scrambler, class Words>
std::string first_seeds_alike(Words random_word) {
    using seed_type = decltype(Scrambler::seed);
    constexpr seed_type top_bit = seed_type{1} << (8 * sizeof(seed_type) - 1);
    std::vector<seed_type> seeds{0, 1, 2, 3, top_bit, top_bit | 1};
    for (std::uint64_t i = 0; i < 32; ++i) seeds.push_back(make_scrambler<Scrambler>(i).seed);
    for (std::size_t a = 0; a < seeds.size(); ++a)
        for (std::size_t b = a + 1; b < seeds.size(); ++b) {
            bool differ = false;
            for (std::uint64_t i = 0; i < 256 && !differ; ++i)
                differ = Scrambler{seeds[a]}(random_word(i)) != Scrambler{seeds[b]}(random_word(i));
            if (!differ) return "seeds " + std::to_string(seeds[a]) + " and " + std::to_string(seeds[b]);
        }
    return "";
}

} // namespace nile::test
