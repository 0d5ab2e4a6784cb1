// The first two SZ dimensions on the low 32 index bits, bit-reversed: for callers that hash in the
// reversed domain (fast Owen scrambles, fast_owen.hpp) and would otherwise reverse the values they
// read. On those columns SZ dimension 0 is van der Corput's (the identity once reversed) and
// dimension 1 is Sobol's second, the Pascal matrix mod 2 (tests/unit/sequence hold both to sz_sample).
#pragma once

#include "nile/core/device.hpp"

#include <cstdint>

namespace nile {

struct reversed_pair {
    std::uint32_t x, y;
};

/// Bit k of the result is digit k (weight 2^-(k+1)) of the value. Digit k of Sobol's second
/// dimension is the XOR of the index bits i with binom(i, k) odd, i.e. with k's bits a subset of
/// i's (Lucas): a superset sum over the five bit positions of k, ten shifts and masks.
NILE_HOST_DEVICE constexpr reversed_pair reversed_sobol_pair(std::uint32_t index) noexcept {
    std::uint32_t y = index;
    y ^= (y >> 1) & 0x55555555u;
    y ^= (y >> 2) & 0x33333333u;
    y ^= (y >> 4) & 0x0f0f0f0fu;
    y ^= (y >> 8) & 0x00ff00ffu;
    y ^= (y >> 16) & 0x0000ffffu;
    return {index, y};
}

} // namespace nile
