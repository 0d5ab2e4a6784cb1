#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"

#include "support/value_bits.hpp"
#include <gtest/gtest.h>

namespace {

using nile::test::value_bits;

constexpr char demo_text[] = R"nile(sampler demo {
  spp 16; seed 3;
  dim 0 = start as light;
  dim 1 = start;
  dims 16..19 = start as bounce;
})nile";
using demo = nile::sampler<demo_text>;

TEST(DynamicSampler, EqualsTheTypedSamplerBitForBit) {
    const nile::image img{5, 3};
    const demo typed{img, 21};
    const nile::dynamic_sampler dynamic{nile::load_text(demo_text), img, 21};
    for (std::uint32_t y = 0; y < 3; ++y)
        for (std::uint32_t x = 0; x < 5; ++x)
            for (std::uint64_t s = 0; s < 40; ++s) {
                const auto a = typed.pixel(x, y).sample(s);
                const auto b = dynamic.pixel(x, y).sample(s);
                ASSERT_EQ(a.index(), b.index());
                ASSERT_EQ(value_bits(a.film()), value_bits(b.film()));
                ASSERT_EQ(value_bits(nile::any_value{a.get<"light">()}), value_bits(b.get("light")));
                ASSERT_EQ(value_bits(nile::any_value{a.get<"d1">()}), value_bits(b.get("d1")));
                for (std::size_t i = 0; i < 4; ++i)
                    ASSERT_EQ(value_bits(nile::any_value{a.get<"bounce">(i)}), value_bits(b.get("bounce", i)));
            }
}

TEST(DynamicSampler, SettingsAndOverridesMatchTheTypedSampler) {
    const nile::dynamic_sampler d{nile::load_text(demo_text), nile::image{4, 4}};
    EXPECT_EQ(d.spp(), 16u);
    EXPECT_EQ(d.seed(), 3u);
    const nile::dynamic_sampler e{nile::load_text(demo_text), nile::image{4, 4}, 1, nile::samples_per_pixel{256}};
    const demo t{nile::image{4, 4}, 1, nile::samples_per_pixel{256}};
    EXPECT_EQ(e.pixel(2, 1).sample(200).get("light"), nile::any_value{t.pixel(2, 1).sample(200).get<"light">()});
    EXPECT_THROW((nile::dynamic_sampler{nile::load_text(demo_text), nile::image{4, 4}, 1, nile::samples_per_pixel{3}}),
                 std::invalid_argument);
}

TEST(DynamicSampler, BadNamesAndIndicesAreErrors) {
    const nile::dynamic_sampler d{nile::load_text(demo_text), nile::image{2, 2}};
    const auto smp = d.pixel(0, 0).sample(0);
    EXPECT_THROW((void)smp.get("lens"), std::invalid_argument);
    EXPECT_THROW((void)smp.get("bounce"), std::invalid_argument);
    EXPECT_THROW((void)smp.get("light", 0), std::invalid_argument);
    EXPECT_THROW((void)smp.get("bounce", 4), std::out_of_range);
}

TEST(DynamicSampler, LoadReportsSpecErrorsWithTheirPosition) {
    try {
        (void)nile::load_text("sampler s {\n  dim 0 = strat as a;\n}\n", "bad.nile");
        FAIL() << "no error";
    } catch (const nile::spec_error& e) {
        EXPECT_NE(std::string{e.what()}.find("bad.nile:2:11: error:"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)nile::load("no/such/file.nile"), nile::spec_error);
}

// The agreement tests compare value_bits, so it must tell apart what float == does not.
TEST(ValueBits, TellSignedZerosAndAlternativesApart) {
    EXPECT_EQ(nile::value1{0.0f}, nile::value1{-0.0f});
    EXPECT_NE(value_bits(nile::value1{0.0f}), value_bits(nile::value1{-0.0f}));
    EXPECT_NE(value_bits(nile::any_value{nile::value2{0.5f, 0.0f}}),
              value_bits(nile::any_value{nile::value2{0.5f, -0.0f}}));
    EXPECT_NE(value_bits(nile::any_value{nile::value1{0.5f}}), value_bits(nile::any_value{nile::value2{0.5f, 0.0f}}));
    EXPECT_EQ(value_bits(std::vector<nile::value2>{{0.25f, 0.5f}}), value_bits(nile::value2{0.25f, 0.5f}));
}

} // namespace
