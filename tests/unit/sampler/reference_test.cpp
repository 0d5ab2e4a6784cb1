// The samplers against a reference written from DESIGN §2 and §4 alone: the value of a subspace is
// its element, built directly with the spec's parameters, sampled at the sequence's V for the
// sample's composite index, under derive_seed(seed, dimension). The samplers keep seeds and
// per-pixel sequence values (sampler_core.hpp); the reference keeps nothing, so a cache that
// returned anything else fails here. Covered: the first pass (cached) and the second (not);
// subspaces in the cached dimensions and past them (up to SZ's last, 255, and a Sobol' one past its
// byte tables); scalar, unnamed-range, array and pair-array bindings, pairs, nested providers;
// whitenet at each net size the dynamic sampler makes a constant of the type and at others; spp
// 1 to 512 (where a sample's index bits span two bytes) against the spec's 16, a seed other than
// the spec's; both sequences and both pixel orders; named gets and list_subspaces entries.
#include "nile/element/bn.hpp"
#include "nile/element/cmj.hpp"
#include "nile/element/jg.hpp"
#include "nile/element/o2.hpp"
#include "nile/element/start.hpp"
#include "nile/element/start1.hpp"
#include "nile/element/whitenet.hpp"
#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"
#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"

#include "support/value_bits.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace {

namespace el = nile::element;
using nile::test::value_bits;
using bits = std::vector<std::uint32_t>;

// The bindings all three specs share; each adds its own pairs (Sobol' pairs only dimensions 0
// and 1) and a last dimension.
#define NILE_REFERENCE_COMMON                                                                                          \
    "  dim 3 = jg { jitter = cmj { order = start; }; } as nested;\n"                                                   \
    "  dims 8..9 = start;\n"                                                                                           \
    "  dims 10..11 = start1 as arr;\n"                                                                                 \
    "  dims 12..13 = whitenet(points = 16) as nets;\n"                                                                 \
    "  dims 18..21 = bn(resolution = 16) as bounce;\n"                                                                 \
    "  dim 40 = whitenet(points = 16) as far;\n"                                                                       \
    "  dim 41 = whitenet as net_spp;\n"                                                                                \
    "  dim 42 = whitenet(points = 4) as net4;\n"                                                                       \
    "  dim 43 = whitenet(points = 64) as net64;\n"                                                                     \
    "  dim 44 = whitenet(points = 256) as net256;\n"
#define NILE_REFERENCE_SZ                                                                                              \
    "  dim 0 = cmj as c;\n"                                                                                            \
    "  pairs 4..7 = o2 as pp;\n"                                                                                       \
    "  dims 14, 15 = o2 as near_pair;\n"                                                                               \
    "  dims 16, 17 = o2(seed = 9) as far_o2;\n"                                                                        \
    "  dim 255 = start as last;\n" NILE_REFERENCE_COMMON

constexpr char sz_spec[] = "sampler reference_sz {\n  spp 16; seed 5;\n" NILE_REFERENCE_SZ "}";
constexpr char morton_spec[] = "sampler reference_morton {\n  spp 16; seed 5; pixels morton;\n" NILE_REFERENCE_SZ "}";
constexpr char sobol_spec[] = "sampler reference_sobol {\n  sequence sobol; spp 16; seed 5;\n"
                              "  dims 0, 1 = o2 as near_pair;\n"
                              "  dim 2 = cmj as c;\n"
                              "  dim 16 = o2(seed = 9) as far_o2;\n"
                              "  dim 300 = start as last;\n" NILE_REFERENCE_COMMON "}";

/// The sequence, seed and spp a sampler runs under, and what an element returns there.
struct reference {
    bool sobol;
    std::uint64_t seed;
    int log2_spp;

    std::uint32_t v(std::uint64_t n, std::uint64_t d) const {
        return sobol ? nile::sobol_sample(n, static_cast<int>(d)) : nile::sz_sample(n, static_cast<int>(d));
    }
    nile::element_context context(std::uint64_t d) const { return {log2_spp, nile::derive_seed(seed, d)}; }
    template <class Element>
    bits at(const Element& e, std::uint64_t n, std::uint64_t d) const {
        return value_bits(nile::to_value(e.sample(v(n, d), context(d))));
    }
    template <class Element>
    bits pair_at(const Element& e, std::uint64_t n, std::uint64_t d) const {
        return value_bits(nile::to_value(e.sample(v(n, d), v(n, d + 1), context(d))));
    }
};

/// Each subspace's label (as list_subspaces gives it) and its reference value at index n.
using expected = std::map<std::string, std::function<bits(std::uint64_t)>>;

expected reference_values(const reference& r) {
    const el::jg<el::start, el::cmj<el::start>> nested{};
    expected out{
        {"nested", [=](std::uint64_t n) { return r.at(nested, n, 3); }},
        {"d8", [=](std::uint64_t n) { return r.at(el::start{}, n, 8); }},
        {"d9", [=](std::uint64_t n) { return r.at(el::start{}, n, 9); }},
        {"far",
         [=](std::uint64_t n) {
             return r.at(el::whitenet<>{16, 0}, n, 40);
         }},
        {"c", [=](std::uint64_t n) { return r.at(el::cmj<>{}, n, r.sobol ? 2 : 0); }},
        {"near_pair", [=](std::uint64_t n) { return r.pair_at(el::o2{0}, n, r.sobol ? 0 : 14); }},
        {"far_o2", [=](std::uint64_t n) { return r.sobol ? r.at(el::o2{9}, n, 16) : r.pair_at(el::o2{9}, n, 16); }},
        {"last", [=](std::uint64_t n) { return r.at(el::start{}, n, r.sobol ? 300 : 255); }},
    };
    // Every net size the dynamic sampler evaluates as a constant (with_size_fixed), one it does
    // not (points = spp at spp 512: 1,024 points) and one point (spp 1).
    struct net {
        const char* label;
        std::uint32_t points;
        std::uint64_t dimension;
    };
    for (const net w : {net{"net_spp", 0, 41}, net{"net4", 4, 42}, net{"net64", 64, 43}, net{"net256", 256, 44}})
        out[w.label] = [=](std::uint64_t n) { return r.at(el::whitenet<>{w.points, 0}, n, w.dimension); };
    for (std::uint64_t k = 0; k < 2; ++k)
        out["arr[" + std::to_string(k) + "]"] = [=](std::uint64_t n) { return r.at(el::start1{}, n, 10 + k); };
    for (std::uint64_t k = 0; k < 4; ++k)
        out["bounce[" + std::to_string(k) + "]"] = [=](std::uint64_t n) { return r.at(el::bn<>{16}, n, 18 + k); };
    for (std::uint64_t k = 0; k < 2; ++k) // elements sharing per-pixel work, in an array, in the cache
        out["nets[" + std::to_string(k) + "]"] = [=](std::uint64_t n) {
            return r.at(el::whitenet<>{16, 0}, n, 12 + k);
        };
    if (!r.sobol)
        for (std::uint64_t k = 0; k < 2; ++k)
            out["pp[" + std::to_string(k) + "]"] = [=](std::uint64_t n) { return r.pair_at(el::o2{0}, n, 4 + 2 * k); };
    return out;
}

bits any_bits(const nile::any_value& v) {
    return std::visit([](const auto& value) { return value_bits(value); }, v);
}

// A typed get by name needs the name at compile time: the subspaces every spec has.
template <class Sample>
std::map<std::string, bits> typed_named(const Sample& smp) {
    std::map<std::string, bits> out{
        {"nested", value_bits(smp.template get<"nested">())},
        {"d8", value_bits(smp.template get<"d8">())},
        {"d9", value_bits(smp.template get<"d9">())},
        {"far", value_bits(smp.template get<"far">())},
        {"c", value_bits(smp.template get<"c">())},
        {"near_pair", value_bits(smp.template get<"near_pair">())},
        {"far_o2", value_bits(smp.template get<"far_o2">())},
        {"last", value_bits(smp.template get<"last">())},
    };
    for (std::size_t k = 0; k < 2; ++k) out["arr[" + std::to_string(k) + "]"] = value_bits(smp.template get<"arr">(k));
    for (std::size_t k = 0; k < 4; ++k)
        out["bounce[" + std::to_string(k) + "]"] = value_bits(smp.template get<"bounce">(k));
    for (std::size_t k = 0; k < 2; ++k)
        out["nets[" + std::to_string(k) + "]"] = value_bits(smp.template get<"nets">(k));
    return out;
}

// A dynamic get by name: `name` or `name[k]` as the label reads.
template <class Sample>
std::map<std::string, bits> dynamic_named(const Sample& smp, const std::vector<nile::subspace_entry>& entries) {
    std::map<std::string, bits> out;
    for (const auto& e : entries) {
        const auto open = e.label.find('[');
        out[e.label] = open == std::string::npos
                           ? any_bits(smp.get(e.label))
                           : any_bits(smp.get(e.label.substr(0, open), std::stoul(e.label.substr(open + 1))));
    }
    return out;
}

const nile::sampler_plan& plan_of(const nile::dynamic_sampler& s) {
    return s.plan();
}
template <class Typed>
const nile::sampler_plan& plan_of(const Typed&) {
    return Typed::plan;
}

// Every subspace of every sample of the first two passes of every pixel, by list_subspaces
// entry and by name, against the reference. One sample per pixel comes through a pixel handle
// that is a temporary, so a sample handle that kept a reference into it fails under ASan.
template <class Sampler, class Named>
void expect_reference(const Sampler& s, const reference& r, Named named) {
    const expected want = reference_values(r);
    const auto entries = nile::list_subspaces(plan_of(s));
    ASSERT_EQ(entries.size(), want.size());
    std::size_t compared = 0;
    for (std::uint32_t y = 0; y < s.frame().height; ++y)
        for (std::uint32_t x = 0; x < s.frame().width; ++x) {
            const auto px = s.pixel(x, y);
            for (std::uint64_t i = 0; i < 2 * std::uint64_t{s.spp()}; ++i) {
                const auto check = [&](const auto& smp) {
                    const auto by_name = named(smp, entries);
                    for (const auto& e : entries) {
                        const auto where = e.label + " at pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                           "), sample " + std::to_string(i);
                        const bits reference_bits = want.at(e.label)(smp.index());
                        ASSERT_EQ(any_bits(smp.get(e)), reference_bits) << where;
                        if (by_name.contains(e.label)) {
                            ASSERT_EQ(by_name.at(e.label), reference_bits) << where << " (by name)";
                        }
                        ++compared;
                    }
                };
                if (i == 1)
                    check(s.pixel(x, y).sample(i)); // the sample holds its temporary pixel handle
                else
                    check(px.sample(i)); // the sample refers to px
            }
        }
    EXPECT_EQ(compared, std::size_t{s.frame().width} * s.frame().height * 2 * s.spp() * want.size());
}

template <nile::fixed_string Spec>
void expect_both_samplers(bool sobol) {
    constexpr std::uint64_t seed = 7; // not the spec's 5
    const nile::dynamic_spec spec = nile::load_text(Spec.view());
    for (const std::uint64_t spp : {1u, 4u, 16u, 512u}) {
        SCOPED_TRACE("spp " + std::to_string(spp));
        const reference r{sobol, seed, nile::log2_floor(spp)};
        const nile::image img{5, 3};
        expect_reference(nile::sampler<Spec>{img, seed, nile::samples_per_pixel{spp}}, r,
                         [](const auto& smp, const auto&) { return typed_named(smp); });
        expect_reference(nile::dynamic_sampler{spec, img, seed, nile::samples_per_pixel{spp}}, r,
                         [](const auto& smp, const auto& entries) { return dynamic_named(smp, entries); });
    }
}

TEST(SamplerReference, EveryGetIsItsElementAtTheSzValue) {
    expect_both_samplers<sz_spec>(false);
}

TEST(SamplerReference, EveryGetIsItsElementInMortonPixelOrder) {
    expect_both_samplers<morton_spec>(false);
}

TEST(SamplerReference, EveryGetIsItsElementAtTheSobolValue) {
    expect_both_samplers<sobol_spec>(true);
}

} // namespace
