// A small SVG writer for nile plot: the few elements its pictures need (rectangles, polygons,
// circles, text, groups and reused symbols), numbers written with two decimals, text escaped. It
// only writes markup; any SVG viewer, or rsvg-convert for PNG, draws it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace nile::cli::svg {

struct point {
    double x, y;
};

/// An sRGB colour, written as #rrggbb.
struct colour {
    unsigned char r, g, b;
};

/// The colour of hue `turns` (in [0, 1), a fraction of the colour wheel) at fixed saturation and
/// lightness: distinct neighbours for up to a few hundred categories, all readable on white.
colour hue(double turns);

class document {
public:
    document(double width, double height);

    /// `<g attributes>` ... `</g>`; `attributes` is written as given (class, transform).
    void open_group(std::string_view attributes);
    void close_group();
    /// A symbol drawn later with `use`; its content is what is added until close_symbol().
    void open_symbol(std::string_view id);
    void close_symbol();
    void use(std::string_view id, point at);

    /// Elements take a `style` of presentation attributes written as given (fill, stroke) and
    /// an optional class, by which tests and style sheets find them.
    void rect(point at, double width, double height, std::string_view style, std::string_view css_class = {});
    void polygon(const std::vector<point>& corners, std::string_view style, std::string_view css_class = {});
    void circle(point centre, double radius, colour fill, std::string_view css_class = {});
    void text(point at, std::string_view content, std::string_view style);

    [[nodiscard]] std::string finish() const;

private:
    double width_, height_;
    std::string body_, defs_;
    std::string* out_ = &body_; // defs_ while a symbol is open
};

} // namespace nile::cli::svg
