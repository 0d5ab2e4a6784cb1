// nile sample: prints the samples of a spec file's sampler, or of a baseline, as CSV (DESIGN §8):
// one row per (pixel, sample), pixels in scanline order, each value as printf("%.9g") of exactly
// the float the C++ API returns.
#include "commands.hpp"
#include "output.hpp"
#include "sampling.hpp"

#include "nile/baseline/by_name.hpp"
#include "nile/core/fixed_point.hpp"

#include <array>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace nile::cli {

namespace {

void append(std::string& row, float v) {
    char buffer[32];
    const int n = std::snprintf(buffer, sizeof buffer, ",%.9g", static_cast<double>(v));
    row.append(buffer, static_cast<std::size_t>(n));
}

void append(std::string& row, const any_value& v) {
    std::visit(
        [&](const auto& value) {
            const float* x = &value.x;
            for (std::size_t i = 0; i < sizeof value / sizeof(float); ++i) append(row, x[i]);
        },
        v);
}

/// Rows for every sample of the region; `row_values(x, y, s, row)` appends a row's values. Each
/// row is written as it is made, so a reader that goes away stops the rows (output.hpp).
template <class Values>
void print_rows(const region& r, std::uint64_t samples, Values&& row_values) {
    std::string row;
    for (std::uint32_t y = r.y0; y < r.y1; ++y)
        for (std::uint32_t x = r.x0; x < r.x1; ++x)
            for (std::uint64_t s = 0; s < samples; ++s) {
                row = std::to_string(x) + ',' + std::to_string(y) + ',' + std::to_string(s);
                row_values(x, y, s, row);
                row += '\n';
                write_stdout(row);
            }
}

struct options : sampling_options {
    std::uint64_t passes = 1;
    std::vector<std::uint64_t> padded; // keys of padded dimensions past the spec (DESIGN §7)
    CLI::Option* padded_given = nullptr;
};

/// last() for the region's first pixel and its last sample, called before any output: a pass count
/// whose samples run past the index is a bad --passes, reported as one, not a failure midway.
template <class Last>
auto before_any_row(std::uint64_t passes, Last last) {
    try {
        return last();
    } catch (const std::out_of_range& e) {
        throw usage_error("--passes " + std::to_string(passes) + ": " + std::string{without_tool_prefix(e.what())});
    }
}

int sample_spec(const options& opt) {
    // The command line first, so that a bad value is reported whatever the file holds.
    const image img{opt.width, opt.height};
    const region r = parse_region(opt.region, img);
    if (opt.spp_given->count()) (void)checked_spp(opt.spp);

    const dynamic_spec spec = load(opt.file);
    const dynamic_sampler sampler =
        spec_sampler(spec, opt.file, img, given(opt.spp_given, opt.spp), given(opt.seed_given, opt.seed));
    const std::uint64_t samples = checked_samples(sampler.spp(), opt.passes);
    const auto subspaces = list_subspaces(spec.plan());

    // The last sample's values also tell each subspace's arity for the header.
    const auto last = before_any_row(opt.passes, [&] { return sampler.pixel(r.x0, r.y0).sample(samples - 1); });
    std::string header = "px,py,s,film.x,film.y";
    for (const auto& entry : subspaces) {
        static constexpr const char* axes[] = {".x", ".y", ".z"};
        const std::size_t arity = last.get(entry).index() + 1;
        for (std::size_t a = 0; a < arity; ++a) header += "," + entry.label + axes[a];
    }
    for (const std::uint64_t key : opt.padded)
        header += ",padded(" + std::to_string(key) + ").x,padded(" + std::to_string(key) + ").y";
    write_stdout(header + '\n');
    print_rows(r, samples, [&](std::uint32_t x, std::uint32_t y, std::uint64_t s, std::string& row) {
        const auto smp = sampler.pixel(x, y).sample(s);
        const value2 film = smp.film();
        append(row, film.x);
        append(row, film.y);
        for (const auto& entry : subspaces) append(row, smp.get(entry));
        for (const std::uint64_t key : opt.padded) {
            const value2 v = smp.padded<2>(key);
            append(row, v.x);
            append(row, v.y);
        }
    });
    return exit_ok;
}

int sample_baseline(const options& opt) {
    if (!opt.dims_given->count() || !opt.spp_given->count())
        throw usage_error("--baseline " + opt.baseline + " needs --dims D and --spp N");
    const image img{opt.width, opt.height};
    const auto sampler = checked_baseline(opt.baseline, img, opt.spp, opt.seed, opt.dims);
    const std::uint64_t samples = checked_samples(opt.spp, opt.passes);
    const region r = parse_region(opt.region, img);

    std::string header = "px,py,s,film.x,film.y";
    for (std::uint64_t d = 0; d < opt.dims; ++d) header += ",d" + std::to_string(d);
    std::visit(
        [&](const auto& b) {
            (void)before_any_row(opt.passes, [&] { return b.film(r.x0, r.y0, samples - 1); });
            write_stdout(header + '\n');
            print_rows(r, samples, [&](std::uint32_t x, std::uint32_t y, std::uint64_t s, std::string& row) {
                const film_fixed f = b.film(x, y, s);
                append(row, to_unit_float(f.x));
                append(row, to_unit_float(f.y));
                for (std::uint64_t d = 0; d < opt.dims; ++d)
                    append(row, to_unit_float(b.value(x, y, s, static_cast<int>(d))));
            });
        },
        sampler);
    return exit_ok;
}

} // namespace

action add_sample_command(CLI::App& app) {
    auto opt = std::make_shared<options>();
    auto* cmd = app.add_subcommand("sample", "Print the samples of a spec file's sampler, or of a baseline, as CSV");
    add_sampling_options(*cmd, *opt, "baselines: dimensions per sample (columns d0..d<D-1>)",
                         "samples per pixel, a power of two <= 2^20 (replaces the spec's; baselines need it)");
    cmd->add_option("--passes", opt->passes, "passes of spp samples per pixel")
        ->transform(unsigned_decimal())
        ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()))
        ->capture_default_str();
    opt->padded_given = cmd->add_option("--padded", opt->padded,
                                        "spec files: also the padded dimensions past the spec for these 64-bit keys "
                                        "(columns padded(KEY).x, padded(KEY).y)")
                            ->transform(unsigned_decimal())
                            ->type_name("KEY")
                            ->excludes(cmd->get_option("--baseline"));

    return [opt] {
        if (!opt->file_given->count() && !opt->baseline_given->count())
            throw usage_error("give a spec FILE or --baseline NAME");
        return opt->file_given->count() ? sample_spec(*opt) : sample_baseline(*opt);
    };
}

} // namespace nile::cli
