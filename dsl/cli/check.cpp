// `nile check FILE...` (DESIGN §8): parse each spec file with the X3 front end and the shared
// checks; "FILE: ok" on stdout per good file, the diagnostic on stderr per bad one.
#include "commands.hpp"
#include "output.hpp"

#include "nile/runtime/spec_error.hpp"
#include "nile/runtime/spec_file.hpp"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace nile::cli {

action add_check_command(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand("check", "Check spec files: FILE: ok, or FILE:LINE:COL: error: ...");
    cmd->add_option("files", *files, "Spec files (.nile)")->required();
    return [files] {
        int status = exit_ok;
        for (const std::string& file : *files) {
            try {
                (void)runtime::read_spec_file(file);
                write_stdout(file + ": ok\n");
            } catch (const spec_error& e) {
                std::cerr << e.what();
                status = exit_input_error;
            }
        }
        return status;
    };
}

} // namespace nile::cli
