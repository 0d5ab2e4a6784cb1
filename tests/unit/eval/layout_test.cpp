// The evaluation's layout by path vertex (eval/sources.hpp) on every built-in scene: the elements
// one vertex couples share one aligned block, and no pair of them is one that `nile check --lint`
// lists, in the generated NILE specs and in zsz's dimensions.
#include "nile/core/gf2_pair_t_value.hpp"
#include "nile/load.hpp"
#include "nile/runtime/spec_lint.hpp"
#include "nile/sequence/sz.hpp"
#include "scene.hpp"
#include "sources.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace nile::eval;

/// The built-in scenes: the files `nile eval` compiles in.
std::vector<scene> built_in_scenes() {
    std::vector<scene> out;
    for (const auto& entry :
         std::filesystem::directory_iterator{std::filesystem::path{NILE_SOURCE_DIR} / "examples" / "scenes"}) {
        std::ifstream in{entry.path()};
        const std::string text{std::istreambuf_iterator<char>{in}, {}};
        out.push_back(parse_scene(text, entry.path().string(), entry.path().stem().string()));
    }
    return out;
}

/// The dimensions each element of a group takes under `layout` (`width` per subspace).
template <class Width>
std::vector<std::vector<int>> group_dimensions(const dimension_layout& layout, const std::vector<element_ref>& group,
                                               Width width) {
    std::vector<std::vector<int>> out;
    for (const element_ref& e : group) {
        const int first = layout.first[static_cast<std::size_t>(e.subspace)][static_cast<std::size_t>(e.k)];
        out.push_back(width(e.subspace) == 1 ? std::vector<int>{first} : std::vector<int>{first, first + 1});
    }
    return out;
}

/// Every dimension of a group lies in one aligned block of at most 16 dimensions, the smallest
/// power of two that holds the group.
void expect_one_aligned_block(const std::vector<std::vector<int>>& dims, const std::string& what) {
    std::set<int> all;
    for (const auto& d : dims) all.insert(d.begin(), d.end());
    if (all.empty()) return; // a scene with neither lens, time nor lights has nothing at vertex 0
    const int block = static_cast<int>(std::bit_ceil(all.size()));
    ASSERT_LE(block, 16) << what;
    EXPECT_EQ(*all.begin() / block, *all.rbegin() / block)
        << what << ": dimensions " << *all.begin() << " .. " << *all.rbegin();
}

TEST(VertexLayout, GroupsHoldEachElementOnce) {
    const scene sc =
        parse_scene("camera 0 0 0 0 0 -1 40\nmotion\nlens 0.1 4\nlight k triangle 0 2 0 1 2 0 0 2 1 1\nbounces 2\n",
                    "t.scene", "t");
    // lens 0, time 1, k 2, bounce 3: vertex 0 = lens, time, k[0]; vertex v = bounce[v-1], k[v].
    const std::vector<std::vector<element_ref>> expected{{{0, 0}, {1, 0}, {2, 0}}, {{3, 0}, {2, 1}}, {{3, 1}, {2, 2}}};
    EXPECT_EQ(vertex_groups(sc), expected);
}

TEST(VertexLayout, NileSpecsBindOneDimensionPerElementByVertex) {
    const scene sc =
        parse_scene("camera 0 0 0 0 0 -1 40\nmotion\nlens 0.1 4\nlight k triangle 0 2 0 1 2 0 0 2 1 1\nbounces 2\n",
                    "t.scene", "t");
    // Vertex 0 fills quadruple 0 (dimension 3 unused); each later vertex an aligned pair.
    EXPECT_EQ(nile_spec_text(sc, "nile-cmj", 64),
              "# nile-cmj for scene t, laid out by path vertex\nsampler eval {\n  spp 64;\n  dim 0 = disc as lens;\n"
              "  dim 1 = start1 as time;\n  dim 2 = triangle as k_0;\n  dim 4 = cmj as bounce_0;\n  dim 5 = triangle "
              "as k_1;\n"
              "  dim 6 = cmj as bounce_1;\n  dim 7 = triangle as k_2;\n}\n");
}

TEST(VertexLayout, BaselinesPutTwoDimensionalElementsOnAlignedPairs) {
    const scene sc = parse_scene(
        "camera 0 0 0 0 0 -1 40\nmotion\nlens 0.1 4\nlight k quad 0 2 0 1 0 0 0 0 1 1\nbounces 1\n", "t.scene", "t");
    // Vertex 0 (lens 2, time 1, k[0] 2) in block 0..7, wider first: lens (0, 1), k[0] (2, 3), time 4;
    // vertex 1 (bounce[0], k[1]) in the next quadruple.
    const dimension_layout layout = layout_for_baselines(sc);
    EXPECT_EQ(layout.first, (std::vector<std::vector<int>>{{0}, {4}, {2, 10}, {8}}));
    EXPECT_EQ(layout.dimensions, 12);
}

// In every built-in scene, for every NILE configuration at 16 and 1024 spp: each vertex group's
// SZ dimensions lie in one aligned block, and no warning of the lint names two subspaces of one group.
TEST(VertexLayout, NileSpecsOfEveryBuiltInSceneKeepCoupledElementsOffListedPairs) {
    for (const scene& sc : built_in_scenes()) {
        const dimension_layout layout = layout_for_nile(sc);
        for (const auto& group : vertex_groups(sc))
            expect_one_aligned_block(group_dimensions(layout, group, [](int) { return 1; }), sc.name);
        for (const auto& name : sampler_names()) {
            if (!is_nile_config(name)) continue;
            for (const std::uint64_t spp : {16u, 1024u}) {
                const nile::dynamic_spec spec = nile::load_text(nile_spec_text(sc, name, spp), sc.name + ".nile");
                const std::vector<nile::runtime::lint_warning> warnings = nile::runtime::lint_spec(spec.ast());
                for (const auto& group : vertex_groups(sc)) {
                    std::set<std::string> labels;
                    for (const element_ref& e : group) labels.insert(element_label(sc, e));
                    for (const auto& w : warnings)
                        EXPECT_FALSE(labels.count(w.lower) && labels.count(w.higher))
                            << sc.name << " " << name << ": " << w.message;
                }
            }
        }
    }
}

// zsz reads SZ dimensions directly (two per 2D element): the same rule on its layout.
TEST(VertexLayout, ZszKeepsCoupledElementsOffListedPairsInEveryBuiltInScene) {
    int pairs_checked = 0;
    for (const scene& sc : built_in_scenes()) {
        const auto width = [&sc](int i) { return baseline_width(sc, i); };
        const dimension_layout layout = layout_for_baselines(sc);
        for (const auto& group : vertex_groups(sc)) {
            const std::vector<std::vector<int>> dims = group_dimensions(layout, group, width);
            expect_one_aligned_block(dims, sc.name);
            for (std::size_t i = 0; i < dims.size(); ++i)
                for (std::size_t j = i + 1; j < dims.size(); ++j)
                    for (const int a : dims[i])
                        for (const int b : dims[j])
                            for (const int m : {8, 10}) {
                                ++pairs_checked;
                                EXPECT_FALSE(nile::runtime::poor_pair(
                                    nile::gf2_pair_t_value(nile::sz_matrix(a), nile::sz_matrix(b), m), m))
                                    << sc.name << ": SZ dimensions " << a << " and " << b << " at m = " << m;
                            }
        }
    }
    EXPECT_GT(pairs_checked, 100);
}

} // namespace
