// The test integrands of docs/CHOOSING.md: on each element domain (the unit square, the triangle
// of barycentrics (b0, b1), the unit disc) a smooth one, a discontinuous one and a light-like one,
// each with its exact integral in closed form, so an error is measured against the truth and not
// against a reference that has noise of its own.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string_view>
#include <vector>

namespace nile::choosing {

enum class domain { square, triangle, disc };

struct point {
    double x, y;
};

/// A function on a domain and its integral over that domain (the sum of f over samples uniform
/// on the domain, divided by their count, estimates integral / area).
struct integrand {
    std::string_view name;        // "smooth", "discontinuous", "light"
    std::string_view description; // the formula, for the docs and the plots
    double (*f)(point);
    double integral;
};

inline constexpr double area(domain d) {
    return d == domain::square ? 1.0 : d == domain::triangle ? 0.5 : std::numbers::pi;
}

/// The area of the convex polygon `p` (counter-clockwise) on the side n·x <= c of a line: the
/// polygon clipped to the half-plane (one pass of Sutherland–Hodgman), then the shoelace formula.
template <std::size_t N>
double area_below_line(const std::array<point, N>& p, point n, double c) {
    std::vector<point> clipped;
    for (std::size_t i = 0; i < N; ++i) {
        const point a = p[i], b = p[(i + 1) % N];
        const double da = n.x * a.x + n.y * a.y - c, db = n.x * b.x + n.y * b.y - c;
        if (da <= 0) clipped.push_back(a);
        if ((da < 0) != (db < 0) && da != db) {
            const double t = da / (da - db);
            clipped.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
        }
    }
    double twice = 0;
    for (std::size_t i = 0; i < clipped.size(); ++i) {
        const point a = clipped[i], b = clipped[(i + 1) % clipped.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return twice / 2;
}

// The discontinuous integrands cut their domain along a line at 1 radian (an irrational slope,
// so no grid or net row lines up with the edge) through a point near the domain's middle.
inline constexpr double edge_angle = 1.0;
inline const point edge_normal{std::cos(edge_angle), std::sin(edge_angle)};

inline bool below_edge(point p, point through) {
    return edge_normal.x * (p.x - through.x) + edge_normal.y * (p.y - through.y) <= 0;
}

inline double edge_offset(point through) {
    return edge_normal.x * through.x + edge_normal.y * through.y;
}

// The light-like integrands are a small disc of value 1, about 3 % of the domain's area, inside it:
// what an area light is to a direction or point sample (most samples miss, the hits are all-or-nothing).
inline bool inside_disc(point p, point centre, double radius) {
    return (p.x - centre.x) * (p.x - centre.x) + (p.y - centre.y) * (p.y - centre.y) <= radius * radius;
}

// The smooth integrands are exp(a·x + b·y), one exponential in every domain, whose integrals have
// closed forms on all three.
inline constexpr double smooth_a = 1.7, smooth_b = -1.1;

inline double smooth(point p) {
    return std::exp(smooth_a * p.x + smooth_b * p.y);
}

namespace square {
inline const point edge_through{0.52, 0.47};
inline const point light_centre{0.71, 0.27};
inline constexpr double light_radius = 0.1;
} // namespace square

namespace triangle {
inline const point edge_through{0.3, 0.35};
inline const point light_centre{0.3, 0.25};
inline constexpr double light_radius = 0.07;
} // namespace triangle

namespace disc {
inline const point edge_through{0.1, -0.05};
inline const point light_centre{0.35, -0.3};
inline constexpr double light_radius = 0.18;
} // namespace disc

/// The three integrands of domain `d`: smooth, discontinuous, light.
inline std::array<integrand, 3> integrands(domain d) {
    constexpr double a = smooth_a, b = smooth_b;
    constexpr std::string_view smooth_text = "exp(1.7x - 1.1y)";
    constexpr std::string_view edge_text = "1 below a line at 1 radian";
    switch (d) {
    case domain::square:
        return {{{"smooth", smooth_text, smooth, (std::exp(a) - 1) / a * (std::exp(b) - 1) / b},
                 {"discontinuous", edge_text, [](point p) { return below_edge(p, square::edge_through) ? 1.0 : 0.0; },
                  area_below_line(std::array<point, 4>{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, edge_normal,
                                  edge_offset(square::edge_through))},
                 {"light", "1 in a disc of radius 0.1",
                  [](point p) { return inside_disc(p, square::light_centre, square::light_radius) ? 1.0 : 0.0; },
                  std::numbers::pi * square::light_radius * square::light_radius}}};
    case domain::triangle:
        // The integral of exp(a·x + b·y) over x, y >= 0, x + y <= 1: inner integral over y, then x.
        return {{{"smooth", smooth_text, smooth,
                  (std::exp(b) * (std::exp(a - b) - 1) / (a - b) - (std::exp(a) - 1) / a) / b},
                 {"discontinuous", edge_text, [](point p) { return below_edge(p, triangle::edge_through) ? 1.0 : 0.0; },
                  area_below_line(std::array<point, 3>{{{0, 0}, {1, 0}, {0, 1}}}, edge_normal,
                                  edge_offset(triangle::edge_through))},
                 {"light", "1 in a disc of radius 0.07",
                  [](point p) { return inside_disc(p, triangle::light_centre, triangle::light_radius) ? 1.0 : 0.0; },
                  std::numbers::pi * triangle::light_radius * triangle::light_radius}}};
    case domain::disc: break;
    }
    // Over the unit disc exp(k·x) integrates to 2π I1(|k|) / |k|; the part of the disc with
    // n·x <= c is the disc less the circular segment beyond the line, acos(c) − c·sqrt(1 − c²).
    const double k = std::hypot(a, b), c = edge_offset(disc::edge_through);
    return {{{"smooth", smooth_text, smooth, 2 * std::numbers::pi * std::cyl_bessel_i(1.0, k) / k},
             {"discontinuous", edge_text, [](point p) { return below_edge(p, disc::edge_through) ? 1.0 : 0.0; },
              std::numbers::pi - (std::acos(c) - c * std::sqrt(1 - c * c))},
             {"light", "1 in a disc of radius 0.18",
              [](point p) { return inside_disc(p, disc::light_centre, disc::light_radius) ? 1.0 : 0.0; },
              std::numbers::pi * disc::light_radius * disc::light_radius}}};
}

} // namespace nile::choosing
