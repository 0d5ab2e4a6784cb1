#include "nile/sequence/device_sequence.hpp"

#include "nile/core/hash.hpp"
#include "nile/sequence/sz.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>

namespace {

// The generated columns are the host's matrices: a change to the construction that is not
// regenerated (tools/sz_columns.cpp) fails here, not on a GPU.
TEST(DeviceSequence, ColumnsAreTheMatrices) {
    for (int d = 0; d < nile::sz_dimensions; ++d)
        for (std::size_t j = 0; j < 64; ++j)
            ASSERT_EQ(nile::sequence_data::sz_columns[64 * static_cast<std::size_t>(d) + j],
                      nile::sz_matrix(d).columns[j])
                << "dimension " << d << ", column " << j;
}

// What a GPU computes, computed here: the same values as the byte tables, for indices as sparse as
// a sample's part in its pixel and as dense as any.
TEST(DeviceSequence, SampleByColumnsEqualsSzSample) {
    for (int d = 0; d < nile::sz_dimensions; ++d) {
        const auto dim = static_cast<std::size_t>(d);
        for (std::uint64_t s = 0; s < 256; ++s) ASSERT_EQ(nile::sz_sample_by_columns(s, dim), nile::sz_sample(s, d));
        for (std::uint64_t i = 0; i < 256; ++i) {
            const std::uint64_t n = nile::mix64(i * 256 + dim);
            ASSERT_EQ(nile::sz_sample_by_columns(n, dim), nile::sz_sample(n, d))
                << "dimension " << d << ", index " << n;
        }
        EXPECT_EQ(nile::sz_sample_by_columns(~std::uint64_t{0}, dim), nile::sz_sample(~std::uint64_t{0}, d));
    }
}

} // namespace
