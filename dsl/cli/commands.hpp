// The nile command line: one function per subcommand registers its options on the app and returns
// the action to run once parsing succeeded. Exit codes follow DESIGN §8.
#pragma once

#include "cli_text.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace nile::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_input_error = 1; // a bad spec, a missing file
inline constexpr int exit_usage = 2;       // a bad command line

/// Thrown by a command for a value CLI11 cannot validate by itself (e.g. spp not a power of two):
/// reported like a parse error, with usage and exit 2.
struct usage_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

using action = std::function<int()>;

/// A transform for options that take an unsigned integer, read in decimal: CLI11 alone would wrap
/// "-1", saturate values past 2^64 - 1 and read "010" as octal, silently giving another number.
/// It rewrites the text in canonical decimal, which CLI11 then converts unchanged.
inline CLI::Validator unsigned_decimal() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::optional<std::uint64_t> value = decimal_integer(text);
            if (!value) return "'" + text + "' is not an integer in [0, 2^64 - 1]";
            text = std::to_string(*value);
            return {};
        },
        ""); // no description: the option's type name (UINT) already says it in the help
}

/// The value of an option when the command line gave it.
template <class T>
std::optional<T> given(const CLI::Option* option, const T& value) {
    return option->count() ? std::optional<T>{value} : std::nullopt;
}

/// The options nile sample and nile plot share: a spec FILE or --baseline NAME with --dims D, the
/// image, --spp, --seed and --region.
struct sampling_options {
    std::string file, baseline;
    std::uint64_t dims = 0;
    std::uint32_t width = 0, height = 0;
    std::uint64_t spp = 0, seed = 0;
    std::optional<std::string> region;
    const CLI::Option *file_given = nullptr, *baseline_given = nullptr, *dims_given = nullptr, *spp_given = nullptr,
                      *seed_given = nullptr;
};

/// Registers them on `cmd`, `opt` holding their values; --width and --height are required unless
/// `opt` already holds a default for them.
void add_sampling_options(CLI::App& cmd, sampling_options& opt, const std::string& dims_help,
                          const std::string& spp_help);

action add_matrices_command(CLI::App& app);
action add_sample_command(CLI::App& app);
action add_check_command(CLI::App& app);
action add_eval_command(CLI::App& app);
action add_compile_command(CLI::App& app);
action add_plot_command(CLI::App& app);

} // namespace nile::cli
