// The simulator against analytic integrals, one per effect, and the rule that a scene's
// simulation asks the sampler for its effects' subspaces only.
#include "nile/baseline/independent.hpp"
#include "scene.hpp"
#include "simulator.hpp"
#include "sources.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace nile::eval;

scene parse(const std::string& text) {
    return parse_scene(text, "t.scene", "t");
}

/// Records every request; answers with a fixed value in the subspace's domain.
struct recording_source {
    explicit recording_source(const scene* s) : sc{s} {}
    const scene* sc;
    mutable int film_calls = 0;
    mutable std::vector<std::pair<int, int>> requests;
    point2 film() const {
        ++film_calls;
        return {0.3, 0.6};
    }
    point2 get(int subspace, int k) const {
        requests.emplace_back(subspace, k);
        return sc->subspaces[static_cast<std::size_t>(subspace)].kind == domain::triangle ? point2{0.2, 0.3}
                                                                                          : point2{0.4, 0.45};
    }
};

/// The mean radiance of pixel (0, 0) of a 1 × 1 image over `spp` independent samples.
double estimate(const scene& sc, std::uint64_t spp) {
    const nile::image img{1, 1};
    const nile::independent_baseline b{img, 12345};
    const dimension_layout layout = layout_for_baselines(sc);
    const camera cam{sc, 1, 1};
    double sum = 0;
    for (std::uint64_t s = 0; s < spp; ++s)
        sum += radiance(sc, cam, 0, 0, baseline_source<nile::independent_baseline>{&b, &layout, &sc, 0, 0, s});
    return sum / static_cast<double>(spp);
}

TEST(Simulator, ASceneWithoutEffectsRequestsNothing) {
    const scene sc = parse("camera 0 0 0  0 0 -1  40\nmaterial m emit 2\nsphere 0 0 -5 1 m\n");
    recording_source src{&sc};
    EXPECT_DOUBLE_EQ(radiance(sc, camera{sc, 1, 1}, 0, 0, src), 2.0);
    EXPECT_EQ(src.film_calls, 0);
    EXPECT_TRUE(src.requests.empty());
}

TEST(Simulator, OnlyTheDeclaredEffectsAreRequested) {
    // Lens only: the film and time are never asked for, the lens once per sample.
    const scene lens = parse("camera 0 0 0  0 0 -1  40\nmaterial m emit 1\nsphere 0 0 -5 1 m\nlens 0.1 5\n");
    recording_source a{&lens};
    (void)radiance(lens, camera{lens, 4, 4}, 1, 2, a);
    EXPECT_EQ(a.film_calls, 0);
    ASSERT_EQ(a.requests.size(), 1u);
    EXPECT_EQ(a.requests[0], std::make_pair(lens.lens_subspace, 0));

    // A deep diffuse box with one light: light[k] at each of the 9 vertices, bounce[k] for k < 8,
    // each exactly once, in path order; and nothing else.
    const scene deep =
        parse("camera 0 1 0.9  0 1 0  50\nmaterial w diffuse 0.7\n"
              "quad -1 0 -1  2 0 0  0 0 2  w\nquad -1 2 -1  0 0 2  2 0 0  w\nquad -1 0 -1  0 2 0  2 0 0  w\n"
              "quad -1 0 -1  0 0 2  0 2 0  w\nquad 1 0 -1  0 2 0  0 0 2  w\nquad -1 0 1  2 0 0  0 2 0  w\n"
              "light sun quad -0.2 1.99 -0.2  0.4 0 0  0 0 0.4  5\nfilm box\nbounces 8\n");
    recording_source b{&deep};
    (void)radiance(deep, camera{deep, 8, 8}, 3, 4, b);
    EXPECT_EQ(b.film_calls, 1);
    std::vector<std::pair<int, int>> expected;
    for (int k = 0; k <= 8; ++k) {
        expected.emplace_back(0, k);
        if (k < 8) expected.emplace_back(deep.bounce_subspace, k);
    }
    EXPECT_EQ(b.requests, expected);
}

TEST(Simulator, BaselinesReadOnlyTheLaidOutDimensions) {
    const scene sc = parse(
        "camera 0 0 0 0 0 -1 40\nmotion\nlens 0.1 4\nbounces 2\nmaterial m diffuse 0.5\nplane 0 0 -3 0 0 1 m\nsky 1\n");
    const dimension_layout layout = layout_for_baselines(sc);
    // lens on (0, 1), time on 2, bounce[0] on (4, 5), bounce[1] on (6, 7).
    EXPECT_EQ(layout.first, (std::vector<std::vector<int>>{{0}, {2}, {4, 6}}));
    EXPECT_EQ(layout.dimensions, 8);
    struct recording_baseline {
        mutable std::set<int> dims;
        mutable int films = 0;
        nile::film_fixed film(std::uint32_t, std::uint32_t, std::uint64_t) const {
            ++films;
            return {0, 0};
        }
        std::uint32_t value(std::uint32_t, std::uint32_t, std::uint64_t, int d) const {
            dims.insert(d);
            return 0x60000000u;
        }
    } rec;
    (void)radiance(sc, camera{sc, 2, 2}, 0, 0, baseline_source<recording_baseline>{&rec, &layout, &sc, 0, 0, 0});
    // The path escapes to the sky after its first bounce, so bounce[1] (6, 7) is never read, nor
    // the padding dimension 3, nor the film (the scene has no film effect).
    EXPECT_EQ(rec.films, 0);
    EXPECT_EQ(rec.dims, (std::set<int>{0, 1, 2, 4, 5}));
}

/// The form factor from a point (normal +y) at the origin to a polygon: Lambert's formula.
double polygon_form_factor(const std::vector<vec3>& poly) {
    double sum = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const vec3 a = normalize(poly[i]), b = normalize(poly[(i + 1) % poly.size()]);
        const vec3 c = cross(a, b);
        sum += std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * c.y / length(c);
    }
    return std::abs(sum) / (2 * std::numbers::pi);
}

TEST(SimulatorAnalytic, QuadAndTriangleLightsGiveTheFormFactor) {
    // The camera looks straight down at the floor point (0, 0, 0); an unoccluded light above it.
    const std::string base = "camera 0 0.5 0  0 0 0  10\nmaterial floor diffuse 0.8\nplane 0 0 0  0 1 0  floor\n";
    const scene quad = parse(base + "light q quad -0.3 1 -0.6  1 0 0  0 0 0.9  3\n");
    const double fq = polygon_form_factor({{-0.3, 1, -0.6}, {0.7, 1, -0.6}, {0.7, 1, 0.3}, {-0.3, 1, 0.3}});
    EXPECT_NEAR(estimate(quad, 1 << 16), 0.8 * 3 * fq, 0.005 * 0.8 * 3 * fq);

    const scene tri = parse(base + "light t triangle -0.2 1 -0.4  0.9 1 -0.4  0.1 1 0.8  2\n");
    const double ft = polygon_form_factor({{-0.2, 1, -0.4}, {0.9, 1, -0.4}, {0.1, 1, 0.8}});
    EXPECT_NEAR(estimate(tri, 1 << 16), 0.8 * 2 * ft, 0.005 * 0.8 * 2 * ft);
}

TEST(SimulatorAnalytic, BoxFilterIntegratesAnEdgeOverThePixel) {
    // fov 90 on a 1 × 1 image: film x maps to sx = 2 fx - 1, and the emitter covers sx >= 0.25.
    const scene sc =
        parse("camera 0 0 0  0 0 -1  90\nmaterial e emit 1\nquad 0.25 -10 -1  10 0 0  0 20 0  e\nfilm box\n");
    EXPECT_NEAR(estimate(sc, 1 << 14), 0.375, 0.01);
    recording_source src{&sc};
    EXPECT_DOUBLE_EQ(radiance(sc, camera{sc, 1, 1}, 0, 0, src), 0.0); // film x = 0.3: sx = -0.4
    EXPECT_EQ(src.film_calls, 1);
}

TEST(SimulatorAnalytic, ThinLensBlursAnEdgeByTheCircleOfConfusion) {
    // Lens radius 0.2 focused at 2; an emitter edge at x = -0.1 on the plane z = -4. A lens point
    // (lx, ly) reaches x = -0.2 lx there, so the lit part is lx <= 0.5 of the unit disc.
    const scene sc =
        parse("camera 0 0 0  0 0 -1  40\nmaterial e emit 1\nquad -0.1 -10 -4  10 0 0  0 20 0  e\nlens 0.2 2\n");
    const double c = 0.5;
    const double expected = 1 - (std::acos(c) - c * std::sqrt(1 - c * c)) / std::numbers::pi;
    EXPECT_NEAR(estimate(sc, 1 << 14), expected, 0.01);
}

TEST(SimulatorAnalytic, MotionBlurIsTheFractionOfTheShutter) {
    // A unit-radiance sphere of radius 0.5 crosses the pixel's ray with speed 2: covered for half
    // the shutter.
    const scene sc = parse("camera 0 0 0  0 0 -1  40\nmaterial e emit 1\nsphere 0 0 -5 0.5 e velocity 2 0 0\nmotion\n");
    EXPECT_NEAR(estimate(sc, 1 << 14), 0.5, 0.01);
}

TEST(SimulatorAnalytic, DiffuseAndGlossyBouncesUnderAUniformSky) {
    // Looking straight down at a plane under sky 1: one diffuse bounce returns the albedo exactly
    // (every cosine direction escapes); with no bounce the plane is black.
    const std::string base = "camera 0 1 0  0 0 0  10\nsky 1\n";
    EXPECT_NEAR(estimate(parse(base + "material d diffuse 0.6\nplane 0 0 0 0 1 0 d\nbounces 1\n"), 64), 0.6, 1e-12);
    EXPECT_DOUBLE_EQ(estimate(parse(base + "material d diffuse 0.6\nplane 0 0 0 0 1 0 d\n"), 64), 0.0);
    // A Phong lobe around the normal: the weight's mean is the albedo, E[(n+2)/(n+1) cos] = 1.
    EXPECT_NEAR(estimate(parse(base + "material g glossy 0.7 10\nplane 0 0 0 0 1 0 g\nbounces 1\n"), 1 << 14), 0.7,
                0.005);
    // Two facing planes (a furnace without an exit) of albedo 0.5 and emission from neither: 0.
    EXPECT_DOUBLE_EQ(
        estimate(parse(base + "material d diffuse 0.5\nplane 0 0 0 0 1 0 d\nplane 0 2 0 0 -1 0 d\nbounces 8\n"), 16),
        0.0);
}

TEST(Simulator, CheckerCellsPastEveryIntegerTypeStillHaveAColour) {
    // A cell size of 1e-300 numbers the cells beyond 2^63: the cell index must not go through an
    // integer (undefined behaviour, caught by the sanitizer run). Past 2^53 every double is even.
    material m;
    m.kind = material_kind::checker;
    m.albedo = 0.8;
    m.albedo2 = 0.2;
    m.size = 1e-300;
    EXPECT_EQ(albedo_at(m, {0.5, 0.25, -0.75}), 0.8);
    m.size = 1;
    EXPECT_EQ(albedo_at(m, {1e300, -1e300, 1.5}), 0.2);
    EXPECT_EQ(albedo_at(m, {-0.5, 0.5, 0.5}), 0.2);
    EXPECT_EQ(albedo_at(m, {0.5, 0.5, 0.5}), 0.8);
}

TEST(Sources, EverySamplerIsNamed) {
    EXPECT_EQ(sampler_names().size(), 13u);
    EXPECT_EQ(sampler_names().front(), "nile-start");
}

} // namespace
