// The front both samplers share (front.hpp): handle sizes for the Fig. 1 spec, the run-time names
// of the typed sampler, one set of messages for both, and a sample that holds its temporary pixel.
#include "example_specs.hpp"
#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"
#include "support/message_of.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

namespace {

using nile::test::message_of;

using fig1 = nile::sampler<nile::test::examples::fig1>;
using fig1_pixel = decltype(std::declval<const fig1&>().pixel(0, 0));
using fig1_sample = decltype(std::declval<const fig1_pixel&>().sample(0));
using fig1_owning_sample = decltype(std::declval<const fig1&>().pixel(0, 0).sample(0));

// A sample of a named pixel handle is a reference and the sample's own position: at most 64 bytes
// (the architecture issue's target; it was 448 when every sample copied its sampler and pixel).
static_assert(sizeof(fig1_sample) <= 64);
static_assert(sizeof(fig1_sample) == sizeof(void*) + sizeof(nile::sample_position));
// The pixel handle refers to the sampler and keeps its film key and 12 bytes per SZ dimension the
// spec reads.
static_assert(sizeof(fig1_pixel) == sizeof(void*) + sizeof(nile::zindex::pixel_key) + 8 + 12 * fig1::cached_dimensions);
// A sample of a temporary pixel handle holds that handle.
static_assert(sizeof(fig1_owning_sample) == sizeof(fig1_pixel) + sizeof(nile::sample_position));
static_assert(std::is_same_v<fig1_sample, fig1::sample_handle>);
static_assert(std::is_trivially_copyable_v<fig1_pixel> && std::is_trivially_copyable_v<fig1_sample> &&
              std::is_trivially_copyable_v<fig1_owning_sample>);
static_assert(sizeof(nile::dynamic_sampler::sample_handle) == sizeof(fig1_sample));

constexpr char arrays_text[] = "sampler arrays { dim 0 = start as lens; dims 2..5 = start as bounce; }";
using arrays = nile::sampler<arrays_text>;

TEST(SamplerFront, TypedSamplersTakeNamesAtRunTimeWithTheTypedValues) {
    const fig1 s{nile::image{4, 4}};
    const auto px = s.pixel(1, 2);
    for (std::uint64_t i = 0; i < s.spp(); ++i) {
        const auto smp = px.sample(i);
        const nile::value2 a = smp.get<"a">();
        const nile::value2 by_name = std::get<nile::value2>(smp.get("a"));
        EXPECT_EQ(by_name.x, a.x);
        EXPECT_EQ(by_name.y, a.y);
        EXPECT_EQ(std::get<nile::value1>(smp.get("time")).x, smp.get<"time">().x);
    }
}

TEST(SamplerFront, BothSamplersGiveTheSameMessages) {
    const arrays t{nile::image{2, 2}};
    const nile::dynamic_sampler d{nile::load_text(arrays_text), nile::image{2, 2}};
    const auto typed = t.pixel(0, 0).sample(0);
    const auto dynamic = d.pixel(0, 0).sample(0);
    const auto same = [&](auto get) {
        const std::string from_typed = get(typed), from_dynamic = get(dynamic);
        EXPECT_FALSE(from_typed.empty());
        EXPECT_EQ(from_typed, from_dynamic);
        return from_typed;
    };
    EXPECT_EQ(same([](const auto& smp) { return message_of<std::invalid_argument>([&] { (void)smp.get("len"); }); }),
              "nile: the spec defines no subspace 'len'");
    EXPECT_EQ(same([](const auto& smp) { return message_of<std::invalid_argument>([&] { (void)smp.get("bounce"); }); }),
              "nile: subspace 'bounce' is an array: pass an index");
    EXPECT_EQ(
        same([](const auto& smp) { return message_of<std::invalid_argument>([&] { (void)smp.get("lens", 0); }); }),
        "nile: subspace 'lens' is not an array");
    EXPECT_EQ(same([](const auto& smp) { return message_of<std::out_of_range>([&] { (void)smp.get("bounce", 4); }); }),
              "nile: index 4 of the 4-element subspace array 'bounce'");
    EXPECT_EQ(message_of<std::out_of_range>([&] { (void)typed.get<"bounce">(4); }),
              "nile: index 4 of the 4-element subspace array 'bounce'");
}

// The chained form must not dangle: a sample of a temporary pixel handle is read after the handle
// is gone (ASan, in the sanitizer run, would see a reference into it) and equals the sample of a
// named one.
TEST(SamplerFront, ASampleOfATemporaryPixelHandleOwnsIt) {
    const fig1 s{nile::image{4, 4}};
    const nile::dynamic_sampler d{nile::load_text(nile::test::examples::fig1), nile::image{4, 4}};
    for (std::uint64_t i = 0; i < 2 * s.spp(); ++i) {
        const auto kept = s.pixel(3, 1).sample(i);
        const auto kept_dynamic = d.pixel(3, 1).sample(i);
        const auto px = s.pixel(3, 1);
        const auto named = px.sample(i);
        EXPECT_EQ(kept.index(), named.index());
        EXPECT_EQ(kept.get<"e">().x, named.get<"e">().x);
        EXPECT_EQ(kept.film().y, named.film().y);
        EXPECT_EQ(std::get<nile::value2>(kept_dynamic.get("e")).x, named.get<"e">().x);
    }
}

// Frames of an animation: frame 0 is the sampler itself, frame f the sampler under the documented
// frame_seed (a hash of the seed and f), the same in both samplers; frames differ from each other.
TEST(SamplerFront, FramesAreTheSamplerUnderTheFrameSeed) {
    const fig1 s{nile::image{4, 4}, 7};
    const nile::dynamic_sampler d{nile::load_text(nile::test::examples::fig1), nile::image{4, 4}, 7};
    EXPECT_EQ(s.with_frame(0).seed(), 7u);
    EXPECT_EQ(s.with_frame(5).seed(), nile::hash_words({7, 5}));
    EXPECT_EQ(d.with_frame(5).seed(), s.with_frame(5).seed());
    EXPECT_EQ(s.with_frame(5).spp(), s.spp());
    int differ = 0;
    for (std::uint64_t f = 1; f < 4; ++f) {
        const fig1 frame = s.with_frame(f), next = s.with_frame(f + 1);
        const fig1 by_seed{nile::image{4, 4}, nile::frame_seed(7, f)};
        const nile::dynamic_sampler frame_dynamic = d.with_frame(f);
        for (std::uint64_t i = 0; i < 16; ++i) {
            const auto a = frame.pixel(2, 3).sample(i);
            EXPECT_EQ(a.get<"a">().x, by_seed.pixel(2, 3).sample(i).get<"a">().x);
            EXPECT_EQ(a.get<"c">().y, std::get<nile::value2>(frame_dynamic.pixel(2, 3).sample(i).get("c")).y);
            differ += a.get<"a">().x != next.pixel(2, 3).sample(i).get<"a">().x;
            differ += a.film().x != s.pixel(2, 3).sample(i).film().x;
        }
    }
    EXPECT_GE(differ, 2 * 3 * 16 - 4);
}

} // namespace
