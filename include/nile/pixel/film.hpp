// Film positions inside a pixel (DESIGN §2). The subpixel cell is demorton(s mod spp): a 2^k grid
// for even m = 2k, 2^(k+1) columns × 2^k rows for odd m = 2k + 1. The cell's coarse levels come
// from the high digits of s, the elements' major intervals from the low digits of n, so film and
// elements are jointly stratified per pixel. Inside its cell the sample takes the one point of the
// pixel's own scrambled (0,m,2)-net that lies there, so the pixel's film passes every elementary
// split, not only the square one.
//
// The net is Hammersley's: point j has x digits j_0, j_1, ..., j_(m-1) (the radical inverse) and
// y digits j_(m-1), ..., j_0 (j / 2^m). A box fixing a leading digits of x and m - a of y fixes
// every digit of j once, so the net is a (0,m,2)-net. Its point in cell (cx, cy) has its x digits
// below the cell equal to cy's bits read from the lowest up, and its y digits below the cell equal
// to cx's: no solve is needed, the system is a bit permutation.
//
// Each axis then gets a nested (Owen-type) scramble, seeded per pixel and pass: the flip of every
// digit below the cell is a hash of all the digits above it, so the net property survives and the
// digits below m are hashed. The scramble's flips on the cell's own digits are left out (the cell
// is fixed by s): two hashes and four small reversals fewer, and measured better where a film's
// error comes from, edges. Mean GL2 at 64 spp is the same (0.01325; 0.01327 for an exact Owen
// scramble of every digit; 0.0312 for a jittered grid); the box-filtered error of hard edges is
// 4–6 % lower and nile eval's pixel_filter scene 8 % lower than with the cell digits scrambled too,
// but that of a smooth integrand 15 % (64 spp) to 34 % (256 spp) higher (docs/RESULTS.md).
#pragma once

#include "nile/core/bits.hpp"
#include "nile/core/device.hpp"
#include "nile/core/hash.hpp"
#include "nile/scramble/fast_owen.hpp"

#include <array>
#include <cstdint>

namespace nile {

namespace detail {

/// outer_unshuffle of every 10-bit Morton code (x | y << 16, five bits each): a cell of up to
/// 2^20 samples in two loads of a 4 KiB table, where the shift network takes four dependent swaps.
inline constexpr std::array<std::uint32_t, 1024> morton_chunk_axes = [] {
    std::array<std::uint32_t, 1024> table{};
    for (std::uint32_t code = 0; code < table.size(); ++code) table[code] = outer_unshuffle(code);
    return table;
}();
NILE_DEVICE_TABLE(morton_chunk_axes)

} // namespace detail

/// A film position as two 32-bit fixed-point fractions of the pixel.
struct film_fixed {
    std::uint32_t x, y;
};

/// The film position of within-pixel sample `within` (= s mod spp) of a pixel with spp = 2^m
/// (m <= 20), in the net keyed by `net_key` (film_net_key: one per pixel and pass).
constexpr film_fixed film_position(std::uint64_t within, int log2_spp, std::uint64_t net_key) noexcept {
    // The cell is the Morton code's two axes, ten bits of the code at a time (within < 2^20).
    const auto code = static_cast<std::uint32_t>(within);
    const std::uint32_t axes =
        NILE_TABLE(detail::morton_chunk_axes)[code & 0x3ffu] | NILE_TABLE(detail::morton_chunk_axes)[code >> 10] << 5;
    const std::uint32_t cx = axes & 0xffffu, cy = axes >> 16;
    // Unsigned: the halving needs no sign correction.
    const auto m = static_cast<unsigned>(log2_spp);
    const unsigned x_bits = (m + 1) / 2, y_bits = m / 2;
    // Each axis in the bit-reversed domain of the hash (first digit = bit 0): the cell's digits key
    // the digits below them, which are the other axis's cell bits from the lowest up.
    const std::uint32_t x_hash = fast_owen_reversed(cx | cy << x_bits, static_cast<std::uint32_t>(net_key));
    const std::uint32_t y_hash = fast_owen_reversed(cy | cx << y_bits, static_cast<std::uint32_t>(net_key >> 32));
    // One 64-bit reversal turns both back (it swaps the halves: x's digits come back low).
    const std::uint64_t below = reverse_bits((std::uint64_t{x_hash} << 32) | y_hash);
    // The cell on top, the scrambled digits below it; 64-bit shifts keep a zero-bit cell defined.
    const auto place = [](std::uint32_t cell, unsigned cell_bits, std::uint32_t digits) {
        return static_cast<std::uint32_t>((std::uint64_t{cell} << 32 >> cell_bits) | (digits & (~0u >> cell_bits)));
    };
    return {place(cx, x_bits, static_cast<std::uint32_t>(below)),
            place(cy, y_bits, static_cast<std::uint32_t>(below >> 32))};
}

/// The seed of the film's stream under a sampler's global seed: the film is seeded like a
/// dimension past the last SZ dimension, so it never shares a seed with an element. Samplers
/// compute it once.
constexpr std::uint64_t film_seed(std::uint64_t global_seed) noexcept {
    constexpr std::uint64_t film_stream = 0x66696c6dull; // "film"
    return derive_seed(global_seed, film_stream);
}

/// The key of one pixel's film net in one pass, from film_seed(global seed) and the pixel part of
/// its composite indices, n >> m, which the Z-index gives each (pixel, pass) alone. A bijection of
/// the pixel part (odd multiplier, then mix64), so no two pixels or passes share a net.
constexpr std::uint64_t film_net_key(std::uint64_t film_seed, std::uint64_t pixel_part) noexcept {
    return mix64(film_seed ^ (pixel_part * 0x9e3779b97f4a7c15ull));
}

} // namespace nile
