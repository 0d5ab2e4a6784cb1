// The options nile sample and nile plot share (commands.hpp).
#include "commands.hpp"

#include "nile/baseline/by_name.hpp"

#include <string>
#include <vector>

namespace nile::cli {

void add_sampling_options(CLI::App& cmd, sampling_options& opt, const std::string& dims_help,
                          const std::string& spp_help) {
    opt.file_given = cmd.add_option("FILE", opt.file, "a .nile spec file");
    auto* baseline = cmd.add_option("--baseline", opt.baseline,
                                    "independent, stratified, sobol, owensobol, zsobol, paddedsobol or zsz")
                         ->check(CLI::IsMember(std::vector<std::string>(baseline_names.begin(), baseline_names.end())));
    opt.baseline_given = baseline;
    cmd.get_option("FILE")->excludes(baseline);
    opt.dims_given = cmd.add_option("--dims", opt.dims, dims_help)
                         ->transform(unsigned_decimal())
                         ->type_name("UINT")
                         ->needs(baseline);
    for (auto [name, side] : {std::pair{"--width", &opt.width}, std::pair{"--height", &opt.height}}) {
        auto* option = cmd.add_option(name, *side, std::string{"image "} + (name[2] == 'w' ? "width" : "height"))
                           ->transform(unsigned_decimal())
                           ->check(CLI::Range(1u, max_image_side));
        if (*side == 0)
            option->required();
        else
            option->capture_default_str();
    }
    opt.spp_given = cmd.add_option("--spp", opt.spp, spp_help)->transform(unsigned_decimal());
    opt.seed_given = cmd.add_option("--seed", opt.seed, "seed (replaces the spec's)")->transform(unsigned_decimal());
    cmd.add_option("--region", opt.region, "only pixels X0 <= px < X1, Y0 <= py < Y1")->type_name("X0,Y0,X1,Y1");
}

} // namespace nile::cli
