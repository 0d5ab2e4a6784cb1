#include "nile/sampler/sampler.hpp"

#include "support/nets.hpp"

#include <gtest/gtest.h>

namespace {

// A user's own 2D element: V's base-4 digits read straight as quadrants (x bit first), with the
// bits below the 16 digits left zero. A bijective tree map, so it has static order by construction.
struct quadrant_walk {
    static constexpr int digit_base = 4;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr std::uint32_t digits(std::uint32_t v, const nile::element_context&) const noexcept { return v; }
    constexpr nile::fixed2 sample(std::uint32_t v, const nile::element_context& c) const noexcept {
        return nile::deinterleave(digits(v, c));
    }
};

using with_user_element = nile::sampler<R"nile(sampler custom {
  spp 16;
  dim 0 = mine as lens;
  dim 1 = jg { jitter = mine; } as light;
})nile",
                                        nile::bind<"mine", quadrant_walk>>;

TEST(Bind, AUserElementSamplesWhereTheSpecNamesIt) {
    const with_user_element s{nile::image{4, 4}, 1};
    const auto smp = s.pixel(2, 3).sample(5);
    const nile::element_context context{4, nile::derive_seed(1, 0)};
    EXPECT_EQ(smp.get<"lens">(), nile::to_value(quadrant_walk{}.sample(nile::sz_sample(smp.index(), 0), context)));
}

TEST(Bind, AUserElementStratifiesPixelsAndServesAsAProvider) {
    const with_user_element s{nile::image{4, 4}, 1};
    for (std::uint32_t y = 0; y < 4; ++y)
        for (std::uint32_t x = 0; x < 4; ++x) {
            std::vector<std::array<std::uint32_t, 2>> lens, light;
            for (std::uint64_t i = 0; i < 16; ++i) {
                const auto smp = s.pixel(x, y).sample(i);
                const auto a = smp.get<"lens">(), b = smp.get<"light">();
                lens.push_back({static_cast<std::uint32_t>(double(a.x) * 0x1p32),
                                static_cast<std::uint32_t>(double(a.y) * 0x1p32)});
                light.push_back({static_cast<std::uint32_t>(double(b.x) * 0x1p32),
                                 static_cast<std::uint32_t>(double(b.y) * 0x1p32)});
            }
            EXPECT_TRUE(nile::test::is_stratified_2d(lens, 2, 2));
            EXPECT_TRUE(nile::test::is_stratified_2d(light, 2, 2));
        }
}

// DESIGN §7: the spec's spp is a default that a constructor can override, binds or not (the bit
// budget is re-checked under the rules that know the bound names).
TEST(Bind, ASamplerWithABindTakesAnotherSpp) {
    const with_user_element s{nile::image{4, 4}, 1, nile::samples_per_pixel{64}};
    EXPECT_EQ(s.spp(), 64u);
    const auto smp = s.pixel(1, 2).sample(40);
    const nile::element_context context{6, nile::derive_seed(1, 0)};
    EXPECT_EQ(smp.get<"lens">(), nile::to_value(quadrant_walk{}.sample(nile::sz_sample(smp.index(), 0), context)));
    // CMJ's order and code digits fill V at spp 2^16 and overflow it at 2^17.
    using with_cmj = nile::sampler<"sampler c { spp 16; dim 0 = mine as lens; dim 1 = cmj as light; }",
                                   nile::bind<"mine", quadrant_walk>>;
    EXPECT_NO_THROW((with_cmj{nile::image{4, 4}, 1, nile::samples_per_pixel{1 << 16}}));
    EXPECT_THROW((with_cmj{nile::image{4, 4}, 1, nile::samples_per_pixel{1 << 17}}), std::invalid_argument);
}

// A bind's name must be one a spec can write (checked by a static assertion in nile::bind).
static_assert(nile::spec::is_identifier("mine") && nile::spec::is_identifier("_my_2d"));
static_assert(!nile::spec::is_identifier("") && !nile::spec::is_identifier("not an ident") &&
              !nile::spec::is_identifier("2d") && !nile::spec::is_identifier("my-element"));

static_assert(nile::bind<"mine", quadrant_walk>::info.binding == nile::spec::binds::dim);
static_assert(nile::bind<"mine", quadrant_walk>::info.base == 4);
static_assert(nile::bind<"mine", quadrant_walk>::info.static_order);
// Without the bind, the spec does not know the name.
static_assert(nile::spec::parse<"sampler s { dim 0 = mine; }", nile::detail::sampler_rules<>>().err.code ==
              nile::spec::errc::unknown_element);

} // namespace
