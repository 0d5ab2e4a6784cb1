// The bn tile table (include/nile/element/data/bn_tiles.hpp), checked while compiling: it is the
// ART grammar of Thue–Morse windows, every tile ranks its quadrants by a half-preserving
// permutation, and the walk from every tile down to the design resolution (16 slices, two base-4
// levels) is a bijective tree map with axis-aligned halves: static order by table.
#include "nile/element/bn.hpp"

#include <bit>

namespace {

using namespace nile::element;
namespace data = nile::element::data;

constexpr int window_length = data::bn_window_length;
constexpr unsigned window_mask = (1u << window_length) - 1u;

constexpr unsigned thue_morse(unsigned i) {
    return static_cast<unsigned>(std::popcount(i)) & 1u;
}

/// Whether w occurs in the Thue–Morse word (every window of length L occurs within its first 2^(L+2) letters).
constexpr bool is_window(unsigned w) {
    for (unsigned end = window_length - 1; end < (4u << window_length); ++end) {
        unsigned x = 0;
        for (unsigned j = end + 1 - window_length; j <= end; ++j) x = (x << 1) | thue_morse(j);
        if (x == w) return true;
    }
    return false;
}

// The 1D tiles are exactly the windows, ascending.
constexpr bool windows_are_the_grammar() {
    std::size_t next = 0;
    for (unsigned w = 0; w <= window_mask; ++w)
        if (is_window(w) && (next == data::bn_windows.size() || data::bn_windows[next++] != w)) return false;
    return next == data::bn_windows.size();
}
static_assert(windows_are_the_grammar());
static_assert(data::bn_tiles.size() == data::bn_windows.size() * data::bn_windows.size());

/// Child b of window w: the window that ends at letter 2p + b of μ(w), w ending at letter p.
constexpr unsigned window_child(unsigned w, unsigned b) {
    unsigned image = 0; // the last L + 1 letters of μ(w) suffice
    for (int j = window_length / 2; j >= 0; --j) {
        const unsigned letter = (w >> j) & 1u;
        image = (image << 2) | (letter << 1) | (letter ^ 1u);
    }
    return (image >> (1u - b)) & window_mask;
}

constexpr unsigned window_index(unsigned w) {
    for (unsigned i = 0; i < data::bn_windows.size(); ++i)
        if (data::bn_windows[i] == w) return i;
    return ~0u;
}

// Every tile's children are its windows' children, quadrant q = (x bit q >> 1, y bit q & 1), and
// its ranks are a permutation whose ranks 0, 1 (and so 2, 3) are an axis-aligned half.
constexpr bool tiles_follow_the_grammar() {
    const auto n = static_cast<unsigned>(data::bn_windows.size());
    for (unsigned t = 0; t < data::bn_tiles.size(); ++t) {
        const std::uint64_t entry = data::bn_tiles[t];
        const unsigned wx = data::bn_windows[t % n], wy = data::bn_windows[t / n];
        for (unsigned q = 0; q < 4; ++q) {
            const unsigned child = static_cast<unsigned>(entry >> (8 + 8 * q)) & 0xffu;
            if (child != window_index(window_child(wy, q & 1u)) * n + window_index(window_child(wx, q >> 1)))
                return false;
        }
        unsigned seen = 0;
        for (unsigned r = 0; r < 4; ++r) seen |= 1u << ((entry >> (2 * r)) & 3u);
        const unsigned half = static_cast<unsigned>((entry ^ (entry >> 2)) & 3u);
        if (seen != 15u || half == 0u || half == 3u) return false;
    }
    return true;
}
static_assert(tiles_follow_the_grammar());

/// From every tile, the walk of two levels sends the 16 rank pairs to the 16 level-2 cells, each
/// level-1 rank to one quadrant, and each first rank bit (levels 1 and 3) to an axis-aligned half.
constexpr bool walks_keep_static_order() {
    for (unsigned root = 0; root < data::bn_tiles.size(); ++root) {
        unsigned cells = 0;
        for (std::uint32_t ranks = 0; ranks < 16; ++ranks) {
            const std::uint32_t v = ranks << 28;
            const std::uint32_t out = bn_tile_walk(root, v, 2);
            cells |= 1u << (out >> 28);
            if ((bn_tile_walk(root, v, 1) >> 30) != (out >> 30)) return false;
            for (int level : {0, 1}) { // the sibling rank of the same first bit
                const int shift = 30 - 2 * level;
                const std::uint32_t pair = bn_tile_walk(root, v ^ (1u << shift), 2);
                const std::uint32_t d = ((out ^ pair) >> shift) & 3u;
                if (nile::leading_bits(out ^ pair, 2 * level) != 0 || (d != 1u && d != 2u)) return false;
            }
        }
        if (cells != 0xffffu) return false;
    }
    return true;
}
static_assert(walks_keep_static_order());

static_assert(bn<>::order == nile::order_proof::table);
static_assert(bn<>{}.walk_levels({4, 0}) == 4 && bn<>{64}.walk_levels({3, 0}) == 5);

} // namespace

// The element's own walk (what the static-order check of a typed sampler reads) agrees.
static_assert(bn<>::first_order_violation() == 0);
