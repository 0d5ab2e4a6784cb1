// The samples a sampler hands to an image, collected once per configuration so that property
// tests can regroup them by pixel, aligned block and film cell. Works with any sampler that has
// the DESIGN §7 handles (the typed one and the dynamic one): everything goes through
// sample_handle::get(subspace_entry), film() and index().
#pragma once

#include "nile/sampler/dynamic_sampler.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace nile::test {

/// Samples [first, first + per_pixel) of every pixel of an image: film, composite index and the
/// value of every subspace, stored pixel-major (scanline order) so a pixel's samples are contiguous.
struct sample_table {
    std::uint32_t width = 0, height = 0;
    std::uint64_t per_pixel = 0;
    std::vector<subspace_entry> subspaces;
    std::vector<value2> film;
    std::vector<std::uint64_t> index;
    std::vector<std::vector<any_value>> values; // [subspace][row]

    std::size_t row(std::uint32_t x, std::uint32_t y, std::uint64_t s) const {
        return (std::size_t{y} * width + x) * per_pixel + s;
    }

    /// The column of the subspace labelled `label` (`glossy[2]` for an array element).
    std::size_t column(std::string_view label) const {
        for (std::size_t i = 0; i < subspaces.size(); ++i)
            if (subspaces[i].label == label) return i;
        throw std::invalid_argument("no subspace " + std::string{label} + " in the sample table");
    }
};

template <class Sampler>
sample_table collect_samples(const Sampler& sampler, std::vector<subspace_entry> subspaces, std::uint64_t first = 0) {
    sample_table t;
    t.width = sampler.frame().width;
    t.height = sampler.frame().height;
    t.per_pixel = sampler.spp();
    t.subspaces = std::move(subspaces);
    t.values.resize(t.subspaces.size());
    for (std::uint32_t y = 0; y < t.height; ++y)
        for (std::uint32_t x = 0; x < t.width; ++x) {
            const auto px = sampler.pixel(x, y);
            for (std::uint64_t s = first; s < first + t.per_pixel; ++s) {
                const auto smp = px.sample(s);
                t.film.push_back(smp.film());
                t.index.push_back(smp.index());
                for (std::size_t i = 0; i < t.subspaces.size(); ++i) t.values[i].push_back(smp.get(t.subspaces[i]));
            }
        }
    return t;
}

/// The rows of every sample of the side × side pixel block at (x0, y0).
inline std::vector<std::size_t> block_rows(const sample_table& t, std::uint32_t x0, std::uint32_t y0,
                                           std::uint32_t side) {
    std::vector<std::size_t> rows;
    for (std::uint32_t y = y0; y < y0 + side; ++y)
        for (std::uint32_t x = x0; x < x0 + side; ++x)
            for (std::uint64_t s = 0; s < t.per_pixel; ++s) rows.push_back(t.row(x, y, s));
    return rows;
}

/// The first aligned side × side block of the image (rows of blocks in scanline order) whose
/// samples `failure(rows)` rejects, as "block S×S at (X, Y): why"; "" when every block passes.
template <class Failure>
std::string first_failing_block(const sample_table& t, std::uint32_t side, Failure&& failure) {
    for (std::uint32_t y0 = 0; y0 + side <= t.height; y0 += side)
        for (std::uint32_t x0 = 0; x0 + side <= t.width; x0 += side)
            if (std::string why = failure(block_rows(t, x0, y0, side)); !why.empty())
                return "block " + std::to_string(side) + "x" + std::to_string(side) + " at (" + std::to_string(x0) +
                       ", " + std::to_string(y0) + "): " + why;
    return "";
}

} // namespace nile::test
