// The scene format (docs/SCENES.md): what each effect requests, and errors at FILE:LINE:COL.
#include "scene.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace nile::eval;

constexpr const char* camera_line = "camera 0 1 5  0 1 0  40\n";

scene parse(const std::string& text) {
    return parse_scene(text, "t.scene", "t");
}

/// The message of the scene_error that parsing `text` throws ("" when it parses).
std::string error_of(const std::string& text) {
    try {
        (void)parse(text);
    } catch (const scene_error& e) {
        return e.what();
    }
    return "";
}

TEST(Scene, NoEffectsRequestNoSubspaces) {
    const scene sc = parse(std::string{camera_line} + "material m emit 1\nsphere 0 1 0 0.5 m\n");
    EXPECT_TRUE(sc.subspaces.empty());
    EXPECT_EQ(sc.film, film_filter::none);
    EXPECT_EQ(sc.vertices(), 1);
    EXPECT_EQ(sc.name, "t");
}

TEST(Scene, EachEffectRequestsItsSubspacesInLayoutOrder) {
    const scene sc = parse(std::string{"scene combo # a name\n"} + camera_line +
                           "bounces 3\nfilm tent\nlight key quad 0 2 0  1 0 0  0 0 1  4\n"
                           "light fill triangle 0 2 0  1 2 0  0 2 1  2\nmotion\nlens 0.1 4\n");
    EXPECT_EQ(sc.name, "combo");
    EXPECT_EQ(sc.film, film_filter::tent);
    ASSERT_EQ(sc.subspaces.size(), 5u);
    EXPECT_EQ(sc.subspaces[0].name, "lens");
    EXPECT_EQ(sc.subspaces[0].kind, domain::disc);
    EXPECT_EQ(sc.subspaces[1].name, "time");
    EXPECT_EQ(sc.subspaces[1].kind, domain::unit1);
    EXPECT_EQ(sc.subspaces[2].name, "key");
    EXPECT_EQ(sc.subspaces[2].kind, domain::square);
    EXPECT_EQ(sc.subspaces[3].name, "fill");
    EXPECT_EQ(sc.subspaces[3].kind, domain::triangle);
    // One light sample per vertex (1 + bounces), one scattering direction per bounce.
    EXPECT_TRUE(sc.subspaces[2].array);
    EXPECT_EQ(sc.subspaces[2].count, 4);
    EXPECT_EQ(sc.subspaces[4].name, "bounce");
    EXPECT_EQ(sc.subspaces[4].count, 3);
    EXPECT_EQ(sc.lens_subspace, 0);
    EXPECT_EQ(sc.time_subspace, 1);
    EXPECT_EQ(sc.bounce_subspace, 4);
    EXPECT_EQ(sc.lights.size(), 2u);
}

TEST(Scene, ALightWithoutBouncesIsAScalarSubspace) {
    const scene sc = parse(std::string{camera_line} + "light sun quad 0 2 0  1 0 0  0 0 1  4\n");
    ASSERT_EQ(sc.subspaces.size(), 1u);
    EXPECT_FALSE(sc.subspaces[0].array);
    EXPECT_EQ(sc.subspaces[0].count, 1);
}

TEST(Scene, CrlfAndCommentsAreAccepted) {
    const scene sc = parse("# header\r\ncamera 0 1 5 0 1 0 40  # the camera\r\n\r\nmotion\r\n");
    EXPECT_TRUE(sc.motion);
}

TEST(Scene, TheImageIs32By32UnlessTheSceneSaysOtherwise) {
    const scene plain = parse(camera_line);
    EXPECT_EQ(plain.width, 32u);
    EXPECT_EQ(plain.height, 32u);
    const scene wide = parse(std::string{"image 24 16\n"} + camera_line);
    EXPECT_EQ(wide.width, 24u);
    EXPECT_EQ(wide.height, 16u);
}

TEST(SceneErrors, ImageSidesAreIntegersUpTo1024GivenOnce) {
    EXPECT_EQ(error_of(std::string{"image 0 16\n"} + camera_line),
              "t.scene:1:7: error: an image side must be an integer in [1, 1024]");
    EXPECT_EQ(error_of(std::string{"image 16 1025\n"} + camera_line),
              "t.scene:1:10: error: an image side must be an integer in [1, 1024]");
    EXPECT_EQ(error_of(std::string{"image 16 2.5\n"} + camera_line),
              "t.scene:1:10: error: an image side must be an integer in [1, 1024]");
    EXPECT_EQ(error_of(std::string{"image 16\n"} + camera_line).substr(0, 19), "t.scene:1:9: error:");
    EXPECT_EQ(error_of(std::string{"image 16 16\nimage 8 8\n"} + camera_line),
              "t.scene:2:1: error: duplicate 'image' line");
}

TEST(SceneErrors, UnknownKeywordAtItsToken) {
    EXPECT_EQ(error_of(std::string{camera_line} + "\n  frobnicate 1\n").substr(0, 22), "t.scene:3:3: error: un");
}

TEST(SceneErrors, BadNumberAtItsToken) {
    const std::string e = error_of(std::string{camera_line} + "material m diffuse 0.5\nsphere 0 1 x 0.5 m\n");
    EXPECT_EQ(e.substr(0, 20), "t.scene:3:12: error:") << e;
    EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(SceneErrors, UnknownMaterialAtItsName) {
    const std::string e = error_of(std::string{camera_line} + "sphere 0 1 0 0.5 glass\n");
    EXPECT_EQ(e.substr(0, 20), "t.scene:2:18: error:") << e;
    EXPECT_NE(e.find("unknown material 'glass'"), std::string::npos) << e;
}

TEST(SceneErrors, MovingSphereNeedsTheMotionEffect) {
    const std::string e = error_of(std::string{camera_line} + "material m emit 1\nsphere 0 1 0 0.5 m velocity 1 0 0\n");
    EXPECT_EQ(e.substr(0, 20), "t.scene:3:20: error:") << e;
    EXPECT_NE(e.find("motion"), std::string::npos) << e;
    EXPECT_EQ(error_of(std::string{camera_line} + "motion\nmaterial m emit 1\nsphere 0 1 0 0.5 m velocity 1 0 0\n"),
              "");
}

TEST(SceneErrors, DuplicateEffectAndArgumentCounts) {
    EXPECT_EQ(error_of(std::string{camera_line} + "motion\nmotion\n").substr(0, 19), "t.scene:3:1: error:");
    EXPECT_EQ(error_of(std::string{camera_line} + "film box tent\n").substr(0, 19), "t.scene:2:10: error");
    EXPECT_EQ(error_of(std::string{camera_line} + "lens 0.1\n").substr(0, 19), "t.scene:2:9: error:");
    EXPECT_EQ(error_of(std::string{camera_line} + "bounces 0\n").substr(0, 19), "t.scene:2:9: error:");
    EXPECT_EQ(error_of(std::string{camera_line} + "film gauss\n").substr(0, 19), "t.scene:2:6: error:");
}

TEST(SceneErrors, LightNamesMustNotShadowOtherSubspaces) {
    EXPECT_EQ(error_of(std::string{camera_line} + "light time quad 0 2 0 1 0 0 0 0 1 4\n").substr(0, 19),
              "t.scene:2:7: error:");
    EXPECT_EQ(
        error_of(std::string{camera_line} + "light a quad 0 2 0 1 0 0 0 0 1 4\nlight a quad 0 2 0 1 0 0 0 0 1 4\n")
            .substr(0, 19),
        "t.scene:3:7: error:");
    EXPECT_EQ(error_of(std::string{camera_line} + "light a quad 0 2 0 0 0 0 0 0 1 4\n").substr(0, 19),
              "t.scene:2:14: error");
}

TEST(SceneErrors, RadianceMustNotBeNegative) {
    const std::string message = "error: radiance must not be negative";
    EXPECT_EQ(error_of(std::string{camera_line} + "sky -1\n"), "t.scene:2:5: " + message);
    EXPECT_EQ(error_of(std::string{camera_line} + "material m emit -0.5\n"), "t.scene:2:17: " + message);
    EXPECT_EQ(error_of(std::string{camera_line} + "material m emitchecker 1 -2 0.5\n"), "t.scene:2:26: " + message);
    EXPECT_EQ(error_of(std::string{camera_line} + "light a quad 0 2 0 1 0 0 0 0 1 -4\n"), "t.scene:2:32: " + message);
    EXPECT_EQ(error_of(std::string{camera_line} + "sky 0\nmaterial m emitchecker 0 0 0.5\n"), "");
}

TEST(SceneErrors, MissingCamera) {
    EXPECT_EQ(error_of("motion\n").substr(0, 19), "t.scene:1:1: error:");
}

TEST(SceneErrors, AQuotedTokenIsCutShortAndItsUnprintableBytesEscaped) {
    // A scene file of binary bytes, or one long line, gives a one-line message of bounded length.
    const std::string e = error_of(std::string{camera_line} + "\x01" + std::string(100000, 'x') + "\x7f\n");
    EXPECT_EQ(e.substr(0, 41), "t.scene:2:1: error: unknown keyword '\\x01") << e.substr(0, 200);
    EXPECT_LT(e.size(), 300u);
    EXPECT_EQ(e.find('\x01'), std::string::npos);
    EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(Scene, AByteOrderMarkBeforeTheFirstLineIsSkipped) {
    // Positions are those an editor shows: the mark takes no column.
    EXPECT_EQ(error_of("\xEF\xBB\xBFmotion 1\n").substr(0, 19), "t.scene:1:8: error:");
    EXPECT_EQ(parse(std::string{"\xEF\xBB\xBF"} + camera_line).fov_degrees, 40);
}

TEST(Scene, TheDefaultNameIsTheFileStemMadeAnIdentifier) {
    // The name labels results.csv rows, names the scene's output folder and goes into the specs.
    EXPECT_EQ(parse_scene(camera_line, "o'brien.scene", "o'brien").name, "o_brien");
    EXPECT_EQ(parse_scene(camera_line, "...scene", "..").name, "__");
    EXPECT_EQ(parse_scene(camera_line, "2.scene", "2").name, "_2");
    EXPECT_EQ(parse_scene(camera_line, "tiny.scene", "tiny").name, "tiny");
}

} // namespace
