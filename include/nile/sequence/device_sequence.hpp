// The SZ sequence as code on a GPU evaluates it (docs/GPU.md): from the generator matrices'
// columns (data/sz_columns.hpp, 64 KiB), which the device reads from its global memory, one XOR
// per set index bit; the same values as sz_sample.
//
// Why not the host's byte tables: they are 2 MiB, built at first use, and device code can read
// only what is in device memory. Copies of them would need a host call that uploads them and a
// device pointer in every sampler (a layout of the host's sampler that differs under nvcc, or 8
// more bytes for everyone); as static data of each translation unit's device code they would make
// every kernel's binary 2 MiB larger. The columns are 64 KiB of static data that the module loader
// sets, so nothing is set up by hand. In a pixel's first pass the samplers XOR a pixel's part
// (evaluated once per pixel handle) with the sample's part, whose log2 spp low bits are the only
// ones set: at 16 spp at most four loads per value, where a byte table needs one.
#pragma once

#include "nile/core/device.hpp"
#include "nile/core/gf2_matrix.hpp"
#include "nile/sequence/data/sz_columns.hpp"
#include "nile/sequence/sz_matrices.hpp"

#include <cassert>
#include <cstddef>
#include <cstdint>

namespace nile {

namespace sequence_data {
NILE_DEVICE_TABLE(sz_columns)
} // namespace sequence_data

static_assert(sequence_data::sz_columns.size() == 64 * static_cast<std::size_t>(sz_dimensions));

/// V = SZ_dim · index, dim < sz_dimensions (asserted in debug builds): what sz_sample gives, read
/// from the matrices' columns, on the host as well (where the tests compare the two).
constexpr std::uint32_t sz_sample_by_columns(std::uint64_t index, std::size_t dim) noexcept {
    assert(dim < static_cast<std::size_t>(sz_dimensions));
    return gf2_apply_set_bits(NILE_TABLE(sequence_data::sz_columns).data() + 64 * dim, index);
}

} // namespace nile
