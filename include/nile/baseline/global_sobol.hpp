// Baseline "sobol" (pbrt-v4's SobolSampler): one global Sobol' sequence over the image. Sample k
// of pixel p is the unique index in [k·4^r, (k+1)·4^r) whose dimensions (0, 1) fall into p
// (Grünschloß, Raab & Keller 2012), found by a fixed GF(2) solve; dimensions 0 and 1 give the film
// position, dimension d of a request reads Sobol' dimension d + 2 with a global fast Owen scramble.
// Only the pixel dimensions are per-pixel nets (paper Fig. 3).
//
// Baseline "owensobol" is the same sequence with its film randomised: the digits of dimensions 0
// and 1 below the pixel's own r digits are Owen-scrambled per seed, keyed by the digits above them
// (the pixel's column for dimension 0, its row for dimension 1), the top r digits left as they are.
// That is an Owen scramble whose first r levels are the identity: every pixel keeps its indices
// (the inversion still holds) and its film positions stay a net, but they vary with the seed,
// where "sobol"'s film is the same for every seed.
#pragma once

#include "nile/baseline/baseline.hpp"
#include "nile/core/bits.hpp"
#include "nile/core/gf2_matrix.hpp"
#include "nile/core/hash.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/scramble/fast_owen.hpp"
#include "nile/sequence/sobol.hpp"

namespace nile {

/// Whether the film's digits below the pixel are Owen-scrambled per seed ("owensobol") or not ("sobol").
enum class film_scramble { none, owen };

class global_sobol_baseline {
public:
    global_sobol_baseline(image img, std::uint64_t spp, std::uint64_t seed, film_scramble film = film_scramble::none)
        : image_{img},
          log2_resolution_{img.log2_padded_side()},
          seed_key_{seed_key(seed)},
          high_inverse_{pixel_solve_inverse(log2_resolution_)},
          film_scramble_{film} {
        (void)checked_log2_spp(spp); // the design spp does not change the global sequence, only its check
    }

    int max_dimensions() const noexcept { return sobol_dimensions - 2; }

    /// The sequence index of sample s of pixel (x, y).
    std::uint64_t index(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        image_.check_pixel(x, y);
        const int r = log2_resolution_;
        if (r > 0 && s >> (64 - 2 * r) != 0)
            throw std::out_of_range("nile: sample " + std::to_string(s) +
                                    " is beyond the 64-bit Sobol' index of this image");
        if (r == 0) return s;
        // Dimension 0 is the radical inverse: its first r digits are the low r index bits reversed.
        const std::uint64_t low = reverse_bits(x) >> (32 - r);
        const std::uint64_t base = (s << (2 * r)) | low;
        // Dimension 1's first r digits, minus what the known bits contribute, fix the bits r..2r-1.
        const std::uint32_t target = (y << (32 - r)) ^ (sobol_sample(base, 1) & ~(~0u >> r));
        const std::uint64_t high = reverse_bits(gf2_apply_digits(high_inverse_, target)) & low_mask(r);
        return base | (high << r);
    }

    film_fixed film(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        const std::uint64_t i = index(x, y, s);
        // The digits after the pixel's own r digits are the position inside the pixel.
        const film_fixed f{sobol_sample(i, 0) << log2_resolution_, sobol_sample(i, 1) << log2_resolution_};
        if (film_scramble_ == film_scramble::none) return f;
        return {fast_owen_scrambler{film_seed(0, x)}(f.x), fast_owen_scrambler{film_seed(1, y)}(f.y)};
    }

    std::uint32_t value(std::uint32_t x, std::uint32_t y, std::uint64_t s, int d) const {
        check_baseline_dimension(d, max_dimensions());
        const fast_owen_scrambler scramble{
            static_cast<std::uint32_t>(dimension_seed(seed_key_, static_cast<std::uint64_t>(d)))};
        return scramble(sobol_sample(index(x, y, s), d + 2));
    }

private:
    // The Owen seed of the film's axis `axis` below the pixel's digits `prefix` (its column or row).
    std::uint32_t film_seed(std::uint64_t axis, std::uint32_t prefix) const noexcept {
        return static_cast<std::uint32_t>(hash_words({seed_key_, axis, prefix}));
    }

    // The inverse of the r×r block of Sobol' dimension 1 (rows 0..r-1, index bits r..2r-1),
    // embedded in a 32×32 identity. The block is invertible because the first 4^r points form a
    // (0, 2r, 2)-net.
    static gf2_matrix32 pixel_solve_inverse(int r) {
        gf2_matrix32 block = gf2_identity();
        const auto& dim1 = sobol_matrix(1);
        for (int c = 0; c < r; ++c)
            block.columns[static_cast<std::size_t>(c)] = dim1.columns[static_cast<std::size_t>(r + c)] & ~(~0u >> r);
        return gf2_inverse(block).inverse;
    }

    image image_;
    int log2_resolution_;
    std::uint64_t seed_key_; // seed_key(seed): each value's Owen seed is one mix away
    gf2_matrix32 high_inverse_;
    film_scramble film_scramble_;
};

} // namespace nile
