// Which slice of its element's domain a sample the sampler returns lies in, read back from the
// float alone (DESIGN §4–§5, paper §3.3): binary intervals, base-4 squares, Basu–Owen
// sub-triangles and the concentric map's disc slices. And the counting rules the property tests
// share: P1/P2's "each slice of the level once" (with DESIGN §5's odd-level rule), P3's "every
// combination of two elements' slices equally often", and (t, m, 3)-nets for P6.
#pragma once

#include "nile/element/value.hpp"
#include "nile/sampler/dynamic_elements.hpp"

#include "support/sampler_samples.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace nile::test {

/// An element's domain, which decides how a value names its slice.
enum class domain : std::uint8_t { interval, square, triangle, disc };

/// Binary digits per slice digit: slices of 1D elements halve, those of 2D elements quarter.
constexpr int digit_bits(domain d) noexcept {
    return d == domain::interval ? 1 : 2;
}

/// The first `bits` binary digits of a value in [0, 1). Exact for bits <= 24: the float is the
/// fixed-point value truncated to 24 bits (DESIGN §5), so it lies in the same dyadic cell.
inline std::uint64_t cell_of(float v, int bits) {
    return static_cast<std::uint64_t>(std::ldexp(static_cast<double>(v), bits));
}

/// The slices a value may lie in: one, except for disc points whose inverse lands within its
/// error of a slice border (then every neighbour it might belong to; see disc_square_point).
struct slice_candidates {
    std::array<std::uint64_t, 16> slice{};
    std::size_t count = 0;
    void add(std::uint64_t s) { slice[count++] = s; }
};

/// The Basu–Owen sub-triangle of `level` (<= 22) digits holding barycentrics b (paper §4.5, notes
/// §5.3), as a base-4 digit string (a corner child or the inverted middle one per level). The
/// triangle element's points lie strictly inside their sub-triangle at every level down to 22 and
/// on the 2^-24 lattice, so the comparisons below never meet an edge and double is exact enough.
inline std::uint64_t triangle_slice(value2 b, int level) {
    const double u0 = std::ldexp(static_cast<double>(b.x), 24), u1 = std::ldexp(static_cast<double>(b.y), 24);
    double p0 = 0, p1 = 0, side = 0x1p24; // corner P and signed side: vertices P + side·e0, P + side·e1, P
    std::uint64_t path = 0;
    for (int l = 0; l < level; ++l) {
        const double u = (u0 - p0) / side, v = (u1 - p1) / side;
        const double half = side / 2;
        std::uint64_t child = 0; // 0 middle, 1 the e0 corner, 2 the e1 corner, 3 the P corner
        if (u > 0.5) {
            child = 1;
            p0 += half;
        } else if (v > 0.5) {
            child = 2;
            p1 += half;
        } else if (u + v < 0.5) {
            child = 3;
        } else {
            p0 += half;
            p1 += half;
        }
        side = child == 0 ? -half : half;
        path = path << 2 | child;
    }
    return path;
}

/// The square point a disc point came from: the inverse of the concentric map (Shirley–Chiu), in
/// double. The element computes the forward map in integers within 2^-28 and rounds each
/// coordinate to 24 significant bits, so the inverse is within 2^-24.3 of the square point
/// (measured over 4·10^6 start samples); border_margin leaves a factor of four on that.
inline std::array<double, 2> disc_square_point(value2 p) {
    const double x = p.x, y = p.y;
    const double r = std::hypot(x, y);
    if (r == 0) return {0.5, 0.5};
    const bool x_major = std::fabs(x) >= std::fabs(y);
    const double minor = r * std::atan2(std::fmin(std::fabs(x), std::fabs(y)), std::fmax(std::fabs(x), std::fabs(y))) /
                         (std::numbers::pi / 4);
    const double a = std::copysign(x_major ? r : minor, x), b = std::copysign(x_major ? minor : r, y);
    return {(a + 1) / 2, (b + 1) / 2};
}
inline constexpr double disc_border_margin = 0x1p-22;

/// The slices of `level` slice digits that value v of a `d` element may lie in.
inline slice_candidates slices_of(domain d, const any_value& v, int level) {
    slice_candidates out;
    switch (d) {
    case domain::interval: out.add(cell_of(std::get<value1>(v).x, level)); break;
    case domain::square: {
        const value2 p = std::get<value2>(v);
        out.add(cell_of(p.x, level) << level | cell_of(p.y, level));
        break;
    }
    case domain::triangle: out.add(triangle_slice(std::get<value2>(v), level)); break;
    case domain::disc: {
        const auto q = disc_square_point(std::get<value2>(v));
        const double cells = std::ldexp(1.0, level), margin = disc_border_margin * cells;
        std::array<std::array<std::uint64_t, 3>, 2> axis{};
        std::array<std::size_t, 2> n{};
        for (std::size_t a = 0; a < 2; ++a) {
            const double t = std::fmin(std::fmax(q[a] * cells, 0.0), cells - 0.5);
            const auto c = static_cast<std::uint64_t>(t);
            axis[a][n[a]++] = c;
            if (t - static_cast<double>(c) < margin && c > 0) axis[a][n[a]++] = c - 1;
            if (static_cast<double>(c) + 1 - t < margin && static_cast<double>(c) + 1 < cells) axis[a][n[a]++] = c + 1;
        }
        for (std::size_t i = 0; i < n[0]; ++i)
            for (std::size_t j = 0; j < n[1]; ++j) out.add(axis[0][i] << level | axis[1][j]);
        break;
    }
    }
    return out;
}

/// The slices of a set of samples: most have one, a few (disc points on a border) several
/// candidates.
struct slice_set {
    std::vector<std::uint32_t> certain;
    std::vector<slice_candidates> uncertain;
    std::size_t size() const noexcept { return certain.size() + uncertain.size(); }
};

/// "" when every sample can take one of its candidate slices so that each of the `slice_count`
/// slices holds exactly `per_slice` samples (at most `per_slice` when `exact` is false); otherwise
/// what fails. Samples with one slice are counted; those on a border are then placed by augmenting
/// paths (a bipartite b-matching), so a border never decides the verdict.
inline std::string assignment_failure(const slice_set& samples, std::uint64_t slice_count, std::uint64_t per_slice,
                                      bool exact) {
    if (exact && samples.size() != slice_count * per_slice)
        return std::to_string(samples.size()) + " samples for " + std::to_string(slice_count) + " slices x " +
               std::to_string(per_slice);
    std::vector<std::uint32_t> load(slice_count, 0);
    for (std::uint32_t s : samples.certain)
        if (++load[s] > per_slice)
            return "slice " + std::to_string(s) + " of " + std::to_string(slice_count) + " holds more than " +
                   std::to_string(per_slice) + " samples";
    if (samples.uncertain.empty()) return "";
    std::vector<std::vector<std::size_t>> holders(slice_count);
    std::vector<char> visited;
    const auto place = [&](const auto& self, std::size_t p) -> bool {
        const slice_candidates& c = samples.uncertain[p];
        for (std::size_t i = 0; i < c.count; ++i) {
            const std::uint64_t s = c.slice[i];
            if (visited[s]) continue;
            visited[s] = 1;
            if (load[s] < per_slice) {
                ++load[s];
                holders[s].push_back(p);
                return true;
            }
            for (std::size_t& q : holders[s])
                if (self(self, q)) {
                    q = p;
                    return true;
                }
        }
        return false;
    };
    for (std::size_t p = 0; p < samples.uncertain.size(); ++p) {
        visited.assign(slice_count, 0);
        if (!place(place, p)) return "no slice is left for a sample on a slice border";
    }
    return "";
}

/// One column's slices of one level for every row: the slice id, or `uncertain` with the
/// candidates kept aside.
struct slice_column {
    static constexpr std::uint32_t uncertain = ~0u;
    std::vector<std::uint32_t> slice;
    std::map<std::size_t, slice_candidates> candidates;

    slice_candidates at(std::size_t row) const {
        if (slice[row] != uncertain) {
            slice_candidates c;
            c.add(slice[row]);
            return c;
        }
        return candidates.at(row);
    }
};

/// The slices of a sample table's columns, each (column, level) computed once while it lives: a
/// property test reads the same slices for many blocks, splits and film cells.
class slice_cache {
public:
    explicit slice_cache(const sample_table& t) : table_{t} {}

    const sample_table& table() const noexcept { return table_; }

    const slice_column& operator()(std::size_t column, domain d, int level) {
        auto [it, inserted] = columns_.try_emplace({column, level});
        if (inserted) {
            slice_column& c = it->second;
            const auto& values = table_.values[column];
            c.slice.resize(values.size());
            for (std::size_t row = 0; row < values.size(); ++row) {
                const slice_candidates s = slices_of(d, values[row], level);
                c.slice[row] = s.count == 1 ? static_cast<std::uint32_t>(s.slice[0]) : slice_column::uncertain;
                if (s.count != 1) c.candidates.emplace(row, s);
            }
        }
        return it->second;
    }

private:
    const sample_table& table_;
    std::map<std::pair<std::size_t, int>, slice_column> columns_;
};

/// The slices of `rows` in one column.
inline slice_set slices_at(const slice_column& c, std::span<const std::size_t> rows) {
    slice_set out;
    out.certain.reserve(rows.size());
    for (std::size_t r : rows)
        if (c.slice[r] != slice_column::uncertain)
            out.certain.push_back(c.slice[r]);
        else
            out.uncertain.push_back(c.candidates.at(r));
    return out;
}

/// P1/P2's rule for 2^binary_level samples (`rows`) of a `d` element in `column` (DESIGN §5): 1D,
/// each interval of the binary level once; 2D, at even level 2k each base-4 level-k slice once, at
/// odd level 2k + 1 each level-k slice twice, in different level-(k + 1) slices. "" when it holds.
inline std::string level_coverage_failure(slice_cache& cache, std::size_t column, domain d,
                                          std::span<const std::size_t> rows, int binary_level) {
    if (d == domain::interval || binary_level % 2 == 0) {
        const int level = binary_level / digit_bits(d);
        const std::string e =
            assignment_failure(slices_at(cache(column, d, level), rows), std::uint64_t{1} << binary_level, 1, true);
        return e.empty() ? e : "level " + std::to_string(level) + ": " + e;
    }
    const int k = binary_level / 2;
    if (std::string e = assignment_failure(slices_at(cache(column, d, k), rows), std::uint64_t{1} << 2 * k, 2, true);
        !e.empty())
        return "level " + std::to_string(k) + " (two each): " + e;
    if (std::string e =
            assignment_failure(slices_at(cache(column, d, k + 1), rows), std::uint64_t{1} << 2 * (k + 1), 1, false);
        !e.empty())
        return "level " + std::to_string(k + 1) + " (at most one each): " + e;
    return "";
}

/// P3: over `rows`, A's slices of `level_a` digits and B's of `level_b` (each in its own slice
/// digits) meet in every combination equally often. "" when they do.
inline std::string combination_failure(slice_cache& cache, std::size_t column_a, domain da, int level_a,
                                       std::size_t column_b, domain db, int level_b,
                                       std::span<const std::size_t> rows) {
    const int bits_b = level_b * digit_bits(db);
    const std::uint64_t combinations = std::uint64_t{1} << (level_a * digit_bits(da) + bits_b);
    if (rows.size() % combinations != 0)
        return std::to_string(rows.size()) + " samples cannot fill " + std::to_string(combinations) +
               " combinations evenly";
    const slice_column &a = cache(column_a, da, level_a), &b = cache(column_b, db, level_b);
    slice_set joint;
    joint.certain.reserve(rows.size());
    for (std::size_t r : rows) {
        if (a.slice[r] != slice_column::uncertain && b.slice[r] != slice_column::uncertain) {
            joint.certain.push_back(a.slice[r] << bits_b | b.slice[r]);
            continue;
        }
        const slice_candidates sa = a.at(r), sb = b.at(r);
        slice_candidates& j = joint.uncertain.emplace_back();
        for (std::size_t x = 0; x < sa.count; ++x)
            for (std::size_t y = 0; y < sb.count && j.count < j.slice.size(); ++y)
                j.add(sa.slice[x] << bits_b | sb.slice[y]);
    }
    return assignment_failure(joint, combinations, rows.size() / combinations, true);
}

/// Whether 2^log2_count points of [0, 1)³ form a (t, log2_count, 3)-net in base 2: every box of
/// 2^-a × 2^-b × 2^-c with a + b + c = log2_count − t holds 2^t points (boxes up to 24 digits per
/// axis, a float's precision). "" when they do, else the first box shape that fails.
inline std::string net3_failure(std::span<const value3> points, int log2_count, int t) {
    const int digits = log2_count - t;
    if (points.size() != std::size_t{1} << log2_count) return "not 2^" + std::to_string(log2_count) + " points";
    std::vector<std::uint32_t> count;
    for (int a = 0; a <= digits && a <= 24; ++a)
        for (int b = 0; a + b <= digits && b <= 24; ++b) {
            const int c = digits - a - b;
            if (c > 24) continue;
            count.assign(std::size_t{1} << digits, 0);
            for (const value3& p : points) {
                const std::uint64_t box = (cell_of(p.x, a) << (b + c)) | (cell_of(p.y, b) << c) | cell_of(p.z, c);
                if (++count[box] > (1u << t))
                    return "box 2^-" + std::to_string(a) + " x 2^-" + std::to_string(b) + " x 2^-" + std::to_string(c) +
                           " holds more than " + std::to_string(1u << t) + " points";
            }
        }
    return "";
}

} // namespace nile::test
