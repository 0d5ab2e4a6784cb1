// Text of the command line, shared with the Python module: unsigned integers read in decimal only,
// for every option and field that takes one (CLI11's own conversion would wrap, saturate or read
// octal), and the library's messages without their "nile: " prefix.
#pragma once

#include <charconv>
#include <cstdint>
#include <optional>
#include <string_view>

namespace nile::cli {

/// The unsigned integer `text` spells in decimal digits alone (no sign, no space, no 0x; a leading
/// zero is not octal), or nothing when it spells none in [0, 2^64 - 1].
inline std::optional<std::uint64_t> decimal_integer(std::string_view text) {
    std::uint64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [at, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc{} || at != end) return std::nullopt;
    return value;
}

/// The library's messages begin with "nile: ", as the tool's own do: the tool prints them without it.
inline std::string_view without_tool_prefix(std::string_view message) {
    constexpr std::string_view prefix = "nile: ";
    return message.substr(0, prefix.size()) == prefix ? message.substr(prefix.size()) : message;
}

} // namespace nile::cli
