// Running an external program without a shell (nile eval's gnuplot): nile finds it on PATH itself
// and starts it with an argument vector, so no byte of a path or a name is ever read as shell
// syntax, whatever quotes, semicolons or newlines it holds.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nile::cli {

/// The executable file `name` in the first PATH folder that holds one, as execvp would find it
/// (an empty PATH entry is the current folder); nothing when PATH has none.
[[nodiscard]] std::optional<std::filesystem::path> find_on_path(std::string_view name);

/// Runs `program` with `arguments` after its name, stdin from /dev/null and stdout and stderr into
/// `log`, and waits for it: true when it started and exited with status 0.
[[nodiscard]] bool run_program(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                               const std::filesystem::path& log);

} // namespace nile::cli
