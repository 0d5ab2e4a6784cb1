// The Z-indexing unit (DESIGN §2): maps (pixel, sample) to the composite index n that every SZ
// dimension reads. z = (pass << (2r + m)) | (morton(p) << m) | (s mod spp); n is z with its
// Morton-plus-sample digits base-4 Owen scrambled under one global seed (the shuffled quad-tree of
// the Z sampler, Ahmed & Wonka 2020), so each pixel and each aligned pixel block keep an aligned
// block of indices while the assignment of blocks to pixels is isotropic blue noise.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/hash.hpp"
#include "nile/pixel/image.hpp"
#include "nile/scramble/agl2.hpp"
#include "nile/scramble/prefix_hash.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace nile {

/// How pixels are assigned their index blocks.
enum class pixel_order {
    zorder, ///< base-4 Owen scrambled Morton order (default)
    morton, ///< plain Morton order, unscrambled (structured error; for comparison and tests)
};

inline constexpr int max_log2_spp = 20;

/// Whether spp is a design sample count: a power of two in [1, 2^20].
constexpr bool is_design_spp(std::uint64_t spp) noexcept {
    return is_power_of_two(spp) && spp <= (std::uint64_t{1} << max_log2_spp); // 0 is not a power of two
}

/// Checks a design sample count and returns its log2.
inline int checked_log2_spp(std::uint64_t spp) {
    if (!is_design_spp(spp))
        throw std::invalid_argument("nile: spp " + std::to_string(spp) +
                                    " must be a power of two in [1, 2^20]");
    return log2_floor(spp);
}

class zindex {
public:
    /// The per-pixel part of the scramble, computed once per pixel (DESIGN §7's pixel handle).
    struct pixel_key {
        std::uint64_t morton;        ///< morton(p), unscrambled
        std::uint64_t pass0_digits;  ///< the scrambled pixel digits of pass 0, already shifted
        std::uint64_t pass0_top;     ///< pass 0's scrambled top sample bits: nibble t is those of t
    };

    zindex(nile::image img, std::uint64_t spp, std::uint64_t seed, pixel_order order = pixel_order::zorder)
        : image_{img}, log2_spp_{checked_log2_spp(spp)},
          log2_resolution_{img.log2_padded_side()},
          seed_{seed}, pass0_key_{pass_key(0)}, order_{order} {}

    const nile::image& frame() const noexcept { return image_; }
    int log2_spp() const noexcept { return log2_spp_; }
    std::uint64_t seed() const noexcept { return seed_; }
    std::uint32_t spp() const noexcept { return std::uint32_t{1} << log2_spp_; }
    /// R = 2^log2_resolution is the padded square side, the smallest power of two >= max(W, H).
    int log2_resolution() const noexcept { return log2_resolution_; }
    /// Bits of one pass: 2·log2 R + log2 spp.
    int pass_bits() const noexcept { return 2 * log2_resolution_ + log2_spp_; }
    pixel_order order() const noexcept { return order_; }

    /// Whether sample index s of a pixel has a code (its pass fits in the 64-bit index).
    bool has_sample(std::uint64_t s) const noexcept {
        return pass_bits() == 0 || (s >> log2_spp_) >> (64 - pass_bits()) == 0;
    }

    /// The pixel's part of pass 0's scramble: its digits, and the top (up to four) bits of every
    /// sample's, whose digits are keyed by the pixel's code and the sample bits above them alone:
    /// a pixel's samples then hash only the digits below those (none up to 16 spp).
    pixel_key pixel(std::uint32_t x, std::uint32_t y) const {
        image_.check_pixel(x, y);
        const std::uint64_t morton = morton_encode(x, y);
        return {morton, scramble_digits(morton << log2_spp_, pass0_key_, log2_spp_, pass_bits()), top_table(morton)};
    }

    /// The composite index n of sample s of the pixel. Samples past spp continue into later passes
    /// (fresh blocks, never a repeat); a pass beyond 64 bits is an error.
    std::uint64_t index(const pixel_key& key, std::uint64_t s) const {
        check_sample(s);
        if ((s >> log2_spp_) != 0) return scrambled(key.morton, s);
        const int below_top = log2_spp_ - top_bits();
        const std::uint64_t top = ((key.pass0_top >> (4 * (s >> below_top))) & 15u) << below_top;
        return key.pass0_digits | top | scramble_digits((key.morton << log2_spp_) | s, pass0_key_, 0, below_top);
    }

    /// The same without a pixel key, for callers that index one sample at a time.
    std::uint64_t index(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        image_.check_pixel(x, y);
        check_sample(s);
        return scrambled(morton_encode(x, y), s);
    }

private:
    /// The sample bits whose scramble a pixel key holds.
    int top_bits() const noexcept { return log2_spp_ < 4 ? log2_spp_ : 4; }

    void check_sample(std::uint64_t s) const {
        if (!has_sample(s))
            throw std::out_of_range("nile: sample " + std::to_string(s) +
                                    " needs more passes than a 64-bit index holds");
    }

    /// The index of sample s of the pixel with this Morton code, every digit scrambled here.
    std::uint64_t scrambled(std::uint64_t morton, std::uint64_t s) const noexcept {
        const std::uint64_t pass = s >> log2_spp_;
        const std::uint64_t z = (morton << log2_spp_) | (s & low_mask(log2_spp_));
        const std::uint64_t pass_seed = pass == 0 ? pass0_key_ : pass_key(pass);
        return (pass << pass_bits()) | scramble_digits(z, pass_seed, 0, pass_bits());
    }

    std::uint64_t pass_key(std::uint64_t pass) const noexcept { return hash_words({seed_, pass}); }

    // Scrambles the digits of the pass-local code z in bits [from_bit, to_bit), where each bound
    // is 0 or ≡ m (mod 2), and returns them in place: the digit at `shift` (shift ≡ m mod 2) is
    // permuted by an AGL(2,2) map chosen by the hash of its node, the unscrambled digits above it
    // (node_key: a sentinel bit above the prefix, so nodes of different levels never share a key);
    // the pass is hashed in, so every pass gets its own scramble of its own block. With odd m the
    // lowest bit is a lone binary digit (as in pbrt-v4's ZSobol), flipped by a hash of everything
    // above it; its sentinel position (B - 1) is one no base-4 node uses.
    std::uint64_t scramble_digits(std::uint64_t z, std::uint64_t key, int from_bit,
                                  int to_bit) const noexcept {
        if (order_ == pixel_order::morton) return z & low_mask(to_bit) & ~low_mask(from_bit);
        const int lone = log2_spp_ & 1;
        std::uint64_t out = 0;
        for (int shift = to_bit - 2; shift >= lone && shift >= from_bit; shift -= 2) {
            const auto digit = static_cast<std::uint32_t>((z >> shift) & 3u);
            out |= std::uint64_t{agl2_apply(digit_choice(z, shift, key), digit)} << shift;
        }
        if (lone && from_bit == 0 && to_bit > 0) out |= (z ^ lone_flip(z, key)) & 1u;
        return out;
    }

    /// The AGL(2,2) map of the digit of z at `shift`, keyed by the digits above it.
    std::uint32_t digit_choice(std::uint64_t z, int shift, std::uint64_t key) const noexcept {
        const std::uint64_t node = node_key(z >> (shift + 2), pass_bits() - shift - 2);
        return agl2_choice(static_cast<std::uint32_t>(mix64(node ^ key) >> 32));
    }

    /// The flip of the lone lowest bit of z at odd m, keyed by every bit above it.
    std::uint64_t lone_flip(std::uint64_t z, std::uint64_t key) const noexcept {
        return mix64(node_key(z >> 1, pass_bits() - 1) ^ key) >> 63;
    }

    /// For pixel_key::pass0_top: the scrambled top bits of every pass-0 sample of the pixel, as
    /// nibbles, found digit by digit: a digit's map depends only on the bits above it, so the
    /// table's 16 entries take 1 + 4 hashes where scrambling each sample would take 32.
    std::uint64_t top_table(std::uint64_t morton) const noexcept {
        const int m = log2_spp_, below = m - top_bits(), lone = m & 1;
        if (order_ == pixel_order::morton) return 0xfedcba9876543210ull & low_mask(4 << top_bits());
        std::uint64_t table = 0; // nibble p: the scrambled bits of sample-bit prefix p
        int done = 0;            // the prefix bits the table holds
        for (int shift = m - 2; shift >= lone && shift >= below; shift -= 2, done += 2) {
            std::uint64_t next = 0;
            for (std::uint64_t p = 0; p < (std::uint64_t{1} << done); ++p) {
                const std::uint32_t choice = digit_choice((morton << m) | (p << (shift + 2)), shift, pass0_key_);
                const std::uint64_t above = ((table >> (4 * p)) & 15u) << 2;
                for (std::uint32_t d = 0; d < 4; ++d) next |= (above | agl2_apply(choice, d)) << (4 * ((p << 2) | d));
            }
            table = next;
        }
        if (lone && below == 0) { // m = 1 or 3: the lone bit is among the top bits
            std::uint64_t next = 0;
            for (std::uint64_t p = 0; p < (std::uint64_t{1} << done); ++p) {
                const std::uint64_t flip = lone_flip((morton << m) | (p << 1), pass0_key_);
                const std::uint64_t above = ((table >> (4 * p)) & 15u) << 1;
                for (std::uint64_t b = 0; b < 2; ++b) next |= (above | (b ^ flip)) << (4 * ((p << 1) | b));
            }
            table = next;
        }
        return table;
    }

    nile::image image_;
    int log2_spp_;
    int log2_resolution_;
    std::uint64_t seed_;
    std::uint64_t pass0_key_;
    pixel_order order_;
};

} // namespace nile
