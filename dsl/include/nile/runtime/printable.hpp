// How text from outside (spec lines, file names) is shown in messages and generated comments:
// UTF-8 as it is, a column per character; control characters and bytes that are no UTF-8 as
// \xNN, so that no input can move the terminal's cursor or start a line of its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace nile::runtime {

/// One character of a text as shown: itself, or \xNN for each byte of one that is not printable.
struct shown_character {
    std::uint8_t bytes = 1;   // how many bytes of the text it stands for
    std::uint8_t columns = 1; // how many columns it takes (a tab counts one: it is shown as a tab)
    std::uint8_t size = 0;
    char text[4]{};

    [[nodiscard]] std::string_view view() const noexcept { return {text, size}; }
};

/// The character of `text` that starts at byte `pos` (< text.size()), as shown.
[[nodiscard]] shown_character show_character(std::string_view text, std::size_t pos) noexcept;

/// All of `text` as shown.
[[nodiscard]] std::string printable(std::string_view text);

} // namespace nile::runtime
