// Hashes of the nodes of a value's digit tree, keyed by the full digit prefix, for the exact Owen
// scramblers (base 2 and base 4) and the Z-index. A sentinel bit above the prefix encodes the
// depth, so no two nodes share a key: the pitfall of prefix-only keys in public code
// (notes/elements.md §1.4).
#pragma once

#include "nile/core/hash.hpp"

#include <cstdint>

namespace nile {

/// The key of a tree node at depth `depth` (in binary digits, [0, 63]) whose prefix, right-aligned,
/// is `prefix` (< 2^depth): a 1 followed by the prefix's digits. Nodes of one depth differ in their
/// prefix, nodes of different depths in the sentinel's position, so distinct nodes have distinct
/// keys. The exact scramblers key a value's digits by it, the Z-index its pixel and sample digits.
constexpr std::uint64_t node_key(std::uint64_t prefix, int depth) noexcept {
    return (std::uint64_t{1} << depth) | prefix;
}

/// The key of the depth-`bits` node that holds v, for bits in [0, 32]: node_key of v's first
/// `bits` binary digits.
constexpr std::uint64_t prefix_node_key(std::uint32_t v, int bits) noexcept {
    return node_key(std::uint64_t{v} >> (32 - bits), bits);
}

/// The per-value part of a node hash, computed once per scrambled value. The seed is mixed before
/// it meets the keys: with `seed ^ key` alone, seeds that differ in low bits would give the same
/// node hashes on swapped nodes, i.e. related scrambles.
constexpr std::uint64_t prefix_seed_key(std::uint64_t seed) noexcept {
    return mix64(seed);
}

/// 64 uniform bits for the node with key `node` (node_key) under `seed_key`. Bijective in the key
/// for a fixed seed, so distinct nodes never get the same hash.
constexpr std::uint64_t node_hash(std::uint64_t seed_key, std::uint64_t node) noexcept {
    return mix64(seed_key ^ node);
}

/// node_hash of the depth-`bits` node that holds v.
constexpr std::uint64_t prefix_node_hash(std::uint64_t seed_key, std::uint32_t v, int bits) noexcept {
    return node_hash(seed_key, prefix_node_key(v, bits));
}

} // namespace nile
