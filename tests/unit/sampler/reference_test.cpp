// The samplers against a reference written from DESIGN §2 and §4 alone: the value of a subspace is
// its element, built directly with the spec's parameters, sampled at the sequence's V for the
// sample's composite index, under derive_seed(seed, dimension). The samplers keep seeds and
// per-pixel sequence values (sampler_core.hpp); the reference keeps nothing, so a cache that
// returned anything else fails here: in the first pass (cached) and the second (not), in the
// cached dimensions and past them, for pairs, arrays and nested providers, at spp up to 512
// (where the sample's index bits span two bytes), for both sequences.
#include "nile/element/bn.hpp"
#include "nile/element/cmj.hpp"
#include "nile/element/jg.hpp"
#include "nile/element/o2.hpp"
#include "nile/element/start.hpp"
#include "nile/element/whitenet.hpp"
#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"
#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"

#include "support/value_bits.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace {

namespace el = nile::element;

// Pairs past dimension 15 are read whole; Sobol' pairs only dimensions 0 and 1, so its spec binds
// its far o2 to one dimension and its c to dimension 2.
constexpr char sz_spec[] = R"nile(sampler reference_sz {
  spp 16; seed 5;
  dim 0 = cmj as c;
  dim 3 = jg { jitter = cmj { order = start; }; } as nested;
  dims 14, 15 = o2 as near_pair;
  dims 16, 17 = o2(seed = 9) as far_o2;
  dims 18..21 = bn(resolution = 16) as bounce;
  dim 40 = whitenet(points = 16) as far;
})nile";

constexpr char sobol_spec[] = R"nile(sampler reference_sobol {
  sequence sobol; spp 16; seed 5;
  dims 0, 1 = o2 as near_pair;
  dim 2 = cmj as c;
  dim 3 = jg { jitter = cmj { order = start; }; } as nested;
  dim 16 = o2(seed = 9) as far_o2;
  dims 18..21 = bn(resolution = 16) as bounce;
  dim 40 = whitenet(points = 16) as far;
})nile";

/// Where the specs put their subspaces.
struct layout {
    std::uint64_t c, near_pair;
    bool far_o2_is_pair;
};
constexpr layout sz_layout{0, 14, true}, sobol_layout{2, 0, false};

/// What every subspace of the specs above must return for a sample with composite index n.
struct reference {
    bool sobol;
    std::uint64_t seed;
    int log2_spp;

    std::uint32_t v(std::uint64_t n, std::uint64_t d) const {
        return sobol ? nile::sobol_sample(n, static_cast<int>(d)) : nile::sz_sample(n, static_cast<int>(d));
    }
    nile::element_context context(std::uint64_t d) const { return {log2_spp, nile::derive_seed(seed, d)}; }
    template <class Element>
    auto at(const Element& e, std::uint64_t n, std::uint64_t d) const {
        return nile::to_value(e.sample(v(n, d), context(d)));
    }
    template <class Element>
    auto pair_at(const Element& e, std::uint64_t n, std::uint64_t d) const {
        return nile::to_value(e.sample(v(n, d), v(n, d + 1), context(d)));
    }
};

using nile::test::value_bits;

// Each sample's values through get<"name">() (typed) or get("name") (dynamic), against the
// reference, for the first two passes of every pixel.
template <class Sampler, class Get>
void expect_reference(const Sampler& s, const reference& r, const layout& at, Get get) {
    const el::cmj<> c{};
    const el::jg<el::start, el::cmj<el::start>> nested{};
    const el::o2 near_pair{0}, far_o2{9};
    const el::bn<> bounce{16};
    const el::whitenet<> far{16, 0};
    std::size_t compared = 0;
    for (std::uint32_t y = 0; y < s.frame().height; ++y)
        for (std::uint32_t x = 0; x < s.frame().width; ++x) {
            const auto px = s.pixel(x, y);
            for (std::uint64_t i = 0; i < 2 * std::uint64_t{s.spp()}; ++i) {
                const auto smp = px.sample(i);
                const std::uint64_t n = smp.index();
                const auto where = [&](const char* name) {
                    return std::string{name} + " at pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                           "), sample " + std::to_string(i);
                };
                ASSERT_EQ(get(smp, "c"), value_bits(r.at(c, n, at.c))) << where("c");
                ASSERT_EQ(get(smp, "nested"), value_bits(r.at(nested, n, 3))) << where("nested");
                ASSERT_EQ(get(smp, "near_pair"), value_bits(r.pair_at(near_pair, n, at.near_pair))) << where("near_pair");
                ASSERT_EQ(get(smp, "far_o2"),
                          at.far_o2_is_pair ? value_bits(r.pair_at(far_o2, n, 16)) : value_bits(r.at(far_o2, n, 16)))
                    << where("far_o2");
                for (std::size_t k = 0; k < 4; ++k)
                    ASSERT_EQ(get(smp, "bounce", k), value_bits(r.at(bounce, n, 18 + k))) << where("bounce");
                ASSERT_EQ(get(smp, "far"), value_bits(r.at(far, n, 40))) << where("far");
                compared += 9;
            }
        }
    EXPECT_EQ(compared, std::size_t{s.frame().width} * s.frame().height * 2 * s.spp() * 9);
}

// The typed get needs its name at compile time: one branch per subspace.
const auto typed_get = [](const auto& smp, std::string_view name, std::size_t k = 0) {
    using value = std::vector<std::uint32_t>;
    if (name == "c") return value_bits(smp.template get<"c">());
    if (name == "nested") return value_bits(smp.template get<"nested">());
    if (name == "near_pair") return value_bits(smp.template get<"near_pair">());
    if (name == "far_o2") return value_bits(smp.template get<"far_o2">());
    if (name == "bounce") return value_bits(smp.template get<"bounce">(k));
    if (name == "far") return value_bits(smp.template get<"far">());
    ADD_FAILURE() << "no subspace " << name;
    return value{};
};

// The dynamic get returns an any_value; the reference a value of one type: compare the bits of the
// alternative held.
const auto dynamic_get = [](const auto& smp, std::string_view name, std::size_t k = 0) {
    const nile::any_value v = name == "bounce" ? smp.get(name, k) : smp.get(name);
    return std::visit([](const auto& value) { return value_bits(value); }, v);
};

template <nile::fixed_string Spec>
void expect_both_samplers(bool sobol, const layout& at) {
    const nile::dynamic_spec spec = nile::load_text(Spec.view());
    for (const std::uint64_t spp : {4u, 16u, 512u}) {
        SCOPED_TRACE("spp " + std::to_string(spp));
        const reference r{sobol, 5, nile::log2_floor(spp)};
        const nile::image img{5, 3};
        expect_reference(nile::sampler<Spec>{img, 5, nile::samples_per_pixel{spp}}, r, at, typed_get);
        expect_reference(nile::dynamic_sampler{spec, img, 5, nile::samples_per_pixel{spp}}, r, at, dynamic_get);
    }
}

TEST(SamplerReference, EveryGetIsItsElementAtTheSzValue) { expect_both_samplers<sz_spec>(false, sz_layout); }

TEST(SamplerReference, EveryGetIsItsElementAtTheSobolValue) { expect_both_samplers<sobol_spec>(true, sobol_layout); }

} // namespace
