// nile matrices: prints the generator matrices of SZ or Sobol' as column words (DESIGN §8).
#include "commands.hpp"
#include "output.hpp"

#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace nile::cli {

action add_matrices_command(CLI::App& app) {
    struct options {
        std::string sequence;
        int dims = 0;
        int index_bits = 32;
    };
    auto opt = std::make_shared<options>();
    auto* cmd = app.add_subcommand("matrices", "Print generator matrices, one dimension per line");
    cmd->add_option("--sequence", opt->sequence, "sz or sobol")->required()->check(CLI::IsMember({"sz", "sobol"}));
    cmd->add_option("--dims", opt->dims, "number of dimensions to print")
        ->required()
        ->transform(unsigned_decimal())
        ->type_name("UINT");
    cmd->add_option("--index-bits", opt->index_bits, "32 or 64 columns per dimension")
        ->transform(unsigned_decimal())
        ->check(CLI::IsMember({32, 64}));

    return [opt] {
        const bool sz = opt->sequence == "sz";
        const int available = sz ? sz_dimensions : sobol_dimensions;
        if (opt->dims > available)
            throw usage_error("--dims " + std::to_string(opt->dims) + ": " + opt->sequence + " has " +
                              std::to_string(available) + " dimensions");
        for (int d = 0; d < opt->dims; ++d) {
            const auto& m = sz ? sz_matrix(d) : sobol_matrix(d);
            std::string line = std::to_string(d) + ':';
            for (int j = 0; j < opt->index_bits; ++j) {
                char word[16];
                std::snprintf(word, sizeof word, " %08x",
                              static_cast<unsigned>(m.columns[static_cast<std::size_t>(j)]));
                line += word;
            }
            write_stdout(line + '\n');
        }
        return exit_ok;
    };
}

} // namespace nile::cli
