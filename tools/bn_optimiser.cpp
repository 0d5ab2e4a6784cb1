// Builds the tile set of the bn element (DESIGN §4; paper §2.2–2.3 and §4.4, notes/elements.md §2)
// and writes it as a constexpr header.
//
// Tiles: the 1D tiles are the Thue–Morse windows of length L, their two children the windows that
// the morphism 0 → 01, 1 → 10 makes of them; a 2D tile is a pair (x window, y window) and its four
// children the quadrants. Ranks: each tile orders its quadrants by one of the 16 half-preserving
// permutations (rank digit → quadrant, the first rank bit choosing an axis-aligned half), so every
// walk is a bijective tree map and the element keeps static order at odd levels too.
//
// What is optimised is what a bn sample set is: at spp 4^k and resolution 16, a pixel's samples
// are the cells whose rank path has all 4^k values in its first k digits and one fixed "class" in
// the next two, one per level-k cell. The energy is the toroidal Gaussian energy of every class,
// for k = 1, 2, 3, from every root tile the element may start from, per point; simulated annealing
// over the tiles' permutations lowers it. Everything is deterministic: a fixed seed, a fixed
// schedule, and energies quantised to integers.
//
// Usage: nile_bn_optimiser OUT.hpp PLOT.png [ITERATIONS]
#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {

constexpr int window_length = 5;
constexpr int root_count = 16;
constexpr int max_depth = 6; // class depth k + 2 for k up to 4 (k = 4 only reported)
constexpr int optimised_levels = 3;

int thue_morse(std::uint64_t i) {
    return std::popcount(i) & 1;
}

/// The window of length L ending at position p, first letter most significant.
unsigned window_at(std::uint64_t p) {
    unsigned w = 0;
    for (int j = 0; j < window_length; ++j)
        w = (w << 1) | static_cast<unsigned>(thue_morse(p - static_cast<std::uint64_t>(window_length - 1 - j)));
    return w;
}

/// Child b (0: the window ending at 2p, 1: at 2p + 1) of window w under the morphism.
unsigned window_child(unsigned w, int b) {
    std::uint64_t image = 0; // μ(w), 2L letters, first letter most significant
    for (int j = window_length - 1; j >= 0; --j) {
        const unsigned letter = (w >> j) & 1u;
        image = (image << 2) | (letter << 1) | (letter ^ 1u);
    }
    return static_cast<unsigned>(image >> (1 - b)) & ((1u << window_length) - 1u);
}

struct tile_set {
    std::vector<unsigned> windows;              // ascending
    std::vector<std::array<unsigned, 4>> child; // per 2D tile, per quadrant q = 2·x bit + y bit
    std::size_t size() const { return child.size(); }
};

tile_set make_tiles() {
    tile_set s;
    for (std::uint64_t p = window_length - 1; p < 4096; ++p) s.windows.push_back(window_at(p));
    std::sort(s.windows.begin(), s.windows.end());
    s.windows.erase(std::unique(s.windows.begin(), s.windows.end()), s.windows.end());
    const auto id = [&](unsigned w) {
        return static_cast<unsigned>(std::lower_bound(s.windows.begin(), s.windows.end(), w) - s.windows.begin());
    };
    const auto n = static_cast<unsigned>(s.windows.size());
    for (unsigned t = 0; t < n * n; ++t) {
        const unsigned wx = s.windows[t % n], wy = s.windows[t / n];
        std::array<unsigned, 4> c{};
        for (unsigned q = 0; q < 4; ++q)
            c[q] = id(window_child(wy, static_cast<int>(q & 1u))) * n + id(window_child(wx, static_cast<int>(q >> 1)));
        s.child.push_back(c);
    }
    return s;
}

/// The 16 half-preserving permutations, rank → quadrant, packed 2 bits per rank.
std::vector<unsigned> half_preserving_perms() {
    std::vector<unsigned> perms;
    std::array<unsigned, 4> p{0, 1, 2, 3};
    do {
        const unsigned d = p[0] ^ p[1];
        if (d == 1 || d == 2) perms.push_back(p[0] | (p[1] << 2) | (p[2] << 4) | (p[3] << 6));
    } while (std::next_permutation(p.begin(), p.end()));
    return perms;
}

struct rng { // SplitMix64
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

struct problem {
    tile_set tiles;
    std::vector<unsigned> perms;
    std::array<unsigned, root_count> roots{};
    // Gaussian weight by squared toroidal distance, in depth-d grid units, quantised.
    std::array<std::vector<std::int64_t>, max_depth + 1> weight;

    std::size_t size() const { return tiles.size(); }

    problem() : tiles{make_tiles()}, perms{half_preserving_perms()} {
        for (int r = 0; r < root_count; ++r)
            roots[static_cast<std::size_t>(r)] = static_cast<unsigned>(r * static_cast<int>(tiles.size()) / root_count);
        for (int d = 3; d <= max_depth; ++d) {
            const int n = 1 << d;
            const double sigma = 0.55 * 4.0; // a class has one point per level-k cell: 4 units wide
            for (int d2 = 0; d2 <= n * n / 2; ++d2)
                weight[static_cast<std::size_t>(d)].push_back(
                    std::llround(std::exp(-d2 / (2.0 * sigma * sigma)) * 0x1.0p20));
        }
    }

    /// Cell (x, y) at depth `depth` of every rank path of that length, path digit 1 most significant.
    void walk(const std::vector<unsigned>& choice, unsigned tile, int depth, int level, unsigned path, unsigned x,
              unsigned y, std::vector<std::array<unsigned, 2>>& cells) const {
        if (level == depth) {
            cells[path] = {x, y};
            return;
        }
        const unsigned ranks = perms[choice[tile]];
        for (unsigned r = 0; r < 4; ++r) {
            const unsigned q = (ranks >> (2 * r)) & 3u;
            walk(choice, tiles.child[tile][q], depth, level + 1, (path << 2) | r, (x << 1) | (q >> 1),
                 (y << 1) | (q & 1u), cells);
        }
    }

    /// The energy of the classes at level k (depth k + 2) from one root, summed over pairs.
    std::int64_t class_energy(const std::vector<unsigned>& choice, unsigned root, int k) const {
        const int depth = k + 2, n = 1 << depth;
        std::vector<std::array<unsigned, 2>> cells(std::size_t{1} << (2 * depth));
        walk(choice, root, depth, 0, 0, 0, 0, cells);
        const auto& w = weight[static_cast<std::size_t>(depth)];
        const auto axis = [n](unsigned a, unsigned b) {
            const int d = std::abs(static_cast<int>(a) - static_cast<int>(b));
            return std::min(d, n - d);
        };
        std::int64_t e = 0;
        const unsigned count = 1u << (2 * k);
        for (unsigned cls = 0; cls < 16; ++cls)
            for (unsigned i = 0; i < count; ++i)
                for (unsigned j = i + 1; j < count; ++j) {
                    const auto& a = cells[(i << 4) | cls];
                    const auto& b = cells[(j << 4) | cls];
                    const int dx = axis(a[0], b[0]), dy = axis(a[1], b[1]);
                    e += w[static_cast<std::size_t>(dx * dx + dy * dy)];
                }
        return e;
    }

    /// Energy per point of level k, averaged over the roots (quantised units).
    double level_energy(const std::vector<unsigned>& choice, int k) const {
        std::int64_t e = 0;
        for (unsigned root : roots) e += class_energy(choice, root, k);
        return static_cast<double>(e) / (root_count * 16.0 * static_cast<double>(1u << (2 * k)));
    }

    std::int64_t energy(const std::vector<unsigned>& choice) const {
        std::int64_t e = 0;
        for (int k = 1; k <= optimised_levels; ++k) {
            std::int64_t level = 0;
            for (unsigned root : roots) level += class_energy(choice, root, k);
            e += level << (2 * (optimised_levels - k)); // the same weight per point at every level
        }
        return e;
    }
};

/// A 1-bit greyscale PNG, written without a compression library: the image data goes into stored
/// (uncompressed) deflate blocks, which every PNG reader accepts.
void write_png(const std::vector<unsigned char>& black, int side, const std::string& path) {
    const auto crc = [](const std::string& bytes) {
        std::uint32_t c = ~0u;
        for (char byte : bytes) {
            const auto b = static_cast<unsigned char>(byte);
            c ^= b;
            for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
        }
        return ~c;
    };
    const auto be32 = [](std::uint32_t v) {
        return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                           static_cast<char>(v)};
    };
    std::string raw; // filter byte 0, then 8 pixels per byte, 1 = white
    for (int y = 0; y < side; ++y) {
        raw += '\0';
        for (int x = 0; x < side; x += 8) {
            unsigned byte = 0;
            for (int b = 0; b < 8; ++b)
                byte = (byte << 1) | (black[static_cast<std::size_t>(y * side + x + b)] ? 0u : 1u);
            raw += static_cast<char>(byte);
        }
    }
    std::string z = "\x78\x01";
    for (std::size_t at = 0; at < raw.size(); at += 65535) {
        const auto n = static_cast<std::uint16_t>(std::min<std::size_t>(65535, raw.size() - at));
        z += static_cast<char>(at + n == raw.size() ? 1 : 0);
        z += {static_cast<char>(n & 0xff), static_cast<char>(n >> 8), static_cast<char>(~n & 0xff),
              static_cast<char>((~n >> 8) & 0xff)};
        z += raw.substr(at, n);
    }
    std::uint32_t a = 1, b = 0;
    for (char byte : raw) {
        const auto c = static_cast<unsigned char>(byte);
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    z += be32((b << 16) | a);
    const auto chunk = [&](const std::string& type, const std::string& data) {
        return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc(type + data));
    };
    const std::string header =
        be32(static_cast<std::uint32_t>(side)) + be32(static_cast<std::uint32_t>(side)) + std::string{1, 0, 0, 0, 0};
    std::ofstream out(path, std::ios::binary);
    out << "\x89PNG\r\n\x1a\n" << chunk("IHDR", header) << chunk("IDAT", z) << chunk("IEND", "");
}

/// A 2 × 2 picture of class 0 from the first root: levels 3 (top) and 4, random ranks (left)
/// and optimised (right), each point a small disc.
void write_plot(const problem& pb, const std::vector<unsigned>& before, const std::vector<unsigned>& after,
                const std::string& path) {
    constexpr int panel = 256, side = 2 * panel;
    std::vector<unsigned char> black(side * side, 0);
    const auto draw = [&](const std::vector<unsigned>& choice, int k, int px, int py) {
        const int depth = k + 2;
        std::vector<std::array<unsigned, 2>> cells(std::size_t{1} << (2 * depth));
        pb.walk(choice, pb.roots[0], depth, 0, 0, 0, 0, cells);
        for (int i = 0; i < panel; ++i) {
            black[static_cast<std::size_t>(py * side + px + i)] = 1;
            black[static_cast<std::size_t>((py + i) * side + px)] = 1;
        }
        for (unsigned i = 0; i < (1u << (2 * k)); ++i) {
            const auto& c = cells[i << 4];
            const double cx = (c[0] + 0.5) * panel / (1 << depth), cy = (c[1] + 0.5) * panel / (1 << depth);
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx)
                    if (dx * dx + dy * dy <= 8) {
                        const int x = px + static_cast<int>(cx) + dx, y = py + panel - 1 - static_cast<int>(cy) + dy;
                        if (x >= px && x < px + panel && y >= py && y < py + panel)
                            black[static_cast<std::size_t>(y * side + x)] = 1;
                    }
        }
    };
    draw(before, 3, 0, 0);
    draw(after, 3, panel, 0);
    draw(before, 4, 0, panel);
    draw(after, 4, panel, panel);
    write_png(black, side, path);
}

void write_header(const problem& pb, const std::vector<unsigned>& choice, const std::string& path, long iterations,
                  const std::string& summary) {
    std::ofstream out(path);
    const std::size_t n = pb.tiles.windows.size();
    out << "// The bn element's tile set (bn.hpp): written by tools/bn_optimiser.cpp, do not edit.\n"
           "// Regenerate (docs/BN_TILES.md):\n"
           "//   cmake --build build --target nile_bn_optimiser\n"
           "//   build/tools/nile_bn_optimiser include/nile/element/data/bn_tiles.hpp docs/bn_tiles.png "
        << iterations << "\n"
        << "// " << summary << "\n"
        << "#pragma once\n\n#include <array>\n#include <cstdint>\n\nnamespace nile::element::data {\n\n"
           "/// The length of the Thue–Morse windows that name the 1D tiles.\n"
           "inline constexpr int bn_window_length = "
        << window_length << ";\n\n"
        << "/// The 1D tiles: Thue–Morse windows, first letter most significant, ascending.\n"
           "inline constexpr std::array<std::uint8_t, "
        << n << "> bn_windows = {";
    for (std::size_t i = 0; i < n; ++i) out << (i ? ", " : "") << pb.tiles.windows[i];
    out << "};\n\n"
           "/// 2D tile t = (x window t % "
        << n << ", y window t / " << n
        << "). Bits 2r, 2r + 1: the quadrant (2·x bit + y bit) of\n"
           "/// rank r; bits 8 + 8q .. 15 + 8q: the tile in quadrant q.\n"
           "inline constexpr std::array<std::uint64_t, "
        << pb.size() << "> bn_tiles = {\n";
    for (std::size_t t = 0; t < pb.size(); ++t) {
        std::uint64_t word = pb.perms[choice[t]];
        for (unsigned q = 0; q < 4; ++q) word |= std::uint64_t{pb.tiles.child[t][q]} << (8 + 8 * q);
        char text[32];
        std::snprintf(text, sizeof text, "0x%010llxu,", static_cast<unsigned long long>(word));
        out << (t % 6 == 0 ? "    " : " ") << text << (t % 6 == 5 || t + 1 == pb.size() ? "\n" : "");
    }
    out << "};\n\n/// The tiles a walk may start from (picked by the seed): the ones the energy was measured from.\n"
           "inline constexpr std::array<std::uint8_t, "
        << root_count << "> bn_roots = {";
    for (int r = 0; r < root_count; ++r) out << (r ? ", " : "") << pb.roots[static_cast<std::size_t>(r)];
    out << "};\n\n} // namespace nile::element::data\n";
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: nile_bn_optimiser OUT.hpp PLOT.png [ITERATIONS]\n");
        return 2;
    }
    const long iterations = argc > 3 ? std::stol(argv[3]) : 20000;
    const auto start_time = std::chrono::steady_clock::now();
    const problem pb;
    rng random{0x6e696c65626eull};
    std::vector<unsigned> choice(pb.size());
    for (auto& c : choice) c = static_cast<unsigned>(random.next() % pb.perms.size());
    const std::vector<unsigned> initial = choice;

    std::int64_t e = pb.energy(choice);
    const std::int64_t initial_energy = e;
    // Start hot enough to accept a typical uphill move half the time; cool a thousandfold.
    double typical = 0;
    for (int i = 0; i < 64; ++i) {
        auto trial = choice;
        trial[random.next() % pb.size()] = static_cast<unsigned>(random.next() % pb.perms.size());
        typical += static_cast<double>(std::llabs(pb.energy(trial) - e)) / 64;
    }
    const double t0 = typical / std::log(2.0), t1 = t0 / 1000;
    std::int64_t best = e;
    std::vector<unsigned> best_choice = choice;
    for (long i = 0; i < iterations; ++i) {
        const double temperature = t0 * std::pow(t1 / t0, static_cast<double>(i) / static_cast<double>(iterations));
        const std::size_t t = random.next() % pb.size();
        const unsigned old = choice[t];
        choice[t] = static_cast<unsigned>(random.next() % pb.perms.size());
        const std::int64_t trial = pb.energy(choice);
        const double u = random.unit();
        if (trial <= e || u < std::exp(static_cast<double>(e - trial) / temperature)) {
            e = trial;
            if (e < best) {
                best = e;
                best_choice = choice;
            }
        } else {
            choice[t] = old;
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

    std::string summary = "Energy per point (Gaussian, sigma 0.55 cell), random ranks -> optimised:";
    for (int k = 1; k <= max_depth - 2; ++k) {
        char text[96];
        std::snprintf(text, sizeof text, " k=%d %.4f -> %.4f%s", k, pb.level_energy(initial, k) * 0x1.0p-20,
                      pb.level_energy(best_choice, k) * 0x1.0p-20, k > optimised_levels ? " (not optimised)" : "");
        summary += text;
    }
    std::printf("tiles %zu, iterations %ld, total energy %lld -> %lld, %.1f s\n%s\n", pb.size(), iterations,
                static_cast<long long>(initial_energy), static_cast<long long>(best), seconds, summary.c_str());
    write_header(pb, best_choice, argv[1], iterations, summary);
    write_plot(pb, initial, best_choice, argv[2]);
    return 0;
}
