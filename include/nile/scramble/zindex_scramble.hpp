// The Z-index's scramble (DESIGN §2): a base-4 Owen scramble of the digits of a pass-local code
// z = morton(p) · spp + s (the shuffled quad-tree of the Z sampler, Ahmed & Wonka 2020), each
// digit permuted by the AGL(2,2) map that the node of the digits above it picks (owen4.hpp's node
// step); with odd log2 spp the lowest bit is a lone binary digit (as in pbrt-v4's ZSobol), flipped
// by a hash of everything above it. It scrambles codes, not 32-bit fractions: the digits run from
// bit B − 1 of a B-bit pass down to bit 0, and a caller may scramble a band of them at a time,
// which is how a pixel handle keeps its pixel's part (DESIGN §7).
#pragma once

#include "nile/core/bits.hpp"
#include "nile/scramble/agl2.hpp"
#include "nile/scramble/owen4.hpp"
#include "nile/scramble/prefix_hash.hpp"

#include <cstdint>

namespace nile {

class zindex_scramble {
public:
    /// The scramble of B = pass_bits-bit codes whose lowest log2_spp bits are the sample's;
    /// `identity` leaves every digit in place (plain Morton order).
    constexpr zindex_scramble(int log2_spp, int pass_bits, bool identity) noexcept
        : log2_spp_{static_cast<std::uint8_t>(log2_spp)},
          pass_bits_{static_cast<std::uint8_t>(pass_bits)},
          identity_{identity} {}

    /// The digits of z in bits [from_bit, to_bit) scrambled under `key`, in place (other bits 0);
    /// each bound is 0 or ≡ log2 spp (mod 2), so no digit is split. The digit at `shift` is keyed
    /// by the unscrambled digits above it (node_key: a sentinel bit above the prefix, so nodes of
    /// different levels never share a key); the lone bit's sentinel position (B − 1) is one no
    /// base-4 node uses.
    constexpr std::uint64_t operator()(std::uint64_t z, std::uint64_t key, int from_bit, int to_bit) const noexcept {
        if (identity_) return z & low_mask(to_bit) & ~low_mask(from_bit);
        const int lone = log2_spp_ & 1;
        std::uint64_t out = 0;
        for (int shift = to_bit - 2; shift >= lone && shift >= from_bit; shift -= 2) {
            const auto digit = static_cast<std::uint32_t>((z >> shift) & 3u);
            out |= std::uint64_t{agl2_apply(digit_map(z, shift, key), digit)} << shift;
        }
        if (lone && from_bit == 0 && to_bit > 0) out |= (z ^ lone_flip(z, key)) & 1u;
        return out;
    }

    /// The sample bits a pixel's prefix table holds: the top (up to four) of log2 spp.
    constexpr int top_bits() const noexcept { return log2_spp_ < 4 ? log2_spp_ : 4; }

    /// The pixel's prefix table: for every prefix t of the top_bits() sample bits, the scrambled
    /// bits of t as nibble t, for the pixel with Morton code `morton` under `key`. A digit's map
    /// depends only on the bits above it, so the table's 16 entries are found digit by digit with
    /// 1 + 4 hashes where scrambling each sample would take 32.
    constexpr std::uint64_t prefix_table(std::uint64_t morton, std::uint64_t key) const noexcept {
        const int m = log2_spp_, below = m - top_bits(), lone = m & 1;
        if (identity_) return 0xfedcba9876543210ull & low_mask(4 << top_bits());
        std::uint64_t table = 0; // nibble p: the scrambled bits of sample-bit prefix p
        int done = 0;            // the prefix bits the table holds
        for (int shift = m - 2; shift >= lone && shift >= below; shift -= 2, done += 2) {
            std::uint64_t next = 0;
            for (std::uint64_t p = 0; p < (std::uint64_t{1} << done); ++p) {
                const std::uint32_t map = digit_map((morton << m) | (p << (shift + 2)), shift, key);
                // Child d of prefix p is nibble 4p + d: the prefix's scrambled bits above, the
                // digit's image below, all four children from one table entry.
                const std::uint64_t above = ((table >> (4 * p)) & 15u) << 2;
                next |= (above * 0x1111u | agl2_images_of(map)) << (16 * p);
            }
            table = next;
        }
        if (lone && below == 0) { // m = 1 or 3: the lone bit is among the top bits
            std::uint64_t next = 0;
            for (std::uint64_t p = 0; p < (std::uint64_t{1} << done); ++p) {
                const std::uint64_t flip = lone_flip((morton << m) | (p << 1), key);
                const std::uint64_t above = ((table >> (4 * p)) & 15u) << 1;
                for (std::uint64_t b = 0; b < 2; ++b) next |= (above | (b ^ flip)) << (4 * ((p << 1) | b));
            }
            table = next;
        }
        return table;
    }

private:
    /// The AGL(2,2) map of the digit of z at `shift`: owen4's node map of the digits above it.
    constexpr std::uint32_t digit_map(std::uint64_t z, int shift, std::uint64_t key) const noexcept {
        return owen4_node_map(key, node_key(z >> (shift + 2), pass_bits_ - shift - 2));
    }

    /// The flip of the lone lowest bit of z at odd log2 spp, keyed by every bit above it.
    constexpr std::uint64_t lone_flip(std::uint64_t z, std::uint64_t key) const noexcept {
        return node_hash(key, node_key(z >> 1, pass_bits_ - 1)) >> 63;
    }

    // Bytes (log2 spp <= 20, a pass <= 64 bits): the scramble lives in every sampler's Z-index.
    std::uint8_t log2_spp_;
    std::uint8_t pass_bits_;
    bool identity_;
};

} // namespace nile
