// What the instruction-count programs share (scripts/count-instructions): a way to keep a value
// alive and the loop over pixels and their 16 samples that each part runs in.
#pragma once

#include <cstdint>

namespace nile::bench {

/// Keeps a value alive as benchmark::DoNotOptimize does, without the benchmark library.
template <class T>
void keep(const T& value) {
    asm volatile("" : : "g"(&value) : "memory");
}

/// `take` of each of the 16 samples of `pixels` pixels of a 64 x 64 image, pixel by pixel. Not
/// inlined, so that each part's loop compiles alone: inlined into main, every part's code would
/// depend on how many others main holds.
template <class Sampler, class Take>
[[gnu::noinline]] void render(const Sampler& s, long pixels, Take take) {
    for (long p = 0; p < pixels; ++p) {
        const auto px = s.pixel(static_cast<std::uint32_t>(p % 64), static_cast<std::uint32_t>((p / 64) % 64));
        for (std::uint64_t i = 0; i < 16; ++i) take(px.sample(i));
    }
}

} // namespace nile::bench
