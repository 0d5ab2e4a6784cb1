// The SVG writer (svg.hpp).
#include "svg.hpp"

#include <cmath>
#include <cstdio>

namespace nile::cli::svg {

namespace {

/// Two decimals, trailing zeros dropped: a picture a few thousand units wide needs no more, and
/// the file stays small.
std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", v);
    std::string s{buffer};
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

std::string escaped(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string class_attribute(std::string_view css_class) {
    return css_class.empty() ? std::string{} : " class=\"" + std::string{css_class} + '"';
}

std::string points_attribute(const std::vector<point>& points) {
    std::string out;
    for (const point& p : points) {
        // Appended piece by piece: g++ 12 warns spuriously (-Wrestrict) on "literal" + string.
        if (!out.empty()) out += ' ';
        out += number(p.x);
        out += ',';
        out += number(p.y);
    }
    return out;
}

} // namespace

colour hue(double turns) {
    // HSL with saturation 0.75 and lightness 0.45, converted to sRGB by the usual sextant formula.
    constexpr double saturation = 0.75, lightness = 0.45;
    const double chroma = (1 - std::abs(2 * lightness - 1)) * saturation;
    const double h = 6 * (turns - std::floor(turns));
    const double second = chroma * (1 - std::abs(std::fmod(h, 2.0) - 1));
    double r = 0, g = 0, b = 0;
    switch (static_cast<int>(h)) {
    case 0: r = chroma, g = second; break;
    case 1: r = second, g = chroma; break;
    case 2: g = chroma, b = second; break;
    case 3: g = second, b = chroma; break;
    case 4: r = second, b = chroma; break;
    default: r = chroma, b = second; break;
    }
    const double m = lightness - chroma / 2;
    const auto byte = [m](double c) { return static_cast<unsigned char>(std::lround(255 * (c + m))); };
    return {byte(r), byte(g), byte(b)};
}

document::document(double width, double height) : width_{width}, height_{height} {}

void document::open_group(std::string_view attributes) {
    *out_ += "<g " + std::string{attributes} + ">\n";
}

void document::close_group() {
    *out_ += "</g>\n";
}

void document::open_symbol(std::string_view id) {
    // A group in <defs>, not a <symbol>: a symbol clips to its viewport, a group is drawn whole.
    out_ = &defs_;
    open_group("id=\"" + std::string{id} + '"');
}

void document::close_symbol() {
    close_group();
    out_ = &body_;
}

void document::use(std::string_view id, point at) {
    *out_ += "<use xlink:href=\"#" + std::string{id} + "\" x=\"" + number(at.x) + "\" y=\"" + number(at.y) + "\"/>\n";
}

void document::rect(point at, double width, double height, std::string_view style, std::string_view css_class) {
    *out_ += "<rect" + class_attribute(css_class) + " x=\"" + number(at.x) + "\" y=\"" + number(at.y) + "\" width=\"" +
             number(width) + "\" height=\"" + number(height) + "\" " + std::string{style} + "/>\n";
}

void document::polygon(const std::vector<point>& corners, std::string_view style, std::string_view css_class) {
    *out_ += "<polygon" + class_attribute(css_class) + " points=\"" + points_attribute(corners) + "\" " +
             std::string{style} + "/>\n";
}

void document::circle(point centre, double radius, colour fill, std::string_view css_class) {
    char rgb[8];
    std::snprintf(rgb, sizeof rgb, "#%02x%02x%02x", fill.r, fill.g, fill.b);
    *out_ += "<circle" + class_attribute(css_class) + " cx=\"" + number(centre.x) + "\" cy=\"" + number(centre.y) +
             "\" r=\"" + number(radius) + "\" fill=\"" + rgb + "\"/>\n";
}

void document::text(point at, std::string_view content, std::string_view style) {
    *out_ += "<text x=\"" + number(at.x) + "\" y=\"" + number(at.y) + "\" " + std::string{style} + ">" +
             escaped(content) + "</text>\n";
}

std::string document::finish() const {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" +
           number(width_) + "\" height=\"" + number(height_) + "\" viewBox=\"0 0 " + number(width_) + ' ' +
           number(height_) +
           "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
           "<defs>\n" +
           defs_ + "</defs>\n" + body_ + "</svg>\n";
}

} // namespace nile::cli::svg
