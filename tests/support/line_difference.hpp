// Comparing what the nile tool printed with what it must print, line by line: a CSV of thousands
// of rows is unreadable in a failure message, the first row that differs is what one needs.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace nile::test {

/// "" when `got` is `want`; otherwise the first line (numbered from 0) where they differ, with
/// both versions, or their lengths when one is the other cut short.
inline std::string first_line_difference(std::string_view got, std::string_view want) {
    std::size_t g = 0, w = 0, line = 0;
    while (g < got.size() && w < want.size()) {
        const std::size_t ge = got.find('\n', g), we = want.find('\n', w);
        const std::string_view got_line = got.substr(g, ge - g), want_line = want.substr(w, we - w);
        if (got_line != want_line)
            return "line " + std::to_string(line) + ": \"" + std::string{got_line} + "\", expected \"" +
                   std::string{want_line} + "\"";
        if (ge == std::string_view::npos || we == std::string_view::npos) break;
        g = ge + 1;
        w = we + 1;
        ++line;
    }
    if (got.size() != want.size())
        return std::to_string(got.size()) + " characters, expected " + std::to_string(want.size());
    return "";
}

} // namespace nile::test
