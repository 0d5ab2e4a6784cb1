// The Z-indexing unit (DESIGN §2): maps (pixel, sample) to the composite index n that every SZ
// dimension reads. z = (pass << (2r + m)) | (morton(p) << m) | (s mod spp); n is z with its
// Morton-plus-sample digits scrambled by zindex_scramble (scramble/zindex_scramble.hpp) under one
// key per pass, so each pixel and each aligned pixel block keep an aligned block of indices while
// the assignment of blocks to pixels is isotropic blue noise. Morton order plus that scramble.
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/device.hpp"
#include "nile/core/hash.hpp"
#include "nile/pixel/image.hpp"
#include "nile/scramble/zindex_scramble.hpp"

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
        throw std::invalid_argument("nile: spp " + std::to_string(spp) + " must be a power of two in [1, 2^20]");
    return log2_floor(spp);
}

class zindex {
public:
    /// The per-pixel part of the scramble, computed once per pixel (DESIGN §7's pixel handle).
    struct pixel_key {
        std::uint64_t morton;       ///< morton(p), unscrambled
        std::uint64_t pass0_digits; ///< the scrambled pixel digits of pass 0, already shifted
        std::uint64_t pass0_top;    ///< pass 0's scrambled top sample bits: nibble t is those of t
    };

    zindex(nile::image img, std::uint64_t spp, std::uint64_t seed, pixel_order order = pixel_order::zorder)
        : image_{img},
          log2_spp_{checked_log2_spp(spp)},
          log2_resolution_{img.log2_padded_side()},
          seed_{seed},
          pass0_key_{pass_key(0)},
          scramble_{log2_spp_, pass_bits(), order == pixel_order::morton} {}

    NILE_HOST_DEVICE const nile::image& frame() const noexcept { return image_; }
    NILE_HOST_DEVICE int log2_spp() const noexcept { return log2_spp_; }
    NILE_HOST_DEVICE std::uint64_t seed() const noexcept { return seed_; }
    NILE_HOST_DEVICE std::uint32_t spp() const noexcept { return std::uint32_t{1} << log2_spp_; }
    /// R = 2^log2_resolution is the padded square side, the smallest power of two >= max(W, H).
    NILE_HOST_DEVICE int log2_resolution() const noexcept { return log2_resolution_; }
    /// Bits of one pass: 2·log2 R + log2 spp.
    NILE_HOST_DEVICE int pass_bits() const noexcept { return 2 * log2_resolution_ + log2_spp_; }

    /// Whether sample index s of a pixel has a code (its pass fits in the 64-bit index).
    NILE_HOST_DEVICE bool has_sample(std::uint64_t s) const noexcept {
        return pass_bits() == 0 || (s >> log2_spp_) >> (64 - pass_bits()) == 0;
    }

    /// The pixel's part of pass 0's scramble: its digits, and the top (up to four) bits of every
    /// sample's, whose digits are keyed by the pixel's code and the sample bits above them alone:
    /// a pixel's samples then hash only the digits below those (none up to 16 spp).
    NILE_HOST_DEVICE pixel_key pixel(std::uint32_t x, std::uint32_t y) const {
        image_.check_pixel(x, y);
        const std::uint64_t morton = morton_encode(x, y);
        return {morton, scramble_(morton << log2_spp_, pass0_key_, log2_spp_, pass_bits()),
                scramble_.prefix_table(morton, pass0_key_)};
    }

    /// The composite index n of sample s of the pixel. Samples past spp continue into later passes
    /// (fresh blocks, never a repeat); a pass beyond 64 bits is an error (on a GPU: a precondition).
    NILE_HOST_DEVICE std::uint64_t index(const pixel_key& key, std::uint64_t s) const {
        if ((s >> log2_spp_) != 0) { // pass 0 always fits: only later passes are checked
            check_sample(s);
            return scrambled(key.morton, s);
        }
        const int below_top = log2_spp_ - scramble_.top_bits();
        const std::uint64_t top = ((key.pass0_top >> (4 * (s >> below_top))) & 15u) << below_top;
        if (below_top == 0) return key.pass0_digits | top; // up to 16 spp the table holds every bit
        return key.pass0_digits | top | scramble_((key.morton << log2_spp_) | s, pass0_key_, 0, below_top);
    }

    /// The same without a pixel key, for callers that index one sample at a time.
    std::uint64_t index(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        image_.check_pixel(x, y);
        check_sample(s);
        return scrambled(morton_encode(x, y), s);
    }

private:
    NILE_HOST_DEVICE void check_sample(std::uint64_t s) const {
        NILE_CHECK_RANGE(has_sample(s), "nile: a sample needs more passes than a 64-bit index holds",
                         throw std::out_of_range("nile: sample " + std::to_string(s) +
                                                 " needs more passes than a 64-bit index holds"));
    }

    /// The index of sample s of the pixel with this Morton code, every digit scrambled here.
    NILE_HOST_DEVICE std::uint64_t scrambled(std::uint64_t morton, std::uint64_t s) const noexcept {
        const std::uint64_t pass = s >> log2_spp_;
        const std::uint64_t z = (morton << log2_spp_) | (s & low_mask(log2_spp_));
        const std::uint64_t pass_seed = pass == 0 ? pass0_key_ : pass_key(pass);
        return (pass << pass_bits()) | scramble_(z, pass_seed, 0, pass_bits());
    }

    NILE_HOST_DEVICE std::uint64_t pass_key(std::uint64_t pass) const noexcept { return hash_words({seed_, pass}); }

    nile::image image_;
    int log2_spp_;
    int log2_resolution_;
    std::uint64_t seed_;
    std::uint64_t pass0_key_;
    zindex_scramble scramble_;
};

} // namespace nile
