// Misuse of the sampler API and what the user sees (docs/BAD_INPUT.md, "C++ API: samplers"): each
// error names what was wrong, so a user can tell a typo from a spp that no longer fits.
#include "nile/load.hpp"
#include "nile/runtime/spec_parser.hpp"
#include "nile/sampler/sampler.hpp"
#include "nile/sampler/subspace_list.hpp"
#include "support/message_of.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <variant>

namespace {

using nile::test::message_of;

constexpr char demo_text[] = R"nile(sampler demo {
  spp 16;
  dim 0 = start as light;
  dim 2 = cmj as area;
  dims 16..19 = start as bounce;
})nile";
using demo = nile::sampler<demo_text>;

TEST(SamplerBadInput, UnknownNamesAreNamedInTheMessage) {
    const nile::dynamic_sampler d{nile::load_text(demo_text), nile::image{2, 2}};
    const auto smp = d.pixel(1, 1).sample(3);
    EXPECT_NE(message_of<std::invalid_argument>([&] { (void)smp.get("lens"); }).find("'lens'"), std::string::npos);
    EXPECT_NE(message_of<std::invalid_argument>([&] { (void)smp.get("lens", 0); }).find("'lens'"), std::string::npos);
    EXPECT_NE(message_of<std::invalid_argument>([&] { (void)smp.get("bounce"); }).find("is an array"),
              std::string::npos);
    EXPECT_NE(message_of<std::invalid_argument>([&] { (void)smp.get("light", 0); }).find("not an array"),
              std::string::npos);
    // Names are exact: no case folding, no prefix match, no brackets in the name.
    for (const char* name : {"Light", "ligh", "light ", "bounce[0]", "d0", ""})
        EXPECT_THROW((void)smp.get(name), std::invalid_argument) << name;
}

TEST(SamplerBadInput, ArrayIndexBeyondTheArrayNamesTheArraySize) {
    const demo t{nile::image{2, 2}};
    const nile::dynamic_sampler d{nile::load_text(demo_text), nile::image{2, 2}};
    const std::string typed = message_of<std::out_of_range>([&] { (void)t.pixel(0, 0).sample(0).get<"bounce">(4); });
    const std::string dynamic = message_of<std::out_of_range>([&] { (void)d.pixel(0, 0).sample(0).get("bounce", 4); });
    // One front, one message: the index, the array's size and its name.
    EXPECT_EQ(typed, "nile: index 4 of the 4-element subspace array 'bounce'");
    EXPECT_EQ(dynamic, typed);
    EXPECT_THROW((void)t.pixel(0, 0).sample(0).get<"bounce">(~std::size_t{0}), std::out_of_range);
}

TEST(SamplerBadInput, SppOverrideBreakingTheBitBudgetNamesTheBudget) {
    // CMJ's order and code digits, ceil(m / 2) each, must fit its 16: spp 2^16 fits, 2^17 does not.
    EXPECT_NO_THROW((demo{nile::image{2, 2}, 0, nile::samples_per_pixel{1u << 16}}));
    const std::string typed = message_of<std::invalid_argument>([] {
        (void)demo{nile::image{2, 2}, 0, nile::samples_per_pixel{1u << 17}};
    });
    const std::string dynamic = message_of<std::invalid_argument>([] {
        (void)nile::dynamic_sampler{nile::load_text(demo_text), nile::image{2, 2}, 0,
                                    nile::samples_per_pixel{1u << 17}};
    });
    EXPECT_NE(typed.find("bit budget"), std::string::npos) << typed;
    EXPECT_NE(typed.find("line 4"), std::string::npos) << typed; // the cmj binding
    EXPECT_EQ(typed, dynamic);
    // Not a power of two, or beyond 2^20: the spp itself is named.
    for (const std::uint64_t spp : {std::uint64_t{0}, std::uint64_t{12}, std::uint64_t{1} << 21})
        EXPECT_NE(message_of<std::invalid_argument>([&] {
                      (void)demo{nile::image{2, 2}, 0, nile::samples_per_pixel{spp}};
                  }).find("spp " + std::to_string(spp)),
                  std::string::npos)
            << spp;
}

TEST(SamplerBadInput, PixelsOutsideTheImageAndSamplesPastTheIndexAreOutOfRange) {
    const demo t{nile::image{3, 2}};
    const nile::dynamic_sampler d{nile::load_text(demo_text), nile::image{3, 2}};
    EXPECT_THROW((void)t.pixel(3, 0), std::out_of_range);
    EXPECT_THROW((void)t.pixel(0, 2), std::out_of_range);
    EXPECT_THROW((void)d.pixel(3, 0), std::out_of_range);
    EXPECT_THROW((void)d.pixel(0, 2), std::out_of_range);
    EXPECT_THROW((void)t.pixel(2, 1).sample(~std::uint64_t{0}), std::out_of_range);
    EXPECT_THROW((void)d.pixel(2, 1).sample(~std::uint64_t{0}), std::out_of_range);
    EXPECT_THROW((demo{nile::image{0, 2}}), std::invalid_argument);
}

// Pixel coordinates come in any integer type and are never wrapped: a 64-bit x past 2^32 or a
// negative one is outside the image, and the message shows it as given.
TEST(SamplerBadInput, PixelCoordinatesAreRangeCheckedNotWrapped) {
    const demo t{nile::image{3, 2}};
    const nile::dynamic_sampler d{nile::load_text(demo_text), nile::image{3, 2}};
    const std::uint64_t wraps_to_one = (std::uint64_t{1} << 32) + 1;
    EXPECT_NE(message_of<std::out_of_range>([&] { (void)t.pixel(wraps_to_one, 0); }).find("pixel (4294967297, 0)"),
              std::string::npos);
    EXPECT_NE(message_of<std::out_of_range>([&] { (void)d.pixel(wraps_to_one, 0); }).find("pixel (4294967297, 0)"),
              std::string::npos);
    EXPECT_NE(message_of<std::out_of_range>([&] { (void)t.pixel(0, -1); }).find("pixel (0, -1)"), std::string::npos);
    EXPECT_NE(message_of<std::out_of_range>([&] { (void)d.pixel(-1, 0); }).find("pixel (-1, 0)"), std::string::npos);
    // Other integer types name the same pixel.
    EXPECT_EQ(t.pixel(std::size_t{2}, std::int64_t{1}).sample(3).index(), t.pixel(2u, 1u).sample(3).index());
    EXPECT_EQ(d.pixel(short{2}, 1L).sample(3).index(), d.pixel(2u, 1u).sample(3).index());
}

TEST(SamplerBadInput, ForeignSubspaceEntriesAreRejected) {
    const demo typed{nile::image{2, 2}};
    const nile::dynamic_sampler dynamic{nile::load_text(demo_text), nile::image{2, 2}};
    const auto own = nile::list_subspaces(dynamic.plan());
    const auto other =
        nile::list_subspaces(nile::load_text("sampler other { dim 0 = start as lens; dims 2, 3 = o2; }").plan());
    const auto typed_sample = typed.pixel(1, 1).sample(3);
    const auto dynamic_sample = dynamic.pixel(1, 1).sample(3);
    for (const auto& entry : own) {
        EXPECT_NO_THROW((void)typed_sample.get(entry));
        EXPECT_NO_THROW((void)dynamic_sample.get(entry));
    }
    for (const auto& entry : other) { // same binding numbers, other names or shapes
        EXPECT_NE(message_of<std::invalid_argument>([&] { (void)typed_sample.get(entry); }), "") << entry.label;
        EXPECT_NE(message_of<std::invalid_argument>([&] { (void)dynamic_sample.get(entry); }), "") << entry.label;
    }
    nile::subspace_entry beyond = own.back();
    beyond.binding = 7;
    EXPECT_THROW((void)dynamic_sample.get(beyond), std::invalid_argument);
    beyond = own.back();
    beyond.index = 4; // bounce[3] is the last
    EXPECT_THROW((void)typed_sample.get(beyond), std::invalid_argument);
}

// get_as<T> returns the value as T where the subspace holds a T, and otherwise says which type it
// holds and which was asked for (std::get says only "wrong index for variant"), in both samplers.
TEST(SamplerBadInput, GetAsTheWrongValueTypeNamesBothTypes) {
    const demo typed{nile::image{2, 2}};
    const nile::dynamic_sampler dynamic{nile::load_text(demo_text), nile::image{2, 2}};
    const auto typed_sample = typed.pixel(1, 1).sample(3);
    const auto dynamic_sample = dynamic.pixel(1, 1).sample(3);
    EXPECT_EQ(dynamic_sample.get_as<nile::value2>("light"), std::get<nile::value2>(dynamic_sample.get("light")));
    EXPECT_EQ(typed_sample.get_as<nile::value2>("area"), typed_sample.get<"area">());
    EXPECT_EQ(dynamic_sample.get_as<nile::value2>("bounce", 2),
              std::get<nile::value2>(dynamic_sample.get("bounce", 2)));
    const auto entries = nile::list_subspaces(dynamic.plan());
    EXPECT_EQ(dynamic_sample.get_as<nile::value2>(entries[1]), std::get<nile::value2>(dynamic_sample.get(entries[1])));
    const auto names_both_types = [&](const auto& smp) {
        EXPECT_EQ(message_of<std::invalid_argument>([&] { (void)smp.template get_as<nile::value1>("area"); }),
                  "nile: subspace 'area' holds a value2 (a 2D point); get_as asked for a value1 (a 1D value)");
        EXPECT_EQ(message_of<std::invalid_argument>([&] { (void)smp.template get_as<nile::value3>("bounce", 3); }),
                  "nile: subspace 'bounce[3]' holds a value2 (a 2D point); get_as asked for a value3 (a 3D point)");
        EXPECT_EQ(message_of<std::invalid_argument>([&] { (void)smp.template get_as<nile::value1>(entries[0]); }),
                  "nile: subspace 'light' holds a value2 (a 2D point); get_as asked for a value1 (a 1D value)");
    };
    names_both_types(typed_sample);
    names_both_types(dynamic_sample);
}

TEST(SamplerBadInput, ADynamicSpecNeedsAValidAst) {
    const nile::spec::spec_ast bad = nile::runtime::parse_spec("sampler s { dim 0 = strat; }");
    ASSERT_FALSE(bad.ok());
    EXPECT_THROW((void)nile::dynamic_spec{bad}, std::invalid_argument);
    // An AST whose parse skipped the static-order hook, or that was edited after its checks, is
    // checked again rather than trusted.
    const nile::spec::spec_ast unchecked =
        nile::spec::parse<"sampler d { dim 0 = sobol2 as x; }", nile::detail::sampler_rules<>>();
    ASSERT_TRUE(unchecked.ok());
    EXPECT_NE(
        message_of<std::invalid_argument>([&] { (void)nile::dynamic_spec{unchecked}; }).find("static interval order"),
        std::string::npos);
    nile::spec::spec_ast edited = nile::runtime::parse_spec("sampler s { dim 0 = start; }");
    ASSERT_TRUE(edited.ok());
    edited.bindings[0].first.value = 100000;
    EXPECT_THROW((void)nile::dynamic_spec{edited}, std::invalid_argument);
}

} // namespace
