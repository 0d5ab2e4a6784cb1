// Searches for SZ band factors that lower the t-value of cross-band pairs (issue 16 item 5;
// docs/REFERENCE.md "Where to put coupled subspaces"). Prints what it finds; changes nothing.
//
// Today SZ[16j + k] = SZ[k] · F_j, F_j = Pascal256(j·γ) (sz_matrices.hpp). Any unit upper
// triangular F_j common to a band keeps every stated property of the band: its dimensions stay
// unit upper triangular, P·SZ[2i] = SZ[2i+1] still holds, and the first m columns of C·F_j are
// those of C times F_j's invertible leading m × m block, so every rank that decides a net
// property is unchanged (pairs (0,2), quadruples base-4 (0,4), 16-bands base-16 (0,16), every m).
// What F_j decides is how bands meet. Pascal256's leading 8 × 8 block is the identity, so SZ[k]
// and SZ[16j + k] share 8 columns and the pair has t = 7 at m = 8. The candidates here are
// F_j = Pascal256(j·γ) · blockdiag(U_j, U_j, U_j, U_j) with U_j an 8 × 8 unit upper triangular
// matrix, which leaves only the leading block to choose: at m ≤ 8 a pair of bands i, j reads U_i
// and U_j and nothing else of F. Columns 0..31 only, as the lint reads them.
//
// A bound no search beats: row 0 of a unit upper triangular matrix, on its first 8 columns, is
// one of 2^7 = 128 words (column 0 is 1), and two dimensions with the same word have t = 7 at
// m = 8 (rows a0 and b0 are dependent). Within a band the words differ (it is a base-16 (0,16)-
// sequence), so 256 dimensions put at least 128 pairs in different bands at t = 7, and already
// dimensions 0..128 hold one. What a search can lower is how many pairs are at t = 7 (today 1920:
// each row-0 word serves one dimension of every band) and how far from dimension 0 the first one
// lies (today dimension 16). So bands are chosen one after another (greedy): for band j, among
// `candidates` hashed U_j, the one whose histogram of t at m = 8 against every dimension of bands
// 0 .. j−1 is least, read from t = 8 down (fewest pairs at the worst t, then at the next, ...).
//
// Usage: nile_sz_band_search [CANDIDATES [SEED]]   (defaults 2000 and 1; the same output each run)
#include "nile/core/gf2_matrix.hpp"
#include "nile/core/gf2_pair_t_value.hpp"
#include "nile/core/hash.hpp"
#include "nile/sequence/sz.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

namespace {

using nile::gf2_matrix32;

constexpr int bands = nile::sz_dimensions / 16;
constexpr int judged_m = 8;
constexpr int reported_m = 12;

using band_dims = std::array<gf2_matrix32, 16>;

gf2_matrix32 leading(int dim) {
    return nile::gf2_leading_columns(nile::sz_matrix(dim));
}

/// U as 8 column bytes (bit r of byte c = row r), repeated on the four 8-bit blocks of 32 columns.
gf2_matrix32 block_diagonal(const std::array<std::uint8_t, 8>& u) {
    gf2_matrix32 d;
    for (int b = 0; b < 4; ++b)
        for (int c = 0; c < 8; ++c)
            for (int r = 0; r < 8; ++r) d.set(8 * b + r, 8 * b + c, (u[static_cast<std::size_t>(c)] >> r) & 1);
    return d;
}

std::array<std::uint8_t, 8> identity_block() {
    std::array<std::uint8_t, 8> u{};
    for (int c = 0; c < 8; ++c) u[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(1u << c);
    return u;
}

/// Candidate `index` of band j: hashed entries above the diagonal, ones on it.
std::array<std::uint8_t, 8> hashed_block(std::uint64_t seed, int band, std::uint64_t index) {
    const std::uint64_t bits = nile::mix64(nile::hash_words({seed, static_cast<std::uint64_t>(band), index}));
    std::array<std::uint8_t, 8> u{};
    for (int c = 0; c < 8; ++c) {
        const auto above = static_cast<std::uint8_t>((bits >> (8 * c)) & ((1u << c) - 1u));
        u[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(above | (1u << c));
    }
    return u;
}

band_dims band_with(int band, const std::array<std::uint8_t, 8>& u) {
    const gf2_matrix32 factor = leading(16 * band) * block_diagonal(u); // SZ[16j] = Pascal256(j·γ)
    band_dims dims;
    for (int k = 0; k < 16; ++k) dims[static_cast<std::size_t>(k)] = leading(k) * factor;
    return dims;
}

/// How many pairs have each t at m = 8, compared from the worst t down.
struct score {
    std::array<int, judged_m + 1> pairs_at{};
    friend bool operator<(const score& a, const score& b) {
        for (int t = judged_m; t >= 0; --t)
            if (a.pairs_at[static_cast<std::size_t>(t)] != b.pairs_at[static_cast<std::size_t>(t)])
                return a.pairs_at[static_cast<std::size_t>(t)] < b.pairs_at[static_cast<std::size_t>(t)];
        return false;
    }
};

/// Above every histogram: a bound that never stops a count.
score unbounded() {
    score s;
    s.pairs_at[judged_m] = 1 << 30;
    return s;
}

/// The histogram of `candidate` against the bands chosen before. Counts only grow, so once the
/// partial histogram is above `bound` the candidate cannot win and the count stops.
score against(const band_dims& candidate, const std::vector<band_dims>& chosen, const score& bound) {
    score s;
    for (const band_dims& other : chosen)
        for (const gf2_matrix32& a : candidate)
            for (const gf2_matrix32& b : other) {
                ++s.pairs_at[static_cast<std::size_t>(nile::gf2_pair_t_value(b, a, judged_m))];
                if (bound < s) return s;
            }
    return s;
}

/// The first dimension that has a pair at t = 7 (m = 8) with a dimension below it.
int first_worst_dimension(const std::vector<band_dims>& all) {
    for (int d = 0; d < 16 * static_cast<int>(all.size()); ++d)
        for (int e = 0; e < d; ++e)
            if (nile::gf2_pair_t_value(all[static_cast<std::size_t>(e / 16)][static_cast<std::size_t>(e % 16)],
                                       all[static_cast<std::size_t>(d / 16)][static_cast<std::size_t>(d % 16)],
                                       judged_m) == judged_m - 1)
                return d;
    return -1;
}

/// The worst t of pairs in different bands and how many pairs have it, for m = 1 .. reported_m.
struct worst_at {
    std::array<int, reported_m + 1> t{}, pairs{};
};

worst_at cross_band_worst(const std::vector<band_dims>& all) {
    worst_at w;
    for (std::size_t i = 0; i < all.size(); ++i)
        for (std::size_t j = i + 1; j < all.size(); ++j)
            for (const gf2_matrix32& a : all[i])
                for (const gf2_matrix32& b : all[j])
                    for (std::size_t m = 1; m <= reported_m; ++m) {
                        const int t = nile::gf2_pair_t_value(a, b, static_cast<int>(m));
                        if (t > w.t[m]) w.pairs[m] = 0;
                        w.t[m] = std::max(w.t[m], t);
                        w.pairs[m] += t == w.t[m] ? 1 : 0;
                    }
    return w;
}

} // namespace

int main(int argc, char** argv) {
    const std::uint64_t candidates = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 2000;
    const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;

    // The identity block reproduces today's matrices: a check of the model above.
    std::vector<band_dims> today;
    for (int j = 0; j < bands; ++j) {
        today.push_back(band_with(j, identity_block()));
        for (int k = 0; k < 16; ++k)
            if (!(today.back()[static_cast<std::size_t>(k)] == leading(16 * j + k))) {
                std::printf("model mismatch at dimension %d\n", 16 * j + k);
                return 1;
            }
    }

    std::vector<band_dims> found{today[0]};
    score total_today, total_found;
    std::printf("band  U_j (columns 0..7, bit r = row r)  pairs at t = 8, 7, ..., 0 with bands before\n");
    for (int j = 1; j < bands; ++j) {
        const std::vector<band_dims> before_j(today.begin(), today.begin() + j);
        const score today_j = against(today[static_cast<std::size_t>(j)], before_j, unbounded());
        std::array<std::uint8_t, 8> best_u = identity_block();
        score best = against(today[static_cast<std::size_t>(j)], found, unbounded());
        for (std::uint64_t c = 0; c < candidates; ++c) {
            const auto u = hashed_block(seed, j, c);
            const score s = against(band_with(j, u), found, best);
            if (s < best) {
                best = s;
                best_u = u;
            }
        }
        found.push_back(band_with(j, best_u));
        std::printf("%4d ", j);
        for (const std::uint8_t b : best_u) std::printf(" %02x", b);
        std::printf("   ");
        for (int t = judged_m; t >= 0; --t) {
            std::printf(" %d", best.pairs_at[static_cast<std::size_t>(t)]);
            total_found.pairs_at[static_cast<std::size_t>(t)] += best.pairs_at[static_cast<std::size_t>(t)];
            total_today.pairs_at[static_cast<std::size_t>(t)] += today_j.pairs_at[static_cast<std::size_t>(t)];
        }
        std::printf("\n");
    }
    std::printf("\npairs in different bands at t = 8, 7, ..., 0 (m = 8)\ntoday  ");
    for (int t = judged_m; t >= 0; --t) std::printf(" %d", total_today.pairs_at[static_cast<std::size_t>(t)]);
    std::printf("\nfound  ");
    for (int t = judged_m; t >= 0; --t) std::printf(" %d", total_found.pairs_at[static_cast<std::size_t>(t)]);
    std::printf("\nfirst dimension with a pair at t = 7 below it: today %d, found %d\n", first_worst_dimension(today),
                first_worst_dimension(found));

    const worst_at before = cross_band_worst(today), after = cross_band_worst(found);
    std::printf("\nworst t over pairs in different bands (dimensions 0..255), and how many pairs have it\nm     ");
    for (std::size_t m = 1; m <= reported_m; ++m) std::printf(" %11zu", m);
    for (const auto& [name, w] : {std::pair{"today", &before}, std::pair{"found", &after}}) {
        std::printf("\n%s ", name);
        for (std::size_t m = 1; m <= reported_m; ++m) std::printf(" %3d (%5d)", w->t[m], w->pairs[m]);
    }
    std::printf("\n");
    return 0;
}
