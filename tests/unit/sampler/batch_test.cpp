// The batch path (pixel_handle::batch, fill, fill_film; sampler_core::fill): bit for bit what each
// sample's get and film give, for every element, scalar and array subspaces, pairs, dimensions
// past those a pixel handle keeps, odd and even log2 spp, chunks and passes; every version of the
// wide loop (core/wide_loop.hpp) the CPU runs gives the same values; bad batches throw.
#include "nile/core/wide_loop.hpp"
#include "nile/sampler/sampler.hpp"

#include "support/value_bits.hpp"
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

// Every catalogue element; b..h and j scalar, k and m arrays, i and l pairs; l and m lie past the
// 16 dimensions a pixel handle keeps.
constexpr char batch_spec[] = R"(sampler batch {
  spp 16;
  dim 0 = start as a;
  dim 1 = jg { order = start; } as b;
  dim 2 = cmj as c;
  dim 3 = bn(resolution = 16) as d;
  dim 4 = whitenet(points = 16) as e;
  dim 5 = start1 as f;
  dim 6 = triangle as g;
  dim 7 = disc as h;
  dims 8, 9 = o2 as i;
  dim 10 = raw as j;
  dims 11..13 = start as k;
  pairs 14..17 = o2 as l;
  dims 18..20 = cmj as m;
})";
using batch_sampler = nile::sampler<batch_spec>;

/// fill<Name> of `count` samples from `first` against each sample's get.
template <nile::fixed_string Name, class Pixel>
void expect_fill_equals_gets(const Pixel& px, std::uint64_t first, std::size_t count) {
    using value = decltype(px.sample(0).template get<Name>());
    std::vector<value> out(count);
    px.template fill<Name>(first, out);
    for (std::size_t i = 0; i < count; ++i)
        ASSERT_EQ(nile::test::value_bits(out[i]), nile::test::value_bits(px.sample(first + i).template get<Name>()))
            << Name.view() << ", sample " << first + i;
}

template <nile::fixed_string Name, class Pixel>
void expect_array_fill_equals_gets(const Pixel& px, std::size_t index, std::uint64_t first, std::size_t count) {
    using value = decltype(px.sample(0).template get<Name>(index));
    std::vector<value> out(count);
    px.template fill<Name>(index, first, std::span<value>{out});
    for (std::size_t i = 0; i < count; ++i)
        ASSERT_EQ(nile::test::value_bits(out[i]),
                  nile::test::value_bits(px.sample(first + i).template get<Name>(index)))
            << Name.view() << "[" << index << "], sample " << first + i;
}

// spp 16 (the prefix table holds every sample bit), 32 (odd m: a lone bit), 256 (digits below the
// table); batches from the first sample, across a chunk of 64, across a pass, in a later pass.
TEST(Batch, FillEqualsEachSamplesGetForEverySubspace) {
    for (const std::uint64_t spp : {16u, 32u, 256u}) {
        const batch_sampler s{nile::image{5, 3}, 29, nile::samples_per_pixel{spp}};
        for (const auto& [x, y] : {std::pair{0u, 0u}, std::pair{4u, 2u}}) {
            const auto px = s.pixel(x, y);
            for (const auto& [first, count] :
                 {std::pair<std::uint64_t, std::size_t>{0, spp}, {3, 150}, {spp - 5, 10}, {3 * spp + 1, 7}, {0, 0}}) {
                SCOPED_TRACE(testing::Message() << "spp " << spp << ", pixel (" << x << ", " << y << "), first "
                                                << first << ", count " << count);
                expect_fill_equals_gets<"a">(px, first, count);
                expect_fill_equals_gets<"b">(px, first, count);
                expect_fill_equals_gets<"c">(px, first, count);
                expect_fill_equals_gets<"d">(px, first, count);
                expect_fill_equals_gets<"e">(px, first, count);
                expect_fill_equals_gets<"f">(px, first, count);
                expect_fill_equals_gets<"g">(px, first, count);
                expect_fill_equals_gets<"h">(px, first, count);
                expect_fill_equals_gets<"i">(px, first, count);
                expect_fill_equals_gets<"j">(px, first, count);
                for (std::size_t k = 0; k < 3; ++k) {
                    expect_array_fill_equals_gets<"k">(px, k, first, count);
                    expect_array_fill_equals_gets<"m">(px, k, first, count);
                }
                for (std::size_t k = 0; k < 2; ++k) expect_array_fill_equals_gets<"l">(px, k, first, count);

                std::vector<nile::value2> film(count);
                px.fill_film(first, film);
                for (std::size_t i = 0; i < count; ++i)
                    ASSERT_EQ(nile::test::value_bits(film[i]), nile::test::value_bits(px.sample(first + i).film()))
                        << "film, sample " << first + i;
            }
        }
    }
}

// The wide loop's versions on every element's code: each version the CPU runs against the
// baseline's. fill runs only the widest, so this is where a difference between instruction sets
// would show, whichever one the test machine has.
template <int Binding>
void expect_every_version_agrees() {
    using namespace nile;
    constexpr const sampler_plan& plan = batch_sampler::plan;
    constexpr binding_facts f = plan.bindings[Binding].facts;
    const auto element = detail::make_element<plan, plan.bindings[Binding].root>();
    const std::uint64_t seed = derive_seed(41, f.first);
    const provider_seeds providers = provider_seeds_of(seed);
    const element_context c{4, seed, &providers};
    constexpr std::size_t n = 300;
    std::vector<sampler_core::element_inputs> in(n, sampler_core::element_inputs{0, 0, 0});
    for (std::size_t i = 0; i < n; ++i) {
        in[i].v = static_cast<std::uint32_t>(mix64(i));
        in[i].w = static_cast<std::uint32_t>(mix64(~i));
        // A shared part as the element derives it from a value, so it is one the element can meet.
        if constexpr (!f.pair && pixel_sharing<std::remove_const_t<decltype(element)>>)
            in[i].shared = pack_shared(element.shared(in[i].v, c));
    }
    const auto run = [&](vector_level level) {
        std::vector<decltype(sampler_core::element_value<f.pair>(element, in[0], c))> out(n);
        wide_for_at(level, n, [&](std::size_t i) { out[i] = sampler_core::element_value<f.pair>(element, in[i], c); });
        return out;
    };
    const auto baseline = run(vector_level::baseline);
    for (const vector_level level : {vector_level::avx2, vector_level::avx512}) {
        if (level > cpu_vector_level()) continue;
        const auto wide = run(level);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_EQ(test::value_bits(wide[i]), test::value_bits(baseline[i]))
                << "binding " << Binding << ", version " << static_cast<int>(level) << ", input " << i;
    }
}

TEST(Batch, EveryWideLoopVersionTheCpuRunsGivesTheBaselinesValues) {
    if (nile::cpu_vector_level() == nile::vector_level::baseline)
        GTEST_SKIP() << "this CPU (or compiler) runs only the baseline version of the wide loop";
    [&]<std::size_t... Binding>(std::index_sequence<Binding...>) {
        (expect_every_version_agrees<static_cast<int>(Binding)>(), ...);
    }
    (std::make_index_sequence<batch_sampler::plan.binding_count>{});
}

// A batch's fills (positions found once, shared by its subspaces) against the gets, at 256 spp
// (a pixel's samples take four batches) and in a later pass.
TEST(Batch, ABatchsFillsEqualItsSamplesGets) {
    const batch_sampler s{nile::image{5, 3}, 29, nile::samples_per_pixel{256}};
    const auto px = s.pixel(3, 1);
    for (const std::uint64_t first : {0u, 64u, 200u, 1000u}) {
        const auto b = px.batch(first, nile::sample_batch<batch_sampler>::capacity);
        ASSERT_EQ(b.size(), 64u);
        std::vector<nile::value2> film(64), c(64);
        std::vector<nile::value1> f(64);
        std::vector<nile::value3> i(64), l1(64);
        b.fill_film(film);
        b.fill<"c">(c);
        b.fill<"f">(f);
        b.fill<"i">(i);
        b.fill<"l">(1, l1);
        for (std::size_t k = 0; k < 64; ++k) {
            const auto smp = px.sample(first + k);
            ASSERT_EQ(nile::test::value_bits(film[k]), nile::test::value_bits(smp.film())) << first + k;
            ASSERT_EQ(nile::test::value_bits(c[k]), nile::test::value_bits(smp.get<"c">())) << first + k;
            ASSERT_EQ(nile::test::value_bits(f[k]), nile::test::value_bits(smp.get<"f">())) << first + k;
            ASSERT_EQ(nile::test::value_bits(i[k]), nile::test::value_bits(smp.get<"i">())) << first + k;
            ASSERT_EQ(nile::test::value_bits(l1[k]), nile::test::value_bits(smp.get<"l">(1))) << first + k;
        }
    }
}

// A batch refers to its pixel handle, so one of a temporary pixel handle is refused.
template <class Pixel>
concept batches_when_temporary = requires(Pixel&& px) {
    std::move(px).batch(0, 1);
};
static_assert(!batches_when_temporary<batch_sampler::pixel_handle>);
static_assert(requires(const batch_sampler::pixel_handle& px) { px.batch(0, 1); });

TEST(Batch, BadBatchesThrowAsSampleDoes) {
    const batch_sampler s{nile::image{5, 3}, 29};
    const auto px = s.pixel(1, 1);
    std::vector<nile::value2> out(3);
    EXPECT_THROW(px.fill<"k">(3, 0, out), std::out_of_range);                  // k has 3 elements
    EXPECT_THROW(px.fill<"a">(~std::uint64_t{0} - 1, out), std::out_of_range); // past 2^64 - 1
    EXPECT_THROW(px.fill_film(~std::uint64_t{0} - 1, out), std::out_of_range);
    EXPECT_THROW(px.fill<"a">(~std::uint64_t{0} >> 1, out), std::out_of_range); // more passes than the index holds
    EXPECT_THROW((void)px.sample(~std::uint64_t{0} >> 1), std::out_of_range);   // as sample() does
    EXPECT_NO_THROW(px.fill<"a">(~std::uint64_t{0} - 1, std::span<nile::value2>{}));
    EXPECT_THROW((void)px.batch(0, 65), std::length_error); // past the capacity
    const auto b = px.batch(0, 4);
    EXPECT_THROW(b.fill<"a">(out), std::invalid_argument); // 3 values for 4 samples
    EXPECT_THROW(b.fill_film(out), std::invalid_argument);
    EXPECT_THROW(b.fill<"k">(3, std::span<nile::value2>{}), std::out_of_range);
}

} // namespace
