// Showing outside text safely (printable.hpp).
#include "nile/runtime/printable.hpp"

namespace nile::runtime {

namespace {

/// The length of the UTF-8 sequence at `pos`, or 0 when the bytes there are none (RFC 3629: no
/// overlong forms, no surrogates, nothing past U+10FFFF).
std::size_t utf8_length(std::string_view text, std::size_t pos) noexcept {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(pos);
    std::size_t length = 0;
    unsigned char second_min = 0x80;
    unsigned char second_max = 0xBF;
    if (lead < 0x80) return 1;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        if (lead == 0xE0) second_min = 0xA0;
        if (lead == 0xED) second_max = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        if (lead == 0xF0) second_min = 0x90;
        if (lead == 0xF4) second_max = 0x8F;
    } else {
        return 0;
    }
    if (pos + length > text.size()) return 0;
    for (std::size_t i = 1; i < length; ++i) {
        const unsigned char c = byte(pos + i);
        if (c < (i == 1 ? second_min : 0x80) || c > (i == 1 ? second_max : 0xBF)) return 0;
    }
    return length;
}

/// Whether the character of `length` bytes at `pos` is one a terminal acts on rather than shows:
/// C0 controls but the tab, DEL, and the C1 controls U+0080..U+009F (U+009B starts an escape
/// sequence on some terminals).
bool is_control(std::string_view text, std::size_t pos, std::size_t length) noexcept {
    const auto lead = static_cast<unsigned char>(text[pos]);
    if (length == 1) return (lead < 0x20 && lead != '\t') || lead == 0x7F;
    return length == 2 && lead == 0xC2 && static_cast<unsigned char>(text[pos + 1]) < 0xA0;
}

} // namespace

shown_character show_character(std::string_view text, std::size_t pos) noexcept {
    shown_character c;
    const std::size_t length = utf8_length(text, pos);
    if (length == 0 || is_control(text, pos, length)) {
        constexpr char hex[] = "0123456789abcdef";
        const auto byte = static_cast<unsigned char>(text[pos]);
        c.columns = c.size = 4;
        c.text[0] = '\\';
        c.text[1] = 'x';
        c.text[2] = hex[byte >> 4];
        c.text[3] = hex[byte & 0xF];
        return c;
    }
    c.bytes = c.size = static_cast<std::uint8_t>(length);
    text.copy(c.text, length, pos);
    return c;
}

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t pos = 0; pos < text.size();) {
        const shown_character c = show_character(text, pos);
        out += c.view();
        pos += c.bytes;
    }
    return out;
}

} // namespace nile::runtime
