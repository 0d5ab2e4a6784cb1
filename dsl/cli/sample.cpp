// nile sample --baseline: prints a baseline's samples as CSV (DESIGN §8), one row per
// (pixel, sample), pixels in scanline order, each value as printf("%.9g") of the float the C++ API
// returns.
#include "commands.hpp"

#include "nile/baseline/by_name.hpp"
#include "nile/core/fixed_point.hpp"

#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace nile::cli {

namespace {

struct region {
    std::uint32_t x0, y0, x1, y1;
};

region parse_region(const std::vector<std::uint32_t>& r, const image& img) {
    if (r.empty()) return {0, 0, img.width, img.height};
    if (r.size() != 4 || r[0] >= r[2] || r[1] >= r[3] || r[2] > img.width || r[3] > img.height)
        throw usage_error("--region X0,Y0,X1,Y1 needs X0 < X1 <= width and Y0 < Y1 <= height");
    return {r[0], r[1], r[2], r[3]};
}

void print_value(std::string& row, std::uint32_t fixed) {
    char buffer[32];
    const int n = std::snprintf(buffer, sizeof buffer, ",%.9g", static_cast<double>(to_unit_float(fixed)));
    row.append(buffer, static_cast<std::size_t>(n));
}

} // namespace

action add_sample_command(CLI::App& app) {
    struct options {
        std::string baseline;
        int dims = 2;
        std::uint32_t width = 0, height = 0;
        std::uint64_t spp = 16, seed = 0, passes = 1;
        std::vector<std::uint32_t> region;
    };
    auto opt = std::make_shared<options>();
    auto* cmd = app.add_subcommand("sample", "Print samples of a baseline sampler as CSV");
    cmd->add_option("--baseline", opt->baseline, "independent, stratified, sobol, zsobol, paddedsobol or zsz")
        ->required()
        ->check(CLI::IsMember(std::vector<std::string>(baseline_names.begin(), baseline_names.end())));
    cmd->add_option("--dims", opt->dims, "dimensions per sample (columns d0..d<D-1>)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--width", opt->width, "image width")->required()->check(CLI::Range(1u, max_image_side));
    cmd->add_option("--height", opt->height, "image height")->required()->check(CLI::Range(1u, max_image_side));
    cmd->add_option("--spp", opt->spp, "samples per pixel, a power of two <= 2^20")->capture_default_str();
    cmd->add_option("--seed", opt->seed, "seed")->capture_default_str();
    cmd->add_option("--passes", opt->passes, "passes of spp samples per pixel")->check(CLI::PositiveNumber)->capture_default_str();
    cmd->add_option("--region", opt->region, "only pixels X0 <= px < X1, Y0 <= py < Y1")->delimiter(',')->expected(4);

    return [opt] {
        const image img{opt->width, opt->height};
        if (opt->spp == 0 || !is_power_of_two(opt->spp) || opt->spp > (1u << max_log2_spp))
            throw usage_error("--spp " + std::to_string(opt->spp) + " must be a power of two in [1, 2^20]");
        if (opt->passes > std::numeric_limits<std::uint64_t>::max() / opt->spp)
            throw usage_error("--passes " + std::to_string(opt->passes) + " is too large");
        const auto sampler = make_baseline(opt->baseline, img, opt->spp, opt->seed);
        const int available = std::visit([](const auto& b) { return b.max_dimensions(); }, sampler);
        if (opt->dims > available)
            throw usage_error("--dims " + std::to_string(opt->dims) + ": baseline " + opt->baseline +
                              " has " + std::to_string(available) + " dimensions");
        const region r = parse_region(opt->region, img);
        const std::uint64_t samples = opt->spp * opt->passes;

        std::string row = "px,py,s,film.x,film.y";
        for (int d = 0; d < opt->dims; ++d) row += ",d" + std::to_string(d);
        std::puts(row.c_str());
        std::visit([&](const auto& b) {
            // Check the last sample first: a pass count beyond the 64-bit index fails before output.
            (void)b.film(r.x0, r.y0, samples - 1);
            for (std::uint32_t y = r.y0; y < r.y1; ++y)
                for (std::uint32_t x = r.x0; x < r.x1; ++x)
                    for (std::uint64_t s = 0; s < samples; ++s) {
                        row = std::to_string(x) + ',' + std::to_string(y) + ',' + std::to_string(s);
                        const film_fixed f = b.film(x, y, s);
                        print_value(row, f.x);
                        print_value(row, f.y);
                        for (int d = 0; d < opt->dims; ++d) print_value(row, b.value(x, y, s, d));
                        row += '\n';
                        std::fwrite(row.data(), 1, row.size(), stdout);
                    }
        }, sampler);
        return exit_ok;
    };
}

} // namespace nile::cli
