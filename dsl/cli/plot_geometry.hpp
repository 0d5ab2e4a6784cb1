// nile plot's geometry: the domains a subspace's samples live in (1D strip, unit square, the disc
// [-1,1]² of the concentric map, the triangle of the Basu–Owen barycentrics) and, for a pixel of
// 2^m samples, the grid of elementary intervals they should fill evenly (paper §3.3: the order
// digits pick the major interval), with the cell of a point and each cell's outline.
#pragma once

#include "svg.hpp"

#include <cstddef>
#include <string_view>
#include <vector>

namespace nile::cli::plot {

enum class domain { strip, square, disc, triangle };

/// The domain of a 1D or 2D subspace whose element is `kind` (a catalogue name); 3D subspaces are
/// drawn as three square projections.
domain domain_of(std::string_view kind, std::size_t arity);

/// The cells a pixel's 2^m samples fill, one sample each for even m:
///  - strip: 2^m intervals;
///  - square: 2^k × 2^k squares, k = floor(m/2);
///  - disc: the square's cells carried by the concentric map (the disc element maps its square
///    base this way, element/disc.hpp), so a cell is a ring sector of equal area;
///  - triangle: the 4^k sub-triangles of Basu–Owen level k (element/triangle.hpp).
/// For odd m, two samples each: a 2D element's digits are base 4, and the last order bit picks
/// two of a square's four children that a base-4 scramble may place anywhere in it (not always
/// one half), so only the cells of level m − 1 are boxes that the samples fill evenly.
struct cell_grid {
    domain shape;
    unsigned columns, rows; // strip: 2^m × 1; triangle: the side's 2^k in both

    [[nodiscard]] std::size_t count() const noexcept;
};

cell_grid grid_of(domain shape, unsigned level);

/// The bounding box of a domain: [0,1]² but for the disc's [-1,1]².
struct box {
    double x0, y0, x1, y1;
};
box bounds_of(domain shape);

/// The cell a value lies in (strip: x alone), in [0, count()); a value on no cell's inside (the
/// border of the domain) is taken to the nearest cell.
std::size_t cell_of(const cell_grid& grid, svg::point value);

/// The outline of a cell in the domain's coordinates, counter-clockwise.
std::vector<svg::point> cell_outline(const cell_grid& grid, std::size_t cell);

} // namespace nile::cli::plot
