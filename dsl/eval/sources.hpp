// How the evaluation feeds a sampler to the simulator: the samplers under their evaluation names
// (NILE configurations built as spec text for the dynamic sampler, and the DESIGN §8 baselines),
// the dimension layout of a scene's subspaces, and one sample_source per kind of sampler.
//
// NILE configurations: `nile-E` nests element E into one SZ dimension per 2D square subspace (the
// paper's results name samplers by that element), 1D subspaces get `start1` (the paper: "NILE
// samplers use ... 1D StART for all 1D subspaces"), and disc / triangle subspaces get the `disc` and
// `triangle` elements. Every sampler lays the elements out by path vertex (layout_by_vertex): a
// NILE configuration one SZ dimension per element, a baseline one dimension per 1D element and an
// aligned pair per 2D one; the film is every sampler's own request.
#pragma once

#include "nile/baseline/by_name.hpp"
#include "nile/core/fixed_point.hpp"
#include "nile/element/catalogue.hpp"
#include "nile/sampler/dynamic_sampler.hpp"
#include "scene.hpp"
#include "simulator.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace nile::eval {

/// Whether a catalogue element makes a NILE configuration: it fills a 2D subspace of the unit
/// square and keeps static interval order (not the 1D elements, disc, triangle or sobol2).
constexpr bool fills_the_square(const spec::element_info& e) noexcept {
    return e.base == 4 && e.square && catalogue_rules::first_violation(e.name) == 0;
}

/// The elements of the NILE configurations, in the catalogue's order.
inline constexpr auto nile_elements = [] {
    constexpr auto count = static_cast<std::size_t>(
        std::count_if(catalogue_rules::elements.begin(), catalogue_rules::elements.end(), fills_the_square));
    std::array<std::string_view, count> names{};
    std::size_t k = 0;
    for (const spec::element_info& e : catalogue_rules::elements)
        if (fills_the_square(e)) names[k++] = e.name;
    return names;
}();

/// Every sampler the harness knows: nile-<element> and the baselines.
inline std::vector<std::string> sampler_names() {
    std::vector<std::string> out;
    for (auto e : nile_elements) out.push_back("nile-" + std::string{e});
    for (auto b : baseline_names) out.emplace_back(b);
    return out;
}

inline bool is_nile_config(std::string_view name) {
    return name.substr(0, 5) == "nile-";
}

/// One element of a scene's subspaces: array element `k` of subspace `subspace` (k = 0 for one
/// that is not an array).
struct element_ref {
    int subspace = 0, k = 0;
    friend bool operator==(const element_ref&, const element_ref&) = default;
};

/// The elements a path vertex couples, in layout order. Group 0 holds the camera ray's subspaces
/// (lens, time) and every light's sample at vertex 0; group v ≥ 1 holds bounce[v-1], the direction
/// that reached vertex v, then every light's sample at vertex v, whose shadow ray starts where that
/// bounce arrived (a scene without bounces has group 0 only).
inline std::vector<std::vector<element_ref>> vertex_groups(const scene& sc) {
    std::vector<std::vector<element_ref>> out(static_cast<std::size_t>(sc.vertices()));
    for (const int i : {sc.lens_subspace, sc.time_subspace})
        if (i >= 0) out[0].push_back({i, 0});
    for (std::size_t v = 0; v < out.size(); ++v) {
        if (v > 0) out[v].push_back({sc.bounce_subspace, static_cast<int>(v) - 1});
        for (const area_light& l : sc.lights) out[v].push_back({l.subspace, static_cast<int>(v)});
    }
    return out;
}

/// Where a sampler reads each element: first[subspace][k], its first dimension.
struct dimension_layout {
    std::vector<std::vector<int>> first;
    int dimensions = 0; // one past the last dimension used
};

/// The layout of every sampler, by path vertex (DESIGN §3 "Column sharing in SZ"): each vertex
/// group takes the next free aligned block of 2^j dimensions, the smallest that holds it, so the
/// elements one vertex couples share an aligned pair, quadruple or 16-tuple and never lie on
/// dimensions k and 16j + k (for a group of at most 16 dimensions). Inside a block the wider
/// elements come first, so that 2D requests stay on aligned pairs. `width(subspace)` is the
/// dimensions one element of that subspace takes: 1 or 2.
template <class Width>
dimension_layout layout_by_vertex(const scene& sc, Width width) {
    dimension_layout out;
    for (const subspace& s : sc.subspaces) out.first.emplace_back(static_cast<std::size_t>(s.count), 0);
    for (std::vector<element_ref> group : vertex_groups(sc)) {
        std::stable_sort(group.begin(), group.end(), [&](const element_ref& a, const element_ref& b) {
            return width(a.subspace) > width(b.subspace);
        });
        int size = 0;
        for (const element_ref& e : group) size += width(e.subspace);
        const int block = static_cast<int>(std::bit_ceil(static_cast<unsigned>(size)));
        int d = (out.dimensions + block - 1) / block * block;
        for (const element_ref& e : group) {
            out.first[static_cast<std::size_t>(e.subspace)][static_cast<std::size_t>(e.k)] = d;
            d += width(e.subspace);
        }
        out.dimensions = d;
    }
    return out;
}

/// The NILE layout: one SZ dimension per element, whatever its domain.
inline dimension_layout layout_for_nile(const scene& sc) {
    return layout_by_vertex(sc, [](int) { return 1; });
}

/// The dimensions a baseline reads for one element of subspace `subspace`: one for a 1D subspace,
/// an aligned pair for any other.
inline int baseline_width(const scene& sc, int subspace) {
    return sc.subspaces[static_cast<std::size_t>(subspace)].kind == domain::unit1 ? 1 : 2;
}

/// The baselines' layout: baseline_width dimensions per element.
inline dimension_layout layout_for_baselines(const scene& sc) {
    return layout_by_vertex(sc, [&sc](int i) { return baseline_width(sc, i); });
}

/// The subspace name of an element in the generated specs: the subspace's own name, and `NAME_k`
/// for element k of an array (the layout binds each element on its own; the spec language names
/// only whole arrays with brackets).
inline std::string element_label(const scene& sc, const element_ref& e) {
    const subspace& s = sc.subspaces[static_cast<std::size_t>(e.subspace)];
    return s.array ? s.name + "_" + std::to_string(e.k) : s.name;
}

/// The spec of NILE configuration `name` (e.g. "nile-cmj") for a scene, at design spp `spp`:
/// square subspaces get the configuration's element, `time` start1, `lens` and triangle lights
/// their own elements; one binding per element, in layout order.
inline std::string nile_spec_text(const scene& sc, std::string_view name, std::uint64_t spp) {
    const std::string element{name.substr(5)};
    const dimension_layout layout = layout_for_nile(sc);
    std::string text = "# " + std::string{name} + " for scene " + sc.name +
                       ", laid out by path vertex\nsampler eval {\n  spp " + std::to_string(spp) + ";\n";
    for (const std::vector<element_ref>& group : vertex_groups(sc))
        for (const element_ref& e : group) {
            const domain kind = sc.subspaces[static_cast<std::size_t>(e.subspace)].kind;
            const std::string bound = kind == domain::unit1      ? "start1"
                                      : kind == domain::disc     ? "disc"
                                      : kind == domain::triangle ? "triangle"
                                                                 : element;
            text += "  dim " +
                    std::to_string(layout.first[static_cast<std::size_t>(e.subspace)][static_cast<std::size_t>(e.k)]) +
                    " = " + bound + " as " + element_label(sc, e) + ";\n";
        }
    return text + "}\n";
}

/// A baseline sample as a sample_source.
template <class Baseline>
struct baseline_source {
    const Baseline* sampler;
    const dimension_layout* layout;
    const scene* sc;
    std::uint32_t x, y;
    std::uint64_t s;

    point2 film() const noexcept {
        const film_fixed f = sampler->film(x, y, s);
        return {to_unit_float(f.x), to_unit_float(f.y)};
    }
    point2 get(int subspace, int k) const noexcept {
        const auto i = static_cast<std::size_t>(subspace);
        const int d = layout->first[i][static_cast<std::size_t>(k)];
        if (baseline_width(*sc, subspace) == 1) return {to_unit_float(sampler->value(x, y, s, d)), 0};
        const point2 u{to_unit_float(sampler->value(x, y, s, d)), to_unit_float(sampler->value(x, y, s, d + 1))};
        switch (sc->subspaces[i].kind) {
        case domain::disc: return square_to_disc(u);
        case domain::triangle: return square_to_triangle(u);
        default: return u;
        }
    }
};

/// The entries of a dynamic sampler for a scene's elements: entries[subspace][k].
inline std::vector<std::vector<subspace_entry>> entries_for(const scene& sc, const sampler_plan& plan) {
    const std::vector<subspace_entry> all = list_subspaces(plan);
    std::vector<std::vector<subspace_entry>> out(sc.subspaces.size());
    for (std::size_t i = 0; i < sc.subspaces.size(); ++i)
        for (int k = 0; k < sc.subspaces[i].count; ++k) {
            const std::string label = element_label(sc, {static_cast<int>(i), k});
            for (const auto& e : all)
                if (e.label == label) out[i].push_back(e);
        }
    return out;
}

/// A dynamic (NILE) sampler's sample as a sample_source. Its disc and triangle subspaces come from
/// the disc and triangle elements, so values pass through in their own domain.
struct dynamic_source {
    dynamic_sampler::sample_handle sample;
    const std::vector<std::vector<subspace_entry>>* entries;

    point2 film() const noexcept {
        const value2 f = sample.film();
        return {f.x, f.y};
    }
    point2 get(int subspace, int k) const {
        const any_value v = sample.get((*entries)[static_cast<std::size_t>(subspace)][static_cast<std::size_t>(k)]);
        return std::visit(
            [](const auto& value) -> point2 {
                using T = std::decay_t<decltype(value)>;
                if constexpr (std::is_same_v<T, value1>)
                    return {value.x, 0};
                else
                    return {value.x, value.y};
            },
            v);
    }
};

} // namespace nile::eval
