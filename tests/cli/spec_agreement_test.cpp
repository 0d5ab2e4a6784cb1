// `nile sample FILE` agrees with the typed and the dynamic sampler bit for bit on every example
// spec (DESIGN §7–§8): each row the tool prints is rebuilt from the typed sampler compiled from
// the same text, as printf("%.9g") of every float (which round-trips a float exactly, so equal
// strings are equal bits), and the dynamic sampler loaded from the file gives the same floats.
#include "example_specs.hpp"

#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"

#include "support/line_difference.hpp"
#include "support/run_nile.hpp"
#include "support/value_bits.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <variant>

namespace {

namespace examples = nile::test::examples;

using nile::test::run_nile;
using nile::test::run_result;

void append(std::string& row, float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, ",%.9g", static_cast<double>(v));
    row += buffer;
}

void append(std::string& row, const nile::any_value& v) {
    std::visit(
        [&](const auto& value) {
            if constexpr (requires { value.x; }) append(row, value.x);
            if constexpr (requires { value.y; }) append(row, value.y);
            if constexpr (requires { value.z; }) append(row, value.z);
        },
        v);
}

/// The keys of the padded dimensions every request also asks for (`--padded`).
constexpr std::uint64_t padded_keys[] = {0, 18446744073709551615ull};

/// What `nile sample` is asked for; spp and seed 0 mean the spec's own.
struct request {
    std::uint32_t width, height;
    std::uint64_t spp, seed, passes;
    std::uint32_t x0, y0, x1, y1; // the region
};

std::string arguments(const char* path, const request& q) {
    std::string a = std::string{"sample '"} + path + "' --width " + std::to_string(q.width) + " --height " +
                    std::to_string(q.height) + " --passes " + std::to_string(q.passes) + " --padded";
    for (const std::uint64_t key : padded_keys) a += ' ' + std::to_string(key);
    if (q.spp != 0) a += " --spp " + std::to_string(q.spp);
    if (q.seed != 0) a += " --seed " + std::to_string(q.seed);
    if (q.x0 != 0 || q.y0 != 0 || q.x1 != q.width || q.y1 != q.height)
        a += " --region " + std::to_string(q.x0) + ',' + std::to_string(q.y0) + ',' + std::to_string(q.x1) + ',' +
             std::to_string(q.y1);
    return a;
}

/// The CSV DESIGN §8 specifies for `q`, from the typed sampler, checking on the way that the
/// dynamic sampler returns the same floats for every value.
template <class Typed>
std::string expected_csv(const Typed& typed, const nile::dynamic_sampler& dynamic, const request& q) {
    const auto subspaces = nile::list_subspaces(Typed::plan);
    const std::uint64_t samples = typed.spp() * q.passes;
    std::string csv = "px,py,s,film.x,film.y";
    const auto first = typed.pixel(q.x0, q.y0).sample(0);
    for (const auto& entry : subspaces) {
        static constexpr const char* axes[] = {".x", ".y", ".z"};
        for (std::size_t a = 0; a <= first.get(entry).index(); ++a) csv += "," + entry.label + axes[a];
    }
    for (const std::uint64_t key : padded_keys)
        csv += ",padded(" + std::to_string(key) + ").x,padded(" + std::to_string(key) + ").y";
    csv += '\n';
    for (std::uint32_t y = q.y0; y < q.y1; ++y)
        for (std::uint32_t x = q.x0; x < q.x1; ++x) {
            const auto px = typed.pixel(x, y);
            const auto dpx = dynamic.pixel(x, y);
            for (std::uint64_t s = 0; s < samples; ++s) {
                const auto smp = px.sample(s);
                const auto dsmp = dpx.sample(s);
                EXPECT_EQ(nile::test::value_bits(smp.film()), nile::test::value_bits(dsmp.film()))
                    << x << ", " << y << ", " << s;
                csv += std::to_string(x) + ',' + std::to_string(y) + ',' + std::to_string(s);
                append(csv, smp.film().x);
                append(csv, smp.film().y);
                for (const auto& entry : subspaces) {
                    const nile::any_value v = smp.get(entry);
                    EXPECT_EQ(nile::test::value_bits(v), nile::test::value_bits(dsmp.get(entry)))
                        << entry.label << " at " << x << ", " << y << ", " << s;
                    append(csv, v);
                }
                for (const std::uint64_t key : padded_keys) {
                    const nile::value2 v = smp.template padded<2>(key);
                    EXPECT_EQ(nile::test::value_bits(v), nile::test::value_bits(dsmp.template padded<2>(key)))
                        << "padded " << key;
                    append(csv, v.x);
                    append(csv, v.y);
                }
                csv += '\n';
            }
        }
    return csv;
}

template <nile::fixed_string Text>
void expect_agreement(const char* path) {
    SCOPED_TRACE(path);
    using typed_sampler = nile::sampler<Text>;
    const nile::dynamic_spec spec = nile::load(path);
    // The spec's own spp and seed on a small image; then replaced ones, two passes and a region
    // of a non-power-of-two image.
    for (const request& q : {request{2, 2, 0, 0, 1, 0, 0, 2, 2}, request{5, 3, 4, 99, 2, 1, 1, 4, 3}}) {
        const nile::image img{q.width, q.height};
        const std::uint64_t seed = q.seed != 0 ? q.seed : typed_sampler::defaults.seed;
        const std::uint64_t spp = q.spp != 0 ? q.spp : typed_sampler::defaults.spp;
        const typed_sampler typed{img, seed, nile::samples_per_pixel{spp}};
        const nile::dynamic_sampler dynamic{spec, img, seed, nile::samples_per_pixel{spp}};
        const std::string args = arguments(path, q);
        const run_result r = run_nile(args);
        ASSERT_EQ(r.status, 0) << "nile " << args;
        EXPECT_EQ(nile::test::first_line_difference(r.out, expected_csv(typed, dynamic, q)), "") << "nile " << args;
    }
}

TEST(SpecAgreement, TypedDynamicAndCliAgreeBitForBitOnEveryExampleSpec) {
    expect_agreement<examples::fig1>(examples::fig1_path);
    expect_agreement<examples::deep_nesting>(examples::deep_nesting_path);
    expect_agreement<examples::defaults>(examples::defaults_path);
    expect_agreement<examples::o2_pairs>(examples::o2_pairs_path);
    expect_agreement<examples::one_d_heavy>(examples::one_d_heavy_path);
    expect_agreement<examples::path_tracer>(examples::path_tracer_path);
    expect_agreement<examples::bases>(examples::bases_path);
    expect_agreement<examples::second_band>(examples::second_band_path);
    expect_agreement<examples::sobol>(examples::sobol_path);
    expect_agreement<examples::tutorial>(examples::tutorial_path);
}

// The list above must name every example spec: a new file fails here until it is added.
TEST(SpecAgreement, EveryExampleSpecIsCompared) {
    std::size_t specs = 0;
    for (const auto& file :
         std::filesystem::directory_iterator{std::filesystem::path{examples::fig1_path}.parent_path()})
        specs += file.path().extension() == ".nile";
    EXPECT_EQ(specs, 10u);
}

} // namespace
