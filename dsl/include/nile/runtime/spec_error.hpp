// nile::spec_error: what the run-time front end throws for a bad spec file, carrying the file, the
// position and the error code (DESIGN §7), with the full compiler-style message as what().
#pragma once

#include "nile/spec/errors.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace nile {

class spec_error : public std::runtime_error {
public:
    /// `diagnostic` is the full message (see format_diagnostic in spec_file.hpp), `message` the
    /// one line after "error: " (the error code's message when not given).
    spec_error(std::string file, spec::error err, const std::string& diagnostic, std::string message = {})
        : std::runtime_error(diagnostic),
          file_(std::move(file)),
          error_(err),
          message_(message.empty() ? std::string{err.message()} : std::move(message)) {}

    [[nodiscard]] const std::string& file() const noexcept { return file_; }
    [[nodiscard]] std::uint32_t line() const noexcept { return error_.at.line; }
    [[nodiscard]] std::uint32_t column() const noexcept { return error_.at.column; }
    [[nodiscard]] spec::errc code() const noexcept { return error_.code; }
    /// The message with its hint (spec_hints.hpp): "unknown element 'strat': did you mean ...".
    [[nodiscard]] const std::string& message() const noexcept { return message_; }

private:
    std::string file_;
    spec::error error_;
    std::string message_;
};

} // namespace nile
