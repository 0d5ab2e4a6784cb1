// `nile check [--lint] FILE...` (DESIGN §8): parse each spec file with the X3 front end and the
// shared checks; "FILE: ok" on stdout per good file, the diagnostic on stderr per bad one. --lint
// adds warnings for subspaces on poorly paired dimensions (DESIGN §3); they leave the status alone.
#include "commands.hpp"
#include "output.hpp"

#include "nile/runtime/spec_error.hpp"
#include "nile/runtime/spec_file.hpp"
#include "nile/runtime/spec_lint.hpp"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace nile::cli {

action add_check_command(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand("check", "Check spec files: FILE: ok, or FILE:LINE:COL: error: ...");
    cmd->add_option("files", *files, "Spec files (.nile)")->required();
    auto lint = std::make_shared<bool>(false);
    cmd->add_flag("--lint", *lint,
                  "Also warn (FILE:LINE:COL: warning: ...) about two subspaces on a pair of dimensions with "
                  "t >= m/2, m = max(log2 spp, 8); the exit status stays that of the check");
    return [files, lint] {
        int status = exit_ok;
        for (const std::string& file : *files) {
            try {
                const std::string text = runtime::read_spec_text(file);
                const spec::spec_ast ast = runtime::parse_spec_or_throw(text, file);
                if (*lint) std::cerr << runtime::format_lint(file, text, ast);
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
