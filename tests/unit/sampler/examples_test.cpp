// Every example spec compiles into a typed sampler, loads into a dynamic one, and the two agree bit
// for bit on every subspace.
#include "example_specs.hpp"

#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"

#include "support/value_bits.hpp"
#include <gtest/gtest.h>

namespace {

namespace examples = nile::test::examples;

template <nile::fixed_string Text>
void expect_typed_equals_dynamic(const char* path) {
    SCOPED_TRACE(path);
    const nile::image img{7, 5};
    const nile::sampler<Text> typed{img, 13};
    const nile::dynamic_sampler dynamic{nile::load(path), img, 13};
    const auto subspaces = nile::list_subspaces(dynamic.plan());
    ASSERT_FALSE(subspaces.empty());
    for (std::uint32_t y = 0; y < 5; y += 2)
        for (std::uint32_t x = 0; x < 7; x += 3)
            for (std::uint64_t s = 0; s < 2 * typed.spp(); s += 5) {
                const auto a = typed.pixel(x, y).sample(s);
                const auto b = dynamic.pixel(x, y).sample(s);
                ASSERT_EQ(nile::test::value_bits(a.film()), nile::test::value_bits(b.film()));
                for (const auto& entry : subspaces)
                    ASSERT_EQ(nile::test::value_bits(a.get(entry)), nile::test::value_bits(b.get(entry)))
                        << entry.label;
            }
}

TEST(Examples, TypedAndDynamicSamplersAgreeOnEveryExampleSpec) {
    expect_typed_equals_dynamic<examples::fig1>(examples::fig1_path);
    expect_typed_equals_dynamic<examples::deep_nesting>(examples::deep_nesting_path);
    expect_typed_equals_dynamic<examples::defaults>(examples::defaults_path);
    expect_typed_equals_dynamic<examples::o2_pairs>(examples::o2_pairs_path);
    expect_typed_equals_dynamic<examples::one_d_heavy>(examples::one_d_heavy_path);
    expect_typed_equals_dynamic<examples::bases>(examples::bases_path);
    expect_typed_equals_dynamic<examples::second_band>(examples::second_band_path);
    expect_typed_equals_dynamic<examples::sobol>(examples::sobol_path);
    expect_typed_equals_dynamic<examples::tutorial>(examples::tutorial_path);
}

} // namespace
