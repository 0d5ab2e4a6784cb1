// Spec files: reading, diagnostics with source line and caret, and spec_error.
#include "nile/runtime/spec_file.hpp"
#include "nile/runtime/spec_hints.hpp"

#include "nile/runtime/printable.hpp"
#include "nile/runtime/spec_parser.hpp"

#include <fstream>
#include <sstream>
#include <vector>

namespace nile::runtime {

namespace {

// How much of a long source line a diagnostic shows, in columns: a window around the caret, so an
// error at the end of a 10 MB line prints a line of a terminal's width, not the whole of it.
constexpr std::size_t columns_before_caret = 60;
constexpr std::size_t columns_shown = 120;

/// The source line as shown (printable.hpp), cut to columns_shown around byte `caret` with "..."
/// where it is cut, and under it the caret line: a tab for each tab before the caret (so it lines
/// up in any terminal), a space for each other column.
std::string source_and_caret(std::string_view source, std::size_t caret) {
    std::vector<shown_character> shown;
    std::size_t at = 0; // the character the caret is under (shown.size(): past the line's end)
    for (std::size_t pos = 0; pos < source.size(); pos += shown.back().bytes) {
        if (pos <= caret) at = shown.size();
        shown.push_back(show_character(source, pos));
    }
    if (caret >= source.size()) at = shown.size();
    // Up to columns_before_caret before the caret, the rest from it on; what the end of the line
    // leaves over goes before it.
    std::size_t first = at;
    std::size_t last = at;
    std::size_t used = 0;
    const auto widen_before = [&](std::size_t limit) {
        while (first > 0 && used + shown[first - 1].columns <= limit) used += shown[--first].columns;
    };
    widen_before(columns_before_caret);
    while (last < shown.size() && used + shown[last].columns <= columns_shown) used += shown[last++].columns;
    widen_before(columns_shown);

    constexpr std::string_view cut = "...";
    std::string line{first > 0 ? cut : ""};
    std::string caret_line(first > 0 ? cut.size() : 0, ' ');
    for (std::size_t i = first; i < last; ++i) {
        line += shown[i].view();
        if (i < at) {
            const bool tab = shown[i].view() == "\t";
            caret_line.append(tab ? 1 : shown[i].columns, tab ? '\t' : ' ');
        }
    }
    if (last < shown.size()) line += cut;
    return line + '\n' + caret_line + "^\n";
}

} // namespace

std::string format_diagnostic(std::string_view file, std::string_view text, const spec::error& err) {
    return format_diagnostic(file, text, err.at, err.message());
}

std::string format_diagnostic(std::string_view file, std::string_view text, spec::location at, std::string_view message,
                              severity level) {
    const std::string_view label = level == severity::warning ? ": warning: " : ": error: ";
    std::ostringstream out;
    out << printable(file);
    if (at.line == 0) {
        out << label << message << '\n';
        return out.str();
    }
    out << ':' << at.line << ':' << at.column << label << message << '\n';
    std::size_t start = 0;
    for (std::uint32_t line = 1; line < at.line && start < text.size(); ++line) {
        const std::size_t nl = text.find('\n', start);
        start = nl == std::string_view::npos ? text.size() : nl + 1;
    }
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    if (end > start && text[end - 1] == '\r') --end;
    out << source_and_caret(text.substr(start, end - start), at.column - 1);
    return out.str();
}

namespace {

void check_size(std::size_t bytes, const std::string& file) {
    if (bytes > max_spec_bytes)
        throw spec_error(file, {spec::errc::capacity_exceeded, {}},
                         printable(file) + ": error: larger than 1 MiB, the most a spec file holds\n");
}

} // namespace

spec::spec_ast parse_spec_or_throw(std::string_view text, const std::string& file) {
    check_size(text.size(), file);
    spec::spec_ast ast = parse_spec(text);
    if (!ast.ok()) {
        const std::string message = describe_error(ast);
        throw spec_error(file, ast.err, format_diagnostic(file, text, ast.err.at, message), message);
    }
    return ast;
}

std::string read_spec_text(const std::filesystem::path& path) {
    const auto unreadable = [&path] {
        return spec_error(path.string(), {}, printable(path.string()) + ": error: cannot read the file\n");
    };
    std::ifstream in(path, std::ios::binary);
    if (!in) throw unreadable();
    // A directory opens, then fails on the first read (libstdc++ throws from the stream buffer).
    // One byte past the limit tells a file that is too large, whatever its kind (a device or a
    // pipe has no size to ask for beforehand).
    std::string text(max_spec_bytes + 1, '\0');
    try {
        in.read(text.data(), static_cast<std::streamsize>(text.size()));
    } catch (const std::ios_base::failure&) {
        throw unreadable();
    }
    if (in.bad()) throw unreadable();
    text.resize(static_cast<std::size_t>(in.gcount()));
    check_size(text.size(), path.string());
    // Editors that save UTF-8 with a byte order mark put it before the first line; it is no part
    // of the spec, and left in, it would be a syntax error at 1:1 that the caret cannot show.
    constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";
    if (text.starts_with(byte_order_mark)) text.erase(0, byte_order_mark.size());
    return text;
}

spec::spec_ast read_spec_file(const std::filesystem::path& path) {
    return parse_spec_or_throw(read_spec_text(path), path.string());
}

} // namespace nile::runtime
