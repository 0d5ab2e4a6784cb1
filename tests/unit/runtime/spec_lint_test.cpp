#include "nile/runtime/spec_lint.hpp"

#include "nile/runtime/spec_file.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

std::vector<nile::runtime::lint_warning> lint(const std::string& text) {
    return nile::runtime::lint_spec(nile::runtime::parse_spec_or_throw(text, "t.nile"));
}

TEST(SpecLint, JudgesAtLog2SppAndAtLeast256Points) {
    EXPECT_EQ(
        nile::runtime::lint_m(nile::runtime::parse_spec_or_throw("sampler s { spp 4; dim 0 = start; }", "t.nile")), 8);
    EXPECT_EQ(
        nile::runtime::lint_m(nile::runtime::parse_spec_or_throw("sampler s { spp 4096; dim 0 = start; }", "t.nile")),
        12);
}

// The lint follows the spec's spp: at 4096 points the pair (1, 17) is back to t = 3 (docs/REFERENCE.md's
// table), while (0, 16) stays at t = m - 1.
TEST(SpecLint, FollowsTheSpecsSpp) {
    const std::string body = "dim 0 = start as a; dim 1 = start as b; dim 16 = start as c; dim 17 = start as d; }";
    const auto at_16 = lint("sampler s { spp 16; " + body);
    ASSERT_EQ(at_16.size(), 2u);
    EXPECT_EQ(at_16[0].message,
              "subspaces 'a' (SZ dimension 0) and 'c' (SZ dimension 16) form a 2D net with t = 7 at m = 8");
    EXPECT_EQ(at_16[1].message,
              "subspaces 'b' (SZ dimension 1) and 'd' (SZ dimension 17) form a 2D net with t = 7 at m = 8");
    const auto at_4096 = lint("sampler s { spp 4096; " + body);
    ASSERT_EQ(at_4096.size(), 1u);
    EXPECT_EQ(at_4096[0].message,
              "subspaces 'a' (SZ dimension 0) and 'c' (SZ dimension 16) form a 2D net with t = 11 at m = 12");
}

// Positioned at the binding of the larger dimension, wherever it stands in the file.
TEST(SpecLint, WarnsAtTheBindingOfTheLargerDimension) {
    const auto w = lint("sampler s {\n  dim 18 = start as late;\n  dim 2 = start as early;\n}\n");
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].at.line, 2u);
    EXPECT_EQ(w[0].at.column, 3u);
    EXPECT_EQ(w[0].message,
              "subspaces 'early' (SZ dimension 2) and 'late' (SZ dimension 18) form a 2D net with t = 7 at m = 8");
}

TEST(SpecLint, FormatsCompilerStyleWarnings) {
    const std::string text = "sampler s {\n  dim 3 = start as a;\n  dim 19 = start as b;\n}\n";
    EXPECT_EQ(nile::runtime::format_lint("t.nile", text, nile::runtime::parse_spec_or_throw(text, "t.nile")),
              "t.nile:3:3: warning: subspaces 'a' (SZ dimension 3) and 'b' (SZ dimension 19) form a 2D net with t = 7 "
              "at m = 8\n"
              "  dim 19 = start as b;\n"
              "  ^\n");
}

} // namespace
