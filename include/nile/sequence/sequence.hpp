// What a sampler reads of its high-dimensional sequence, whichever it is: the byte tables of its
// first 256 dimensions and, for a sequence with more, the evaluation of the ones beyond. Each
// sequence's header (sz.hpp, sobol.hpp) specialises sequence_of for its kind, so that a typed
// sampler pulls in only its own sequence's tables: the Sobol' table (Boost's 3667 dimensions)
// only where a spec says `sequence sobol`.
#pragma once

#include "nile/sequence/byte_tables.hpp"

#include <cstddef>
#include <cstdint>

namespace nile {

enum class sequence_kind : std::uint8_t { sz, sobol };

/// Both sequences table their first 256 dimensions (8 KiB each), the ones samplers draw from.
inline constexpr std::size_t sequence_tabled_dimensions = 256;

struct sequence_tables {
    const gf2_byte_tables<sequence_tabled_dimensions>* tables;
    /// V_dim(n) for dim >= sequence_tabled_dimensions; null where the sequence has no more (SZ).
    std::uint32_t (*beyond)(std::uint64_t n, int dim) noexcept;
};

/// `static sequence_tables tables()` for each kind, defined by the kind's own header.
template <sequence_kind Kind>
struct sequence_of;

} // namespace nile
