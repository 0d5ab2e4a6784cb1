// nile::spec_error: what the run-time front end throws for a bad spec file, carrying the file, the
// position and the error code (DESIGN §7), with the full compiler-style message as what().
#pragma once

#include "nile/spec/errors.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace nile {

class spec_error : public std::runtime_error {
public:
    /// `diagnostic` is the full message (see format_diagnostic in spec_file.hpp).
    spec_error(std::string file, spec::error err, const std::string& diagnostic)
        : std::runtime_error(diagnostic), file_(std::move(file)), error_(err) {}

    [[nodiscard]] const std::string& file() const noexcept { return file_; }
    [[nodiscard]] std::uint32_t line() const noexcept { return error_.at.line; }
    [[nodiscard]] std::uint32_t column() const noexcept { return error_.at.column; }
    [[nodiscard]] spec::errc code() const noexcept { return error_.code; }

private:
    std::string file_;
    spec::error error_;
};

} // namespace nile
