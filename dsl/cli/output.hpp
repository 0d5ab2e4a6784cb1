// What the tool writes is checked (DESIGN §8): a write, flush or close that fails is exit 1 with
// "nile: error writing WHAT: REASON", and a reader that went away (EPIPE, when SIGPIPE is ignored)
// stops the command at once, quietly, rather than let it compute rows nobody reads.
#pragma once

#include <string>
#include <string_view>

namespace nile::cli {

/// The status of a command whose reader went away: 128 + SIGPIPE, what a shell reports when
/// SIGPIPE ends a tool, so a script sees the same status whether SIGPIPE was ignored or not.
inline constexpr int exit_output_closed = 141;

/// A write that failed. Not a std::exception, so that no command's handler of its own errors
/// takes it for one: it goes to main, which prints "nile: " + message() and exits 1.
struct write_error {
    std::string what;   // what was written: "standard output", a file
    std::string reason; // why it failed (strerror's words)

    [[nodiscard]] std::string message() const { return "error writing " + what + ": " + reason; }
};

/// The write_error for `what` (a file name or "standard output", shown escaped: printable.hpp)
/// failing for `reason`.
write_error write_failure(std::string_view what, std::string reason);

/// The reader of standard output went away (EPIPE): main ends the command with exit_output_closed.
struct output_closed {};

/// Writes `bytes` to standard output; throws output_closed or write_error when that fails, so a
/// long output stops at the first write that cannot arrive.
void write_stdout(std::string_view bytes);

/// Flushes standard output, whatever wrote to it (std::cout, printf), and checks that all of it
/// arrived, close included; throws as write_stdout does. Called once, when the command is done.
void finish_stdout();

/// Writes `bytes` as the whole of the file `path`, checking the open, every write and the close;
/// throws write_error.
void write_file(const std::string& path, std::string_view bytes);

} // namespace nile::cli
