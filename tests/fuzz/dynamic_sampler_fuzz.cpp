// Fuzz target: the dynamic sampler on fuzzed specs. Bytes that nile::load_text rejects end with a
// nile::spec_error (expected). A spec it accepts must then build a sampler with its own settings
// and sample every subspace of a few pixels without any exception, each value inside its element's
// domain; spp and seed overrides may only fail as documented (std::invalid_argument for a spp that
// breaks the bit budget, std::out_of_range for an index past the 64-bit Z-index). Anything else —
// another exception, a sanitizer report, a value outside its domain — aborts: a finding.
#include "nile/load.hpp"

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace {

[[noreturn]] void finding(const std::string& what) {
    std::fprintf(stderr, "dynamic sampler: %s\n", what.c_str());
    std::abort();
}

/// DESIGN §4's domains: the triangle's barycentrics, the unit disc, else [0, 1) per axis.
void check_domain(std::string_view kind, const nile::any_value& value, const std::string& label) {
    std::visit(
        [&](const auto& v) {
            const float* x = &v.x;
            const std::size_t n = sizeof v / sizeof(float);
            for (std::size_t i = 0; i < n; ++i)
                if (!std::isfinite(x[i])) finding(label + ": a value is not finite");
            if (kind == "triangle") {
                if (n != 2 || x[0] < 0.0f || x[1] < 0.0f || double(x[0]) + double(x[1]) > 1.0)
                    finding(label + ": outside the triangle");
            } else if (kind == "disc") {
                // The float rounding of each coordinate may push the radius past 1 by an ulp or so.
                if (n != 2 || double(x[0]) * x[0] + double(x[1]) * x[1] > 1.0 + 1e-6)
                    finding(label + ": outside the disc");
            } else {
                for (std::size_t i = 0; i < n; ++i)
                    if (!(x[i] >= 0.0f && x[i] < 1.0f)) finding(label + ": outside [0, 1)");
            }
        },
        value);
}

/// Film and every subspace of a few pixels (corners, so that padding and the last pixel are hit)
/// and samples (the first, the last of the design spp, the first of the next pass).
void sample_everything(const nile::dynamic_sampler& s) {
    const nile::sampler_plan& plan = s.plan();
    const auto entries = nile::list_subspaces(plan);
    const std::uint32_t w = s.frame().width, h = s.frame().height;
    for (const auto& [x, y] : {std::pair{0u, 0u}, std::pair{w - 1, h - 1}, std::pair{w / 2, 0u}})
        for (const std::uint64_t i : {std::uint64_t{0}, std::uint64_t{s.spp()} - 1, std::uint64_t{s.spp()}}) {
            const auto smp = s.pixel(x, y).sample(i);
            const nile::value2 film = smp.film();
            if (!(film.x >= 0.0f && film.x < 1.0f && film.y >= 0.0f && film.y < 1.0f)) finding("film outside [0, 1)");
            for (const auto& entry : entries) {
                const nile::any_value v = smp.get(entry);
                check_domain(plan.nodes[plan.bindings[entry.binding].root].kind.view(), v, entry.label);
                // The same subspace by name, as a user asks for it.
                const auto bracket = entry.label.find('[');
                const nile::any_value by_name =
                    bracket == std::string::npos
                        ? smp.get(entry.label)
                        : smp.get(std::string_view{entry.label}.substr(0, bracket), entry.index);
                if (!(by_name == v)) finding(entry.label + ": get by name differs from get by entry");
            }
        }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::optional<nile::dynamic_spec> spec;
    try {
        spec.emplace(nile::load_text(text, "fuzz.nile"));
    } catch (const nile::spec_error&) {
        return 0; // a bad spec, reported as documented
    }

    // The spec's own settings: a checked spec must sample without any exception.
    try {
        sample_everything(nile::dynamic_sampler{*spec, nile::image{5, 3}});
        sample_everything(nile::dynamic_sampler{*spec, nile::image{65536, 65536}});
    } catch (const std::exception& e) {
        finding(std::string{"a checked spec threw: "} + e.what());
    }

    // Overrides: the smallest and largest design spp and a seed from the input; a spp that breaks
    // the bit budget is std::invalid_argument, nothing else.
    const std::uint64_t seed = size > 0 ? std::uint64_t{data[0]} << 56 | size : 0;
    for (const std::uint64_t spp : {std::uint64_t{1}, std::uint64_t{1} << 20}) {
        std::optional<nile::dynamic_sampler> s;
        try {
            s.emplace(*spec, nile::image{65536, 65536}, seed, nile::samples_per_pixel{spp});
        } catch (const std::invalid_argument&) {
            continue;
        }
        try {
            sample_everything(*s);
        } catch (const std::exception& e) {
            finding(std::string{"an accepted spp override threw: "} + e.what());
        }
        // The last pass a 64-bit Z-index holds at this size, and one past it.
        const auto px = s->pixel(65535, 65535);
        const int index_bits = 32 + static_cast<int>(std::countr_zero(spp));
        const std::uint64_t last_pass = (~std::uint64_t{0}) >> index_bits;
        for (const auto& entry : nile::list_subspaces(s->plan())) (void)px.sample(last_pass * spp).get(entry);
        try {
            (void)px.sample((last_pass + 1) * spp);
            finding("a sample past the 64-bit Z-index was accepted");
        } catch (const std::out_of_range&) {
        }
    }
    return 0;
}
