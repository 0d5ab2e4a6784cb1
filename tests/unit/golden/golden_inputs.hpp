// The fixed inputs of the golden values (golden_data.hpp, written by scripts/regenerate-golden).
// Changing an input changes the data: regenerate and bump the version as for a change of values.
#pragma once

#include <array>
#include <cstdint>

namespace nile::golden {

// Baselines: every pixel of a 2 x 2 image, 8 samples (two passes of spp 4), film then d0..d3.
inline constexpr std::array<const char*, 7> baselines{"independent", "stratified",  "sobol", "owensobol",
                                                      "zsobol",      "paddedsobol", "zsz"};
inline constexpr std::uint32_t width = 2, height = 2;
inline constexpr std::uint64_t spp = 4, samples = 8, seed = 7;
inline constexpr int dims = 4;

// Sequences: these dimensions at these indices (beyond 2^32 and at the top of the 64-bit range too).
inline constexpr std::array<int, 10> sz_dims{0, 1, 2, 3, 4, 15, 16, 100, 254, 255};
inline constexpr std::array<int, 8> sobol_dims{0, 1, 2, 3, 10, 100, 1000, 3666};
inline constexpr std::array<std::uint64_t, 9> indices{
    0, 1, 2, 3, 5, 1000, (std::uint64_t{1} << 32) + 3, 0xdeadbeefcafef00dull, ~std::uint64_t{0}};

// Scramblers: these inputs under this seed (the 32-bit scramblers take its low half).
inline constexpr std::uint64_t scramble_seed = 0x9e3779b97f4a7c15ull;
inline constexpr std::array<std::uint32_t, 8> scramble_inputs{0u,          1u,          0x80000000u, 0x40000000u,
                                                              0x12345678u, 0x9abcdef0u, 0xfffffffeu, 0xffffffffu};
inline constexpr int permute_bits_width = 20;

// Z-index: every pixel of a 3 x 2 image (padded to 4 x 4), spp 8, two passes, both pixel orders.
inline constexpr std::uint32_t zindex_width = 3, zindex_height = 2;
inline constexpr std::uint64_t zindex_spp = 8, zindex_samples = 16;

// Film positions: every within-pixel sample for these log2 spp, jitter key hash_combine(seed, s).
inline constexpr std::array<int, 3> film_log2_spp{0, 3, 4};

// Elements (golden_elements.hpp): V = SZ dimension element_dimension (and the next, for the O2
// pair) at indices 0 .. element_samples - 1 and then `indices`, under the context of a spp 16
// sampler with `seed` for that dimension.
inline constexpr int element_dimension = 0;
inline constexpr std::uint64_t element_samples = 16;
inline constexpr int element_log2_spp = 4;

} // namespace nile::golden
