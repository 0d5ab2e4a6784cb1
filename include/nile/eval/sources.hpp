// How the evaluation feeds a sampler to the simulator: the samplers under their evaluation names
// (NILE configurations built as spec text for the dynamic sampler, and the DESIGN §8 baselines),
// the dimension layout of a scene's subspaces, and one sample_source per kind of sampler.
//
// NILE configurations: `nile-E` nests element E into one SZ dimension per 2D square subspace (the
// paper's results name samplers by that element), 1D subspaces get `start1` (the paper: "NILE
// samplers use ... 1D StART for all 1D subspaces"), and disc / triangle subspaces get the `disc` and
// `triangle` elements. Subspaces take consecutive SZ dimensions in the scene's order, arrays bound
// with `dims a..b`. Baselines take the same subspaces in the same order, a 2D one on an aligned
// pair of dimensions and a 1D one on one dimension; the film is every sampler's own request.
#pragma once

#include "nile/baseline/by_name.hpp"
#include "nile/core/fixed_point.hpp"
#include "nile/eval/scene.hpp"
#include "nile/eval/simulator.hpp"
#include "nile/sampler/dynamic_sampler.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace nile::eval {

/// The elements of the NILE configurations, in the paper's order.
inline constexpr std::array<std::string_view, 6> nile_elements{"start", "jg", "cmj", "bn", "o2", "whitenet"};

/// Every sampler the harness knows: nile-<element> and the baselines.
inline std::vector<std::string> sampler_names() {
    std::vector<std::string> out;
    for (auto e : nile_elements) out.push_back("nile-" + std::string{e});
    for (auto b : baseline_names) out.emplace_back(b);
    return out;
}

inline bool is_nile_config(std::string_view name) { return name.substr(0, 5) == "nile-"; }

/// The spec of NILE configuration `name` (e.g. "nile-cmj") for a scene, at design spp `spp`.
inline std::string nile_spec_text(const scene& sc, std::string_view name, std::uint64_t spp) {
    const std::string element{name.substr(5)};
    std::string text = "# " + std::string{name} + " for scene " + sc.name + "\nsampler eval {\n  spp " + std::to_string(spp) + ";\n";
    int d = 0;
    for (const subspace& s : sc.subspaces) {
        std::string e = s.kind == domain::unit1 ? "start1" : s.kind == domain::disc ? "disc" : s.kind == domain::triangle ? "triangle" : element;
        if (s.array)
            text += "  dims " + std::to_string(d) + ".." + std::to_string(d + s.count - 1) + " = " + e + " as " + s.name + ";\n";
        else
            text += "  dim " + std::to_string(d) + " = " + e + " as " + s.name + ";\n";
        d += s.count;
    }
    return text + "}\n";
}

/// Where a baseline reads each subspace: its first dimension, 1 or 2 dimensions per entry.
struct baseline_layout {
    std::vector<int> first, width;
    int dimensions = 0;
};

inline baseline_layout layout_for_baselines(const scene& sc) {
    baseline_layout out;
    int d = 0;
    for (const subspace& s : sc.subspaces) {
        const int w = s.kind == domain::unit1 ? 1 : 2;
        if (w == 2 && (d & 1)) ++d; // 2D requests sit on aligned pairs
        out.first.push_back(d);
        out.width.push_back(w);
        d += w * s.count;
    }
    out.dimensions = d;
    return out;
}

/// A baseline sample as a sample_source.
template <class Baseline>
struct baseline_source {
    const Baseline* sampler;
    const baseline_layout* layout;
    const scene* sc;
    std::uint32_t x, y;
    std::uint64_t s;

    point2 film() const noexcept {
        const film_fixed f = sampler->film(x, y, s);
        return {to_unit_float(f.x), to_unit_float(f.y)};
    }
    point2 get(int subspace, int k) const noexcept {
        const auto i = static_cast<std::size_t>(subspace);
        const int d = layout->first[i] + layout->width[i] * k;
        if (layout->width[i] == 1) return {to_unit_float(sampler->value(x, y, s, d)), 0};
        const point2 u{to_unit_float(sampler->value(x, y, s, d)), to_unit_float(sampler->value(x, y, s, d + 1))};
        switch (sc->subspaces[i].kind) {
        case domain::disc: return square_to_disc(u);
        case domain::triangle: return square_to_triangle(u);
        default: return u;
        }
    }
};

/// The entries of a dynamic sampler for a scene's subspaces: entries[subspace][k].
inline std::vector<std::vector<subspace_entry>> entries_for(const scene& sc, const spec::spec_ast& ast) {
    const std::vector<subspace_entry> all = list_subspaces(ast);
    std::vector<std::vector<subspace_entry>> out;
    for (const subspace& s : sc.subspaces) {
        std::vector<subspace_entry> row;
        for (int k = 0; k < s.count; ++k) {
            const std::string label = s.array ? s.name + "[" + std::to_string(k) + "]" : s.name;
            for (const auto& e : all)
                if (e.label == label) row.push_back(e);
        }
        out.push_back(std::move(row));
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
        return std::visit([](const auto& value) -> point2 {
            using T = std::decay_t<decltype(value)>;
            if constexpr (std::is_same_v<T, value1>) return {value.x, 0};
            else return {value.x, value.y};
        }, v);
    }
};

} // namespace nile::eval
