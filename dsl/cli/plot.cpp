// nile plot: pictures of a sampler's points, as in the NILE paper's Fig. 1 and Fig. 3. Per pixel of
// a small image, each subspace's samples in its domain over the grid of the pixel's elementary
// intervals (plot_geometry.hpp), coloured by the interval they fall in, empty intervals shaded;
// or, with --pairs A,B, the matrix of A's intervals against B's over the whole block, each
// combination that no sample takes marked. SVG written directly (svg.hpp); PNG converted from it
// by rsvg-convert.
#include "commands.hpp"
#include "external_program.hpp"
#include "output.hpp"
#include "plot_geometry.hpp"
#include "sampling.hpp"
#include "svg.hpp"

#include "nile/baseline/by_name.hpp"
#include "nile/core/bits.hpp"
#include "nile/core/fixed_point.hpp"

#include <stdlib.h> // mkdtemp

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace nile::cli {

namespace {

namespace fs = std::filesystem;
using plot::cell_grid;
using plot::domain;

/// The most marks a picture draws, points or --pairs squares: such a picture opens in a second,
/// and stays well below librsvg's limit of a million XML elements.
constexpr std::uint64_t max_marks = std::uint64_t{1} << 18;

void check_marks(std::uint64_t marks, const std::string& what) {
    if (marks > max_marks)
        throw usage_error("the picture would draw " + std::to_string(marks) + " " + what + ", more than " +
                          std::to_string(max_marks) + ": choose a smaller --region or --spp, or fewer subspaces");
}

/// One subspace to draw: its values at (pixel, sample), 1 to 3 of them.
struct source {
    std::string label, kind; // kind: the element's catalogue name (its domain), or what the values are
    std::size_t arity;       // 1D ones are drawn as strips, 3D ones as three squares
    std::function<std::array<float, 3>(std::uint32_t x, std::uint32_t y, std::uint64_t s)> values;
};

/// One panel: points of the region's pixels (scanline order, spp each) in one 1D or 2D domain.
struct view {
    std::string label, title;
    cell_grid grid;
    std::vector<svg::point> points;
};

struct options : sampling_options {
    std::string out;
    std::vector<std::string> subspaces;
    std::optional<std::string> pairs;
    bool film_only = false;

    options() {
        width = height = 4; // the paper's figures' image
        spp = 16;           // for baselines
    }
};

/// The picture's format from its name; a bad command line for anything else.
bool wants_png(const std::string& out) {
    const std::string extension = fs::path{out}.extension().string();
    if (extension == ".png") return true;
    if (extension == ".svg") return false;
    throw usage_error("--out " + out + ": the picture's name must end in .svg or .png");
}

/// The views of one subspace over the region: a 3D one gives its three 2D projections.
std::vector<view> views_of(const source& src, const region& r, std::uint64_t spp) {
    const auto level = static_cast<unsigned>(log2_floor(spp));
    static constexpr std::array<std::array<std::size_t, 2>, 3> projections{{{0, 1}, {0, 2}, {1, 2}}};
    static constexpr std::array<const char*, 3> projection_names{" (x, y)", " (x, z)", " (y, z)"};
    const std::size_t count = src.arity == 3 ? 3 : 1;
    std::vector<view> views(count);
    for (std::size_t v = 0; v < count; ++v) {
        const domain shape = src.arity == 3 ? domain::square : plot::domain_of(src.kind, src.arity);
        views[v].label = src.label + (src.arity == 3 ? projection_names[v] : "");
        views[v].title = views[v].label + ": " + src.kind;
        views[v].grid = plot::grid_of(shape, level);
        views[v].points.reserve(r.pixels() * spp);
    }
    for (std::uint32_t y = r.y0; y < r.y1; ++y)
        for (std::uint32_t x = r.x0; x < r.x1; ++x)
            for (std::uint64_t s = 0; s < spp; ++s) {
                const std::array<float, 3> value = src.values(x, y, s);
                for (std::size_t v = 0; v < count; ++v) {
                    const auto [i, j] = src.arity == 3 ? projections[v] : std::array<std::size_t, 2>{0, 1};
                    // A strip's points sit on its middle line.
                    views[v].points.push_back({value[i], src.arity == 1 ? 0.5 : value[j]});
                }
            }
    return views;
}

/// Every subspace of the spec in binding order, arrays element by element.
std::vector<source> spec_sources(const dynamic_sampler& sampler) {
    const sampler_plan& plan = sampler.plan();
    const auto first = sampler.pixel(0, 0).sample(0);
    std::vector<source> all;
    for (const subspace_entry& entry : list_subspaces(plan)) {
        const std::size_t arity = first.get(entry).index() + 1;
        const std::string kind{plan.nodes[plan.bindings[entry.binding].root].kind.view()};
        all.push_back({entry.label, kind, arity, [&sampler, entry](std::uint32_t x, std::uint32_t y, std::uint64_t s) {
                           std::array<float, 3> out{};
                           std::visit([&](const auto& v) { std::copy_n(&v.x, sizeof v / sizeof(float), out.begin()); },
                                      sampler.pixel(x, y).sample(s).get(entry));
                           return out;
                       }});
    }
    return all;
}

/// The sources whose label is one of `names`, or which are elements of an array so named; all of
/// them when no name is given. A name that picks none is a bad command line naming the choices.
std::vector<source> chosen(const std::vector<source>& all, const std::vector<std::string>& names,
                           const std::string& option) {
    if (names.empty()) return all;
    std::vector<source> out;
    for (const std::string& name : names) {
        const auto before = out.size();
        for (const source& src : all)
            if (src.label == name || src.label.starts_with(name + "[")) out.push_back(src);
        if (out.size() == before) {
            std::vector<std::string> labels;
            for (const source& src : all) labels.push_back(src.label);
            throw usage_error(option + ": no subspace '" + name + "' (choices: " + subspace_choices(labels) + ")");
        }
    }
    return out;
}

/// A baseline's dimensions as the subspaces it would serve a renderer: pairs d0_d1, d2_d3, ...,
/// and an odd last one alone.
std::vector<source> baseline_sources(const any_baseline& sampler, const std::string& name, std::uint64_t dims) {
    const std::string kind = "baseline " + name;
    std::vector<source> out;
    for (std::uint64_t d = 0; d < dims; d += 2) {
        const bool pair = d + 1 < dims;
        std::string label = "d" + std::to_string(d) + (pair ? "_d" + std::to_string(d + 1) : "");
        out.push_back(
            {label, kind, pair ? 2u : 1u, [&sampler, d, pair](std::uint32_t x, std::uint32_t y, std::uint64_t s) {
                 return std::visit(
                     [&](const auto& b) {
                         return std::array<float, 3>{
                             to_unit_float(b.value(x, y, s, static_cast<int>(d))),
                             pair ? to_unit_float(b.value(x, y, s, static_cast<int>(d + 1))) : 0.0f, 0.0f};
                     },
                     sampler);
             }});
    }
    return out;
}

/// The film positions, drawn like a square subspace.
template <class Film>
source film_source(Film film) {
    return {"film", "position in the pixel", 2, [film](std::uint32_t x, std::uint32_t y, std::uint64_t s) {
                const value2 v = film(x, y, s);
                return std::array<float, 3>{v.x, v.y, 0.0f};
            }};
}

// Layout, in SVG units.
constexpr double tile = 72, strip_height = 14, tile_gap = 10, panel_gap = 28, title_height = 20, margin = 16;
constexpr double picture_width = 1400; // panels wrap onto a new row past it

/// Text's width at `size` units, about: the picture must be wide enough for its captions.
double text_width(const std::string& text, double size) {
    return 0.55 * size * static_cast<double>(text.size());
}

/// Where a panel's tiles go: a domain's box mapped onto a tile, y up.
svg::point on_tile(const plot::box& b, svg::point v, double width, double height, svg::point at) {
    return {at.x + (v.x - b.x0) / (b.x1 - b.x0) * width, at.y + height - (v.y - b.y0) / (b.y1 - b.y0) * height};
}

std::vector<svg::point> on_tile(const plot::box& b, const std::vector<svg::point>& outline, double width, double height,
                                svg::point at) {
    std::vector<svg::point> out;
    for (const svg::point& p : outline) out.push_back(on_tile(b, p, width, height, at));
    return out;
}

/// A cell's colour: its index bit-reversed picks the hue, so that neighbouring cells, which the
/// index numbers in turn, get hues far apart.
svg::colour cell_colour(std::size_t cell, std::size_t cells) {
    const auto reversed =
        cells < 2 ? 0.0 : static_cast<double>(reverse_bits(std::uint64_t{cell}) >> (64 - log2_floor(cells)));
    return svg::hue(reversed / static_cast<double>(cells));
}

double tile_height(const view& v) {
    return v.grid.shape == domain::strip ? strip_height : tile;
}

/// A panel's size: its title over the region's tiles.
svg::point panel_size(const view& v, const region& r) {
    const std::uint32_t columns = r.x1 - r.x0, rows = r.y1 - r.y0;
    return {columns * (tile + tile_gap) - tile_gap, title_height + rows * (tile_height(v) + tile_gap) - tile_gap};
}

/// Draws one view's tiles at `at`, the panel's top left corner; `symbol` names its grid.
void draw_view(svg::document& doc, const view& v, const region& r, std::uint64_t spp, svg::point at,
               const std::string& symbol) {
    const cell_grid& grid = v.grid;
    const plot::box b = plot::bounds_of(grid.shape);
    const double height = tile_height(v);
    const std::size_t cells = grid.count();
    const double radius = std::clamp(tile / (3 * std::sqrt(static_cast<double>(cells))), 0.8, 3.5);

    // The cells' outlines once per panel, reused by every tile.
    doc.open_symbol(symbol);
    for (std::size_t c = 0; c < cells; ++c)
        doc.polygon(on_tile(b, plot::cell_outline(grid, c), tile, height, {0, 0}),
                    R"(fill="none" stroke="#b0b0b0" stroke-width="0.5")");
    doc.close_symbol();

    std::size_t empty_cells = 0;
    const std::uint32_t columns = r.x1 - r.x0;
    doc.open_group("class=\"panel\"");
    for (std::uint64_t p = 0; p < r.pixels(); ++p) {
        const svg::point corner{at.x + static_cast<double>(p % columns) * (tile + tile_gap),
                                at.y + title_height + static_cast<double>(p / columns) * (height + tile_gap)};
        const auto first = v.points.begin() + static_cast<std::ptrdiff_t>(p * spp),
                   last = first + static_cast<std::ptrdiff_t>(spp);
        std::vector<unsigned> hits(cells, 0);
        for (auto it = first; it != last; ++it) ++hits[plot::cell_of(grid, *it)];
        for (std::size_t c = 0; c < cells; ++c)
            if (hits[c] == 0) {
                ++empty_cells;
                doc.polygon(on_tile(b, plot::cell_outline(grid, c), tile, height, corner), R"(fill="#f2c4c4")",
                            "empty");
            }
        doc.use(symbol, corner);
        for (auto it = first; it != last; ++it) {
            doc.circle(on_tile(b, *it, tile, height, corner), radius, cell_colour(plot::cell_of(grid, *it), cells),
                       "point");
        }
    }
    doc.close_group();
    const std::string summary =
        empty_cells == 0 ? "each pixel fills its " + std::to_string(cells) + " cells"
                         : std::to_string(empty_cells) + " empty cells of " + std::to_string(cells * r.pixels());
    doc.text({at.x, at.y + 13}, v.title + " (" + summary + ")", R"(font-size="12")");
}

/// The picture of all views: panels left to right, wrapping into rows.
std::string views_picture(const std::vector<view>& views, const region& r, std::uint64_t spp,
                          const std::string& heading) {
    std::vector<svg::point> places;
    double x = margin, y = margin + title_height, row_height = 0, width = 0;
    for (const view& v : views) {
        const svg::point size = panel_size(v, r);
        if (x > margin && x + size.x > picture_width) {
            x = margin;
            y += row_height + panel_gap;
            row_height = 0;
        }
        places.push_back({x, y});
        width = std::max(width, x + size.x);
        row_height = std::max(row_height, size.y);
        x += size.x + panel_gap;
    }
    svg::document doc{std::max(width, text_width(heading, 14)) + margin, y + row_height + margin};
    doc.text({margin, margin + 4}, heading, R"(font-size="14" font-weight="bold")");
    for (std::size_t k = 0; k < views.size(); ++k)
        draw_view(doc, views[k], r, spp, places[k], "grid" + std::to_string(k));
    return doc.finish();
}

/// The matrix of A's cells against B's over the region: a square per combination, filled by how
/// many samples take it, red where none does. Cells are numbered as cell_of does, row by row.
std::string pairs_picture(const view& a, const view& b, const std::string& heading) {
    const std::size_t na = a.grid.count(), nb = b.grid.count();
    const double cell = std::clamp(640.0 / static_cast<double>(std::max(na, nb)), 2.0, 24.0);
    std::vector<unsigned> hits(na * nb, 0);
    for (std::size_t k = 0; k < a.points.size(); ++k)
        ++hits[plot::cell_of(b.grid, b.points[k]) * na + plot::cell_of(a.grid, a.points[k])];
    const auto taken =
        static_cast<std::size_t>(std::count_if(hits.begin(), hits.end(), [](unsigned h) { return h > 0; }));

    const std::string counts = std::to_string(taken) + " of " + std::to_string(na * nb) +
                               " combinations taken: " + a.label + "'s cell across (" + std::to_string(na) + "), " +
                               b.label + "'s up (" + std::to_string(nb) + ")";
    const std::string legend = "light blue: one sample, dark blue: more, red: none";
    const double top = margin + 3 * title_height;
    const double width = std::max({static_cast<double>(na) * cell, text_width(heading, 14), text_width(counts, 12)});
    svg::document doc{width + 2 * margin, top + static_cast<double>(nb) * cell + margin};
    doc.text({margin, margin + 4}, heading, R"(font-size="14" font-weight="bold")");
    doc.text({margin, margin + 4 + title_height}, counts, R"(font-size="12")");
    doc.text({margin, margin + 4 + 2 * title_height}, legend, R"(font-size="12")");
    doc.open_group("class=\"pairs\"");
    for (std::size_t j = 0; j < nb; ++j)
        for (std::size_t i = 0; i < na; ++i) {
            const unsigned h = hits[j * na + i];
            const svg::point at{margin + static_cast<double>(i) * cell, top + static_cast<double>(nb - 1 - j) * cell};
            static constexpr std::array<const char*, 3> fills{R"(fill="#e34a33")", R"(fill="#9ecae1")",
                                                              R"(fill="#2171b5")"};
            doc.rect(at, cell, cell, std::string{fills[std::min(h, 2u)]} + R"( stroke="white" stroke-width="0.5")",
                     h == 0 ? "empty" : "taken");
        }
    doc.close_group();
    return doc.finish();
}

/// A folder of its own for the PNG's intermediate files, removed with everything in it.
class scratch_folder {
public:
    scratch_folder() {
        std::string pattern = (fs::temp_directory_path() / "nile-plot-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr)
            throw std::runtime_error("cannot create a temporary folder for the PNG");
        path_ = pattern;
    }
    scratch_folder(const scratch_folder&) = delete;
    scratch_folder& operator=(const scratch_folder&) = delete;
    ~scratch_folder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    const fs::path& path() const noexcept { return path_; }

private:
    fs::path path_;
};

std::string contents(const fs::path& file) {
    std::ifstream in{file, std::ios::binary};
    return {std::istreambuf_iterator<char>{in}, std::istreambuf_iterator<char>{}};
}

/// The PNG of an SVG picture, by rsvg-convert (`converter`).
std::string png_of(const fs::path& converter, const std::string& svg_text) {
    const scratch_folder scratch;
    const fs::path svg_file = scratch.path() / "picture.svg", png_file = scratch.path() / "picture.png",
                   log = scratch.path() / "log";
    write_file(svg_file.string(), svg_text);
    if (!run_program(converter, {"--format", "png", "--output", png_file.string(), svg_file.string()}, log))
        throw std::runtime_error("rsvg-convert could not make the PNG: " + contents(log));
    return contents(png_file);
}

std::optional<fs::path> png_converter(bool png) {
    if (!png) return std::nullopt;
    std::optional<fs::path> converter = find_on_path("rsvg-convert");
    if (!converter)
        throw std::runtime_error("a .png picture needs rsvg-convert (Debian package librsvg2-bin), which is not on "
                                 "PATH; install it or write a .svg");
    return converter;
}

int run_plot(const options& opt) {
    if (!opt.file_given->count() && !opt.baseline_given->count())
        throw usage_error("give a spec FILE or --baseline NAME --dims D");
    // The command line first, so that a bad value is reported whatever the file holds.
    const std::optional<fs::path> converter = png_converter(wants_png(opt.out));
    const image img{opt.width, opt.height};
    const region r = parse_region(opt.region, img);
    if (opt.spp_given->count()) (void)checked_spp(opt.spp);

    std::optional<dynamic_spec> spec;
    std::optional<dynamic_sampler> spec_samples;
    std::optional<any_baseline> baseline_samples;
    std::vector<source> sources;
    std::string heading;
    if (opt.file_given->count()) {
        spec = load(opt.file);
        spec_samples =
            spec_sampler(*spec, opt.file, img, given(opt.spp_given, opt.spp), given(opt.seed_given, opt.seed));
        const dynamic_sampler& s = *spec_samples;
        sources = opt.film_only ? std::vector{film_source([&s](std::uint32_t x, std::uint32_t y, std::uint64_t i) {
            return s.pixel(x, y).sample(i).film();
        })}
                                : spec_sources(s);
        heading = "nile plot " + opt.file + ": sampler " + std::string{spec->ast().sampler.view()} + ", seed " +
                  std::to_string(s.seed());
    } else {
        if (opt.dims == 0 && !opt.film_only) throw usage_error("--baseline " + opt.baseline + " needs --dims D");
        baseline_samples = checked_baseline(opt.baseline, img, opt.spp, opt.seed, opt.dims);
        const any_baseline& b = *baseline_samples;
        sources = opt.film_only ? std::vector{film_source([&b](std::uint32_t x, std::uint32_t y, std::uint64_t i) {
            return std::visit(
                [&](const auto& s) {
                    const film_fixed f = s.film(x, y, i);
                    return value2{to_unit_float(f.x), to_unit_float(f.y)};
                },
                b);
        })}
                                : baseline_sources(b, opt.baseline, opt.dims);
        heading = "nile plot --baseline " + opt.baseline + ", seed " + std::to_string(opt.seed);
    }
    const std::uint64_t spp = spec_samples ? spec_samples->spp() : checked_spp(opt.spp);
    heading += ", pixels " + std::to_string(r.x0) + ".." + std::to_string(r.x1 - 1) + " x " + std::to_string(r.y0) +
               ".." + std::to_string(r.y1 - 1) + " of " + std::to_string(img.width) + " x " +
               std::to_string(img.height) + ", " + std::to_string(spp) + " spp";

    std::string picture;
    if (opt.pairs) {
        const std::size_t comma = opt.pairs->find(',');
        if (comma == std::string::npos) throw usage_error("--pairs '" + *opt.pairs + "' must be two subspaces A,B");
        std::array<view, 2> members;
        for (std::size_t k = 0; k < 2; ++k) {
            const std::string name = k == 0 ? opt.pairs->substr(0, comma) : opt.pairs->substr(comma + 1);
            const std::vector<source> one = chosen(sources, {name}, "--pairs");
            if (one.size() != 1) throw usage_error("--pairs: '" + name + "' is an array: name one of its elements");
            // A 3D subspace takes part with its (x, y) projection, the first of its views.
            check_marks(r.pixels() * spp, "samples");
            members[k] = views_of(one.front(), r, spp).front();
        }
        check_marks(members[0].grid.count() * members[1].grid.count(), "combinations");
        picture = pairs_picture(members[0], members[1], heading);
    } else {
        const std::vector<source> drawn = chosen(sources, opt.subspaces, "--subspace");
        std::uint64_t marks = 0;
        for (const source& src : drawn) marks += r.pixels() * spp * (src.arity == 3 ? 3 : 1);
        check_marks(marks, "points");
        std::vector<view> views;
        for (const source& src : drawn) {
            std::vector<view> more = views_of(src, r, spp);
            std::move(more.begin(), more.end(), std::back_inserter(views));
        }
        picture = views_picture(views, r, spp, heading);
    }
    write_file(opt.out, converter ? png_of(*converter, picture) : picture);
    return exit_ok;
}

} // namespace

action add_plot_command(CLI::App& app) {
    auto opt = std::make_shared<options>();
    auto* cmd =
        app.add_subcommand("plot", "Draw a sampler's points per pixel over their elementary intervals (SVG or PNG)");
    add_sampling_options(*cmd, *opt, "baselines: dimensions, drawn as pairs d0_d1, d2_d3, ...",
                         "samples per pixel, a power of two <= 2^20 (the spec's; 16 for baselines)");
    auto* subspace = cmd->add_option("--subspace", opt->subspaces,
                                     "only this subspace (an array's name: all its elements); repeatable")
                         ->type_name("NAME");
    auto* pairs =
        cmd->add_option("--pairs", opt->pairs, "the combinations of A's and B's intervals over the pixels drawn")
            ->type_name("A,B");
    auto* film = cmd->add_flag("--film", opt->film_only, "the film positions in their pixels");
    subspace->excludes(pairs)->excludes(film);
    pairs->excludes(film);
    cmd->add_option("--out", opt->out, "the picture: NAME.svg or NAME.png")->required()->type_name("PICTURE");

    return [opt] { return run_plot(*opt); };
}

} // namespace nile::cli
