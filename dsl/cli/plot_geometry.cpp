// nile plot's domains and cells (plot_geometry.hpp).
#include "plot_geometry.hpp"

#include "nile/element/disc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace nile::cli::plot {

namespace {

/// floor(v · n) in [0, n): a value on the upper border belongs to the last cell.
unsigned slot(double v, unsigned n) {
    const double at = std::floor(v * n);
    return at <= 0 ? 0u : at >= n ? n - 1 : static_cast<unsigned>(at);
}

/// The first cell of row j of a triangle of side n: rows below it hold 2(n - r) - 1 cells each.
std::size_t triangle_row_start(std::size_t n, std::size_t j) {
    return 2 * n * j - j * j;
}

/// The square point the concentric map sends to `p` (element/disc.hpp's map undone in floats):
/// the larger of |x|, |y| came from the radius max(|a|, |b|), the angle from the smaller's ratio.
svg::point square_of_disc(svg::point p) {
    const double r = std::hypot(p.x, p.y);
    double a = 0, b = 0;
    if (std::abs(p.x) >= std::abs(p.y)) {
        a = std::copysign(r, p.x);
        b = p.x == 0 ? 0 : a * std::atan(p.y / p.x) / (std::numbers::pi / 4);
    } else {
        b = std::copysign(r, p.y);
        a = b * std::atan(p.x / p.y) / (std::numbers::pi / 4);
    }
    return {(a + 1) / 2, (b + 1) / 2};
}

/// The disc point of square point `p` by the element's own map, so the cells drawn are exactly
/// the images of the square's cells.
svg::point disc_of_square(svg::point p) {
    const auto fixed = [](double u) {
        return static_cast<std::uint32_t>(std::clamp(std::ldexp(u, 32), 0.0, 4294967295.0));
    };
    const value2 v = element::concentric_disc({fixed(p.x), fixed(p.y)});
    return {v.x, v.y};
}

} // namespace

domain domain_of(std::string_view kind, std::size_t arity) {
    if (arity == 1) return domain::strip;
    if (kind == "disc") return domain::disc;
    if (kind == "triangle") return domain::triangle;
    return domain::square;
}

std::size_t cell_grid::count() const noexcept {
    return std::size_t{columns} * rows;
}

cell_grid grid_of(domain shape, unsigned level) {
    if (shape == domain::strip) return {shape, 1u << level, 1};
    return {shape, 1u << (level / 2), 1u << (level / 2)};
}

box bounds_of(domain shape) {
    return shape == domain::disc ? box{-1, -1, 1, 1} : box{0, 0, 1, 1};
}

std::size_t cell_of(const cell_grid& grid, svg::point value) {
    switch (grid.shape) {
    case domain::strip: return slot(value.x, grid.columns);
    case domain::triangle: {
        const unsigned n = grid.columns;
        const unsigned i = slot(value.x, n), j = std::min(slot(value.y, n), n - 1 - i);
        // Inside the square cell (i, j), the upper triangle is where the fractions add up past 1;
        // the row's last square holds only the lower one.
        const bool upper = i + j + 1 < n && value.x * n - i + value.y * n - j >= 1;
        return triangle_row_start(n, j) + 2 * i + (upper ? 1 : 0);
    }
    case domain::disc: return cell_of({domain::square, grid.columns, grid.rows}, square_of_disc(value));
    case domain::square: break;
    }
    return std::size_t{slot(value.y, grid.rows)} * grid.columns + slot(value.x, grid.columns);
}

std::vector<svg::point> cell_outline(const cell_grid& grid, std::size_t cell) {
    if (grid.shape == domain::triangle) {
        const std::size_t n = grid.columns;
        std::size_t j = 0;
        while (triangle_row_start(n, j + 1) <= cell) ++j;
        const std::size_t i = (cell - triangle_row_start(n, j)) / 2;
        const bool upper = (cell - triangle_row_start(n, j)) % 2 == 1;
        const double s = 1.0 / static_cast<double>(n), x = static_cast<double>(i) * s, y = static_cast<double>(j) * s;
        if (upper) return {{x + s, y}, {x + s, y + s}, {x, y + s}};
        return {{x, y}, {x + s, y}, {x, y + s}};
    }
    const unsigned rows = grid.shape == domain::strip ? 1 : grid.rows;
    const double w = 1.0 / grid.columns, h = 1.0 / rows;
    const double x = static_cast<double>(cell % grid.columns) * w, y = static_cast<double>(cell / grid.columns) * h;
    const std::vector<svg::point> corners{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
    if (grid.shape != domain::disc) return corners;
    // The concentric map bends the cell's sides into arcs and spirals: follow each side in steps.
    constexpr int steps = 8;
    std::vector<svg::point> outline;
    for (std::size_t side = 0; side < corners.size(); ++side) {
        const svg::point from = corners[side], to = corners[(side + 1) % corners.size()];
        for (int k = 0; k < steps; ++k) {
            const double t = static_cast<double>(k) / steps;
            outline.push_back(disc_of_square({from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)}));
        }
    }
    return outline;
}

} // namespace nile::cli::plot
