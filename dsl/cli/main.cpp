// nile: check, sample and inspect NILE samplers from the command line (DESIGN §8).
#include "commands.hpp"
#include "output.hpp"

#include "nile/runtime/spec_error.hpp"
#include "scene.hpp" // dsl/eval/: scene_error

#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// CLI11's help() shows the selected subcommand's usage when one was given.
int usage_failure(const CLI::App& app, std::string_view message) {
    std::cerr << "nile: error: " << nile::cli::without_tool_prefix(message) << "\n\n" << app.help();
    return nile::cli::exit_usage;
}

// --help and --version take no other arguments: CLI11 acts on them before it looks for words left
// over, which would otherwise be ignored.
void refuse_extra_arguments(const CLI::App& app) {
    if (app.remaining_size(true) > 0) throw CLI::ExtrasError(app.remaining(true));
}

int run(int argc, char** argv) {
    CLI::App app{"nile: NILE samplers, spec files and baselines", "nile"};
    app.set_version_flag("--version", std::string{"nile "} + NILE_VERSION);
    app.require_subcommand(1);

    struct command {
        const CLI::App* app;
        nile::cli::action run;
    };
    std::vector<command> commands;
    for (auto add : {&nile::cli::add_check_command, &nile::cli::add_sample_command, &nile::cli::add_matrices_command,
                     &nile::cli::add_compile_command, &nile::cli::add_eval_command, &nile::cli::add_plot_command}) {
        auto run = add(app);
        commands.push_back({app.get_subcommands({}).back(), std::move(run)});
    }

    try {
        try {
            app.parse(argc, argv);
        } catch (const CLI::CallForHelp&) {
            refuse_extra_arguments(app);
            std::cout << app.help();
            return nile::cli::exit_ok;
        } catch (const CLI::CallForAllHelp&) {
            refuse_extra_arguments(app);
            std::cout << app.help("", CLI::AppFormatMode::All);
            return nile::cli::exit_ok;
        } catch (const CLI::CallForVersion&) {
            refuse_extra_arguments(app);
            std::cout << app.version() << '\n';
            return nile::cli::exit_ok;
        }
    } catch (const CLI::ParseError& e) {
        // A first word that is no option and no command: CLI11 only says a command is required.
        if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty())
            return usage_failure(app, "unknown command '" + std::string{argv[1]} + "'");
        return usage_failure(app, e.what());
    }

    for (const auto& c : commands) {
        if (!c.app->parsed()) continue;
        try {
            return c.run();
        } catch (const nile::cli::usage_error& e) {
            return usage_failure(app, e.what());
        } catch (const std::logic_error& e) {
            // The library rejects out-of-range arguments with invalid_argument / out_of_range:
            // for the command line these are bad values.
            return usage_failure(app, e.what());
        } catch (const nile::spec_error& e) {
            std::cerr << e.what(); // already FILE:LINE:COL: error: MESSAGE, the line and a caret
            return nile::cli::exit_input_error;
        } catch (const nile::eval::scene_error& e) {
            std::cerr << e.what() << '\n'; // FILE:LINE:COL: error: MESSAGE
            return nile::cli::exit_input_error;
        } catch (const std::exception& e) {
            std::cerr << "nile: error: " << nile::cli::without_tool_prefix(e.what()) << '\n';
            return nile::cli::exit_input_error;
        }
    }
    return usage_failure(app, "no command given");
}

} // namespace

int main(int argc, char** argv) {
    try {
        const int status = run(argc, argv);
        nile::cli::finish_stdout();
        return status;
    } catch (const nile::cli::output_closed&) {
        return nile::cli::exit_output_closed;
    } catch (const nile::cli::write_error& e) {
        std::cerr << "nile: " << e.message() << '\n';
        return nile::cli::exit_input_error;
    }
}
