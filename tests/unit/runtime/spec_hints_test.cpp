// The hints of the run-time front end's messages (spec_hints.hpp): the distance that picks the
// nearest name, and each error's hint as nile::load reports it.
#include "nile/load.hpp"
#include "nile/runtime/spec_hints.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using nile::runtime::edit_distance;

TEST(SpecHints, EditDistanceCountsEditsAndAdjacentSwaps) {
    EXPECT_EQ(edit_distance("", ""), 0u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
    EXPECT_EQ(edit_distance("strat", "start"), 1u); // a swap of two adjacent letters
    EXPECT_EQ(edit_distance("start", "start1"), 1u);
    EXPECT_EQ(edit_distance("jiter", "jitter"), 1u);
    EXPECT_EQ(edit_distance("abc", "cba"), 2u);
}

std::string message_of(const char* text) {
    try {
        (void)nile::load_text(text);
    } catch (const nile::spec_error& e) {
        return e.message();
    }
    return "";
}

TEST(SpecHints, UnknownNamesListTheValidOnesAndSuggestTheNearest) {
    EXPECT_EQ(message_of("sampler s { sequnce sz; }"),
              "unknown setting 'sequnce': did you mean 'sequence'? (settings: sequence, pixels, spp, seed)");
    EXPECT_EQ(message_of("sampler s { dim 0 = cjm as a; }"),
              "unknown element 'cjm': did you mean 'cmj'? (elements: raw, start1, start, jg, cmj, bn, whitenet, "
              "triangle, disc, o2, sobol2)");
    // Nothing close: the list alone.
    EXPECT_EQ(message_of("sampler s { dim 0 = halton as a; }"),
              "unknown element 'halton' (elements: raw, start1, start, jg, cmj, bn, whitenet, triangle, disc, o2, "
              "sobol2)");
    EXPECT_EQ(message_of("sampler s { dim 0 = whitenet(pionts = 16) as a; }"),
              "unknown parameter 'pionts': did you mean 'points'? (parameters of whitenet: points, seed)");
    EXPECT_EQ(message_of("sampler s { dim 0 = jg(points = 4) as a; }"),
              "unknown parameter 'points' (jg takes no parameters)");
    EXPECT_EQ(message_of("sampler s { dim 0 = cmj { jiter = start; } as a; }"),
              "unknown provider role (order, sequence or jitter) 'jiter': did you mean 'jitter'?");
}

TEST(SpecHints, BadValuesSayWhatIsAllowed) {
    EXPECT_EQ(message_of("sampler s { spp 24; }"), "bad value: spp is a power of two in [1, 1048576]");
    EXPECT_EQ(message_of("sampler s { sequence halton; }"), "bad value: sequence is one of sz, sobol");
    EXPECT_EQ(message_of("sampler s { dim 0 = bn(resolution = 8) as a; }"),
              "bad value: resolution of bn is a power of four in [4, 65536]");
    EXPECT_EQ(message_of("sampler s { dim 0 = disc(base = jg) as a; }"),
              "bad value: base of disc is one of start, cmj");
}

// A syntax error says what was expected after what; a missing ';' names the statement it ends.
TEST(SpecHints, SyntaxErrorsSayWhatWasExpected) {
    EXPECT_EQ(message_of("sampler s { dim 0 = start as ; }"), "expected a subspace name after 'as'");
    EXPECT_EQ(message_of("sampler s { dim 0 = start as lens\n}"), "expected ';' after the binding of 'lens'");
    EXPECT_EQ(message_of("sampler s { dims 2..3 = start\n}"), "expected ';' after the binding of 'start'");
    EXPECT_EQ(message_of("sampler s { spp 16 dim 0 = start; }"), "expected ';' after the setting 'spp'");
    EXPECT_EQ(message_of("sampler s { dim 0 = ; }"), "expected an element name after '='");
    EXPECT_EQ(message_of("sampler s { dim 0 = jg { order = start }; }"), "expected ';' after the provider");
    EXPECT_EQ(message_of("sampler s {"), "expected a setting, a binding (dim, dims, pairs) or '}'");
}

TEST(SpecHints, OtherErrorsKeepTheirMessage) {
    EXPECT_EQ(message_of("sampler s { dim 0 = start as a; dim 0 = start as b; }"), "a dimension is bound twice");
}

} // namespace
