// Spec files: reading, diagnostics with source line and caret, and spec_error.
#include "nile/runtime/spec_file.hpp"

#include "nile/runtime/spec_parser.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

namespace nile::runtime {

std::string format_diagnostic(std::string_view file, std::string_view text, const spec::error& err) {
    return format_diagnostic(file, text, err.at, spec::message(err.code));
}

std::string format_diagnostic(std::string_view file, std::string_view text, spec::location at,
                              std::string_view message, severity level) {
    const std::string_view label = level == severity::warning ? ": warning: " : ": error: ";
    std::ostringstream out;
    out << file;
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
    if (end == std::string_view::npos)
        end = text.size();
    if (end > start && text[end - 1] == '\r')
        --end;
    const std::string_view source = text.substr(start, end - start);
    out << source << '\n';
    // Tabs stay tabs under the caret, so it lines up in any terminal.
    for (std::size_t i = 0; i + 1 < at.column; ++i)
        out << (i < source.size() && source[i] == '\t' ? '\t' : ' ');
    out << "^\n";
    return out.str();
}

spec::spec_ast parse_spec_or_throw(std::string_view text, const std::string& file) {
    spec::spec_ast ast = parse_spec(text);
    if (!ast.ok())
        throw spec_error(file, ast.err, format_diagnostic(file, text, ast.err));
    return ast;
}

std::string read_spec_text(const std::filesystem::path& path) {
    const auto unreadable = [&path] {
        return spec_error(path.string(), {}, path.string() + ": error: cannot read the file\n");
    };
    std::ifstream in(path, std::ios::binary);
    if (!in) throw unreadable();
    // A directory opens, then fails on the first read (libstdc++ throws from the stream buffer).
    std::string text;
    try {
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::ios_base::failure&) {
        throw unreadable();
    }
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
