// The bn element's tile set (bn.hpp): written by tools/bn_optimiser.cpp, do not edit.
// Regenerate (docs/BN_TILES.md):
//   cmake --build build --target nile_bn_optimiser
//   build/tools/nile_bn_optimiser include/nile/element/data/bn_tiles.hpp docs/bn_tiles.png 20000
// Energy per point (Gaussian, sigma 0.55 cell), random ranks -> optimised: k=1 0.5091 -> 0.2466 k=2 0.6248 -> 0.5010 k=3 0.6280 -> 0.5311 k=4 0.6269 -> 0.5244 (not optimised)
#pragma once

#include <array>
#include <cstdint>

namespace nile::element::data {

/// The length of the Thue–Morse windows that name the 1D tiles.
inline constexpr int bn_window_length = 5;

/// The 1D tiles: Thue–Morse windows, first letter most significant, ascending.
inline constexpr std::array<std::uint8_t, 12> bn_windows = {5, 6, 9, 11, 12, 13, 18, 19, 20, 22, 25, 26};

/// 2D tile t = (x window t % 12, y window t / 12). Bits 2r, 2r + 1: the quadrant (2·x bit + y bit) of
/// rank r; bits 8 + 8q .. 15 + 8q: the tile in quadrant q.
inline constexpr std::array<std::uint64_t, 144> bn_tiles = {
    0x0d55135be4u, 0x0e56145c4eu, 0x155d0f571eu, 0x175f1159e1u, 0x0c54125a8du, 0x0d55135b4bu,
    0x165e1058e4u, 0x175f11594eu, 0x0c54125a4eu, 0x0e56145ce4u, 0x155d0f578du, 0x165e10581bu,
    0x19611f674eu, 0x1a622068b4u, 0x21691b634bu, 0x236b1d654eu, 0x18601e66b4u, 0x19611f671eu,
    0x226a1c644eu, 0x236b1d65e1u, 0x18601e664bu, 0x1a6220684eu, 0x21691b63b1u, 0x226a1c641bu,
    0x6d25732b4bu, 0x6e26742c78u, 0x752d6f2772u, 0x772f71294eu, 0x6c24722a2du, 0x6d25732b27u,
    0x762e70284bu, 0x772f712978u, 0x6c24722a72u, 0x6e26742c4eu, 0x752d6f272du, 0x762e702827u,
    0x853d8b434eu, 0x863e8c444eu, 0x8d45873fe4u, 0x8f4789414eu, 0x843c8a421eu, 0x853d8b43e4u,
    0x8e4688404eu, 0x8f4789414eu, 0x843c8a42b1u, 0x863e8c444eu, 0x8d45873f4eu, 0x8e468840e1u,
    0x0149074fe4u, 0x024a08501eu, 0x0951034b8du, 0x0b53054de4u, 0x0048064e1eu, 0x0149074fb4u,
    0x0a52044ce4u, 0x0b53054d4eu, 0x0048064e8du, 0x024a0850e4u, 0x0951034b1bu, 0x0a52044cb1u,
    0x0d55135b4bu, 0x0e56145cd8u, 0x155d0f57d2u, 0x175f11594eu, 0x0c54125a8du, 0x0d55135b2du,
    0x165e10584bu, 0x175f1159d8u, 0x0c54125ad2u, 0x0e56145c4eu, 0x155d0f578du, 0x165e10582du,
    0x79317f374eu, 0x7a3280384eu, 0x81397b331eu, 0x833b7d354eu, 0x78307e362du, 0x79317f374bu,
    0x823a7c344eu, 0x833b7d354eu, 0x78307e364eu, 0x7a3280384eu, 0x81397b332du, 0x823a7c341bu,
    0x853d8b43e4u, 0x863e8c44b4u, 0x8d45873f4bu, 0x8f478941e4u, 0x843c8a42b4u, 0x853d8b431eu,
    0x8e468840e4u, 0x8f478941e1u, 0x843c8a424bu, 0x863e8c44e4u, 0x8d45873fb1u, 0x8e4688401bu,
    0x0149074f4bu, 0x024a0850d8u, 0x0951034b78u, 0x0b53054d4eu, 0x0048064e2du, 0x0149074f27u,
    0x0a52044c4bu, 0x0b53054dd8u, 0x0048064e78u, 0x024a08504eu, 0x0951034b2du, 0x0a52044c27u,
    0x19611f67e4u, 0x1a6220684eu, 0x21691b63e4u, 0x236b1d65e4u, 0x18601e661eu, 0x19611f67e4u,
    0x226a1c64e4u, 0x236b1d654eu, 0x18601e66b1u, 0x1a622068e4u, 0x21691b634eu, 0x226a1c64e1u,
    0x6d25732be4u, 0x6e26742cb4u, 0x752d6f2727u, 0x772f7129e4u, 0x6c24722ab4u, 0x6d25732bb4u,
    0x762e7028e4u, 0x772f7129e4u, 0x6c24722a27u, 0x6e26742ce4u, 0x752d6f27b1u, 0x762e7028b1u,
    0x79317f374bu, 0x7a32803878u, 0x81397b3378u, 0x833b7d354eu, 0x78307e3687u, 0x79317f378du,
    0x823a7c344bu, 0x833b7d3578u, 0x78307e3678u, 0x7a3280384eu, 0x81397b3387u, 0x823a7c348du,
};

/// The tiles a walk may start from (picked by the seed): the ones the energy was measured from.
inline constexpr std::array<std::uint8_t, 16> bn_roots = {0, 9, 18, 27, 36, 45, 54, 63, 72, 81, 90, 99, 108, 117, 126, 135};

} // namespace nile::element::data
