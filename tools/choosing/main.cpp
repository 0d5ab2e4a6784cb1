// nile_choosing: the measurements of docs/CHOOSING.md. For every element of the catalogue that a
// spec can bind (sobol2 is rejected by the checks) and for the independent, stratified and ZSobol
// baselines as controls, the per-pixel relative RMSE on a smooth, a discontinuous and a light-like
// integrand of the element's own domain (integrands.hpp), at spp = 2^k; written as a CSV, as
// Markdown tables with slope fits, and as gnuplot plots, from fixed seeds.
//
//   nile_choosing [--out DIR] [--pixels N] [--min-spp A] [--max-spp B] [--seeds S] [--no-plots]
//
// Samples come through the library's public API: each element from nile::load_text of a one-line
// spec and a nile::dynamic_sampler at the spp measured (what a renderer that sets its spp gets),
// each baseline from nile::make_baseline.
#include "convergence.hpp"
#include "eval_plots.hpp"
#include "external_program.hpp"
#include "integrands.hpp"

#include "nile/baseline/by_name.hpp"
#include "nile/core/fixed_point.hpp"
#include "nile/element/disc.hpp"
#include "nile/element/triangle.hpp"
#include "nile/load.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace {

using namespace nile::choosing;
namespace fs = std::filesystem;

/// One measured sampler: a catalogue element bound by a one-line spec, two 1D elements on the
/// aligned pair (0, 1) read as one 2D point, or a baseline's dimensions 0 and 1 mapped onto the
/// domain by the map of the domain's element.
struct candidate {
    domain where;
    std::string label; // as in the CSV, the tables and the plots
    std::string spec;  // the element (with its parameters) for `dim 0` or `dims 0..1`; empty: a baseline
    bool pair_of_1d = false;
    std::string baseline;
};

candidate element(domain d, const std::string& spec) {
    return {d, spec, spec, false, ""};
}
candidate pair_of_1d(const std::string& spec) {
    return {domain::square, spec + " pair", spec, true, ""};
}
candidate baseline(domain d, const std::string& name) {
    return {d, name, "", false, name};
}

std::vector<candidate> candidates() {
    std::vector<candidate> out;
    for (std::string e : {"start", "jg", "cmj", "bn", "bn(resolution = 256)", "whitenet", "o2"})
        out.push_back(element(domain::square, e));
    out.push_back(pair_of_1d("start1"));
    out.push_back(pair_of_1d("raw"));
    for (std::string b : {"independent", "stratified", "zsobol"}) out.push_back(baseline(domain::square, b));
    for (std::string e : {"triangle", "triangle(base = cmj)"}) out.push_back(element(domain::triangle, e));
    out.push_back(baseline(domain::triangle, "independent"));
    for (std::string e : {"disc", "disc(base = start)"}) out.push_back(element(domain::disc, e));
    out.push_back(baseline(domain::disc, "independent"));
    return out;
}

std::string_view domain_name(domain d) {
    return d == domain::square ? "square" : d == domain::triangle ? "triangle" : "disc";
}

/// Adds the image of candidate `c` at `spp` under sampler seed `seed` to `t`.
void add_image(tally& t, const candidate& c, std::uint32_t side, std::uint64_t spp, std::uint64_t seed) {
    const nile::image img{side, side};
    if (!c.spec.empty()) {
        const std::string text = "sampler choosing {\n  " + std::string{c.pair_of_1d ? "dims 0..1" : "dim 0"} + " = " +
                                 c.spec + " as p;\n}\n";
        const nile::dynamic_sampler sampler{nile::load_text(text), img, seed, nile::samples_per_pixel{spp}};
        if (c.pair_of_1d)
            return t.add(
                c.where,
                [&](std::uint32_t x, std::uint32_t y, std::uint64_t s) {
                    const auto smp = sampler.pixel(x, y).sample(s);
                    return point{std::get<nile::value1>(smp.get("p", 0)).x, std::get<nile::value1>(smp.get("p", 1)).x};
                },
                side, spp);
        return t.add(
            c.where,
            [&](std::uint32_t x, std::uint32_t y, std::uint64_t s) {
                const auto v = std::get<nile::value2>(sampler.pixel(x, y).sample(s).get("p"));
                return point{v.x, v.y};
            },
            side, spp);
    }
    const nile::any_baseline baseline = nile::make_baseline(c.baseline, img, spp, seed);
    std::visit(
        [&](const auto& b) {
            t.add(
                c.where,
                [&](std::uint32_t x, std::uint32_t y, std::uint64_t s) {
                    const nile::fixed2 u{b.value(x, y, s, 0), b.value(x, y, s, 1)};
                    nile::value2 v{nile::to_unit_float(u.x), nile::to_unit_float(u.y)};
                    if (c.where == domain::triangle) v = nile::element::basu_owen_point(u);
                    if (c.where == domain::disc) v = nile::element::concentric_disc(u);
                    return point{v.x, v.y};
                },
                side, spp);
        },
        baseline);
}

struct row {
    std::size_t candidate;
    std::uint64_t spp;
    errors e;
};

struct options {
    fs::path out = "choosing";
    std::uint32_t pixels = 32;
    std::uint64_t min_spp = 4, max_spp = 4096;
    std::uint64_t seeds = 4; // sampler seeds 1 .. seeds, one image each
    bool plots = true;
};

[[noreturn]] void usage(const std::string& problem) {
    std::cerr << "nile_choosing: " << problem
              << "\nusage: nile_choosing [--out DIR] [--pixels N (a multiple of 4)] [--min-spp A] [--max-spp B] "
                 "[--seeds S] [--no-plots]\n";
    std::exit(2);
}

options parse(int argc, char** argv) {
    options o;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage(std::string{a} + " needs a value");
            return argv[++i];
        };
        const auto number = [&]() -> std::uint64_t {
            const std::string v = value();
            std::size_t used = 0;
            std::uint64_t n = 0;
            try {
                n = std::stoull(v, &used);
            } catch (const std::exception&) {
            }
            if (used != v.size() || n == 0) usage("bad number '" + v + "' for " + std::string{a});
            return n;
        };
        if (a == "--out")
            o.out = value();
        else if (a == "--pixels")
            o.pixels = static_cast<std::uint32_t>(number());
        else if (a == "--min-spp")
            o.min_spp = number();
        else if (a == "--max-spp")
            o.max_spp = number();
        else if (a == "--seeds")
            o.seeds = number();
        else if (a == "--no-plots")
            o.plots = false;
        else
            usage("unknown argument '" + std::string{a} + "'");
    }
    if (o.pixels % block_side != 0 || o.pixels > 4096) usage("--pixels must be a multiple of 4 up to 4096");
    if (!std::has_single_bit(o.min_spp) || !std::has_single_bit(o.max_spp) || o.min_spp > o.max_spp ||
        o.max_spp > (1u << 16))
        usage("--min-spp and --max-spp must be powers of two, min <= max <= 65536");
    return o;
}

/// The spp of the slope fits: from 64 up, where every sampler has left its start-up regime, or
/// every spp measured when the run stops below 256.
std::uint64_t fit_from(const options& o) {
    return o.max_spp >= 256 ? std::max<std::uint64_t>(64, o.min_spp) : o.min_spp;
}

/// The spp of the tables' columns, those of 16, 128, 256, 1024 and the largest that were measured:
/// 128 is an odd power of two, where whitenet and jg differ from their neighbours.
std::vector<std::uint64_t> table_spp(const options& o) {
    std::vector<std::uint64_t> out;
    for (std::uint64_t s : {std::uint64_t{16}, std::uint64_t{128}, std::uint64_t{256}, std::uint64_t{1024}, o.max_spp})
        if (s >= o.min_spp && s <= o.max_spp && (out.empty() || out.back() != s)) out.push_back(s);
    return out;
}

std::string tables(const std::vector<candidate>& cs, const std::vector<row>& rows, const options& o) {
    const std::vector<std::uint64_t> columns = table_spp(o);
    const std::uint64_t ratio_spp = std::min<std::uint64_t>(std::max<std::uint64_t>(256, o.min_spp), o.max_spp);
    std::ostringstream md;
    for (const domain d : {domain::square, domain::triangle, domain::disc}) {
        const auto fs = integrands(d);
        for (std::size_t k = 0; k < 3; ++k) {
            md << "\n"
               << domain_name(d) << ", " << fs[k].name << " (" << fs[k].description << "; integral "
               << nile::cli::eval_plots::number(fs[k].integral, 6)
               << "): relative RMSE per pixel\n\n| sampler | slope (spp " << fit_from(o) << ".." << o.max_spp << ") |";
            for (auto s : columns) md << " " << s << " spp |";
            md << " pixel / 4x4-block error at " << ratio_spp << " spp |\n|---|---|";
            for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
            md << "---|\n";
            for (std::size_t c = 0; c < cs.size(); ++c) {
                if (cs[c].where != d) continue;
                std::vector<double> spp, error;
                md << "| " << cs[c].label << " | ";
                std::ostringstream cells, ratio;
                for (const row& r : rows) {
                    if (r.candidate != c) continue;
                    if (r.spp >= fit_from(o) && r.e.pixel[k] > 0) {
                        spp.push_back(static_cast<double>(r.spp));
                        error.push_back(r.e.pixel[k]);
                    }
                    for (auto s : columns)
                        if (r.spp == s) cells << " " << nile::cli::eval_plots::number(r.e.pixel[k], 2) << " |";
                    if (r.spp == ratio_spp)
                        ratio << " " << nile::cli::eval_plots::number(r.e.pixel[k] / r.e.block[k], 2) << " |";
                }
                md << (spp.size() >= 2 ? nile::cli::eval_plots::number(slope(spp, error), 2) : "-") << " |"
                   << cells.str() << ratio.str() << "\n";
            }
        }
    }
    return md.str();
}

/// gnuplot -c SCRIPT DIR: one picture per domain, a panel per integrand, a curve per sampler;
/// elements solid and baselines dashed, each in its colour of eval_plots::line_style.
std::string plot_script(const std::vector<candidate>& cs, const options& o) {
    std::ostringstream g;
    g << "cd ARG1\nset datafile separator ','\n";
    for (const domain d : {domain::square, domain::triangle, domain::disc}) {
        const auto fs = integrands(d);
        g << "reset\nset datafile separator ','\nset terminal pngcairo size 1500,480 noenhanced font ',10'\n"
          << "set output 'choosing_" << domain_name(d) << ".png'\nset logscale xy\nset format y '%g'\nset grid\n"
          << "set xrange [" << o.min_spp << ":" << o.max_spp << "]\nset xlabel 'samples per pixel'\n"
          << "set ylabel 'relative RMSE per pixel'\nset key bottom left font ',8'\n"
          << "set multiplot layout 1,3 title '" << domain_name(d) << ": relative RMSE of " << o.pixels << "x"
          << o.pixels << " pixel estimates, " << o.seeds << " seeds (nile_choosing)'\n";
        for (std::size_t k = 0; k < 3; ++k) {
            g << "set title '" << fs[k].name << ": " << fs[k].description << "'\nplot ";
            bool first = true;
            std::size_t colour = 0; // the sampler's place among its domain's
            for (std::size_t c = 0; c < cs.size(); ++c) {
                if (cs[c].where != d) continue;
                // line_style draws NILE configurations ("nile-" names) solid and baselines dashed.
                const std::string style = nile::cli::eval_plots::line_style(
                    colour++, cs[c].baseline.empty() ? "nile-" + cs[c].label : cs[c].label);
                g << (first ? "" : ", ") << "'choosing.csv' using 4:(strcol(1) eq '" << domain_name(d)
                  << "' && strcol(2) eq '" << fs[k].name << "' && strcol(3) eq '" << cs[c].label
                  << "' ? $5 : 1/0) with linespoints lw 1.5 pt 7 ps 0.5 " << style << " title '" << cs[c].label << "'";
                first = false;
            }
            g << "\n";
        }
        g << "unset multiplot\n";
    }
    return g.str();
}

void write_file(const fs::path& file, const std::string& text) {
    std::ofstream out{file, std::ios::binary};
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

} // namespace

int main(int argc, char** argv) try {
    const options o = parse(argc, argv);
    const std::vector<candidate> cs = candidates();
    const auto start = std::chrono::steady_clock::now();
    std::vector<row> rows;
    for (std::size_t c = 0; c < cs.size(); ++c)
        for (std::uint64_t spp = o.min_spp; spp <= o.max_spp; spp *= 2) {
            tally t;
            for (std::uint64_t seed = 1; seed <= o.seeds; ++seed) add_image(t, cs[c], o.pixels, spp, seed);
            rows.push_back({c, spp, t.rmse()});
        }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    fs::create_directories(o.out);
    // Rows by domain, integrand, sampler, spp: a sampler's points on one panel are consecutive, so
    // gnuplot draws each curve as one line.
    std::ostringstream csv;
    csv << "domain,integrand,sampler,spp,relative_rmse,block_relative_rmse\n";
    for (const domain d : {domain::square, domain::triangle, domain::disc})
        for (std::size_t k = 0; k < 3; ++k)
            for (const row& r : rows)
                if (cs[r.candidate].where == d)
                    csv << domain_name(d) << ',' << integrands(d)[k].name << ',' << cs[r.candidate].label << ','
                        << r.spp << ',' << nile::cli::eval_plots::number(r.e.pixel[k], 6) << ','
                        << nile::cli::eval_plots::number(r.e.block[k], 6) << '\n';
    write_file(o.out / "choosing.csv", csv.str());
    const std::string md = tables(cs, rows, o);
    write_file(o.out / "choosing.md", md);
    std::cout << md;
    std::cerr << "nile_choosing: measured in " << nile::cli::eval_plots::number(seconds, 3) << " s; "
              << (o.out / "choosing.csv").string() << "\n";
    if (!o.plots) return 0;
    write_file(o.out / "choosing.gp", plot_script(cs, o));
    const auto gnuplot = nile::cli::find_on_path("gnuplot");
    if (!gnuplot) {
        std::cerr << "nile_choosing: no gnuplot on PATH, no plots (the script is " << (o.out / "choosing.gp").string()
                  << ")\n";
        return 1;
    }
    if (!nile::cli::run_program(*gnuplot, {"-c", (o.out / "choosing.gp").string(), o.out.string()},
                                o.out / "gnuplot.log")) {
        std::cerr << "nile_choosing: gnuplot failed, see " << (o.out / "gnuplot.log").string() << "\n";
        return 1;
    }
    std::cerr << "nile_choosing: plots choosing_square.png, choosing_triangle.png, choosing_disc.png in "
              << o.out.string() << "\n";
    return 0;
} catch (const std::exception& e) {
    std::cerr << "nile_choosing: " << e.what() << "\n";
    return 1;
}
