// Reading spec files with compiler-style diagnostics (DESIGN §6, §8): `FILE:LINE:COL: error:
// MESSAGE` (or `warning:`), then the source line and a caret under the offending byte.
#pragma once

#include "nile/runtime/spec_error.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/errors.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace nile::runtime {

/// The most bytes a spec holds, 1 MiB: far beyond any real spec (the AST holds 64 bindings of
/// 128 elements), and a bound on what a file that never ends (/dev/zero, a pipe) gets read into.
inline constexpr std::size_t max_spec_bytes = std::size_t{1} << 20;

/// The three-line message for `err` in `text` (one line when err has no position).
[[nodiscard]] std::string format_diagnostic(std::string_view file, std::string_view text, const spec::error& err);

enum class severity { error, warning };

/// The same for a message of the caller's at `at` (for problems outside the language, such as a
/// sampler name that does not match the header `nile compile` is asked for, and for the lint's
/// warnings).
[[nodiscard]] std::string format_diagnostic(std::string_view file, std::string_view text, spec::location at,
                                            std::string_view message, severity level = severity::error);

/// Parses `text` (named `file` in messages) with the X3 parser; throws spec_error on a bad spec,
/// and on a text larger than max_spec_bytes (errc::capacity_exceeded, position {0, 0}).
[[nodiscard]] spec::spec_ast parse_spec_or_throw(std::string_view text, const std::string& file);

/// The bytes of a spec file, less a leading UTF-8 byte order mark; throws spec_error (errc::none,
/// position {0, 0}) when it cannot be read, and as parse_spec_or_throw does when it holds more
/// than max_spec_bytes, having read no further.
[[nodiscard]] std::string read_spec_text(const std::filesystem::path& path);

/// Reads and parses a spec file; throws spec_error for a bad spec or an unreadable file (whose
/// error code is errc::none and position {0, 0}).
[[nodiscard]] spec::spec_ast read_spec_file(const std::filesystem::path& path);

} // namespace nile::runtime
