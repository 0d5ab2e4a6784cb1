// `nile sample --baseline` agrees with the C++ API character for character: every row the tool
// prints is rebuilt here from nile::make_baseline and printf("%.9g", double(to_unit_float(v))).
#include "nile/baseline/by_name.hpp"
#include "nile/core/fixed_point.hpp"

#include "support/line_difference.hpp"
#include "support/run_nile.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using nile::test::run_nile;
using nile::test::run_result;

std::string formatted(std::uint32_t fixed) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(nile::to_unit_float(fixed)));
    return buffer;
}

struct request {
    std::string baseline;
    std::uint32_t width, height;
    std::uint64_t spp, seed, passes;
    int dims;
    std::uint32_t x0, y0, x1, y1; // the region
};

// The CSV the tool must print for `q`, built from the API alone.
std::string expected_csv(const request& q) {
    const auto any = nile::make_baseline(q.baseline, nile::image{q.width, q.height}, q.spp, q.seed);
    std::string csv = "px,py,s,film.x,film.y";
    for (int d = 0; d < q.dims; ++d) csv += ",d" + std::to_string(d);
    csv += '\n';
    std::visit(
        [&](const auto& b) {
            for (std::uint32_t y = q.y0; y < q.y1; ++y)
                for (std::uint32_t x = q.x0; x < q.x1; ++x)
                    for (std::uint64_t s = 0; s < q.spp * q.passes; ++s) {
                        csv += std::to_string(x) + ',' + std::to_string(y) + ',' + std::to_string(s);
                        const nile::film_fixed f = b.film(x, y, s);
                        csv += ',' + formatted(f.x) + ',' + formatted(f.y);
                        for (int d = 0; d < q.dims; ++d) csv += ',' + formatted(b.value(x, y, s, d));
                        csv += '\n';
                    }
        },
        any);
    return csv;
}

std::string arguments(const request& q, bool with_region) {
    std::string a = "sample --baseline " + q.baseline + " --dims " + std::to_string(q.dims) + " --width " +
                    std::to_string(q.width) + " --height " + std::to_string(q.height) + " --spp " +
                    std::to_string(q.spp) + " --seed " + std::to_string(q.seed) + " --passes " +
                    std::to_string(q.passes);
    if (with_region)
        a += " --region " + std::to_string(q.x0) + ',' + std::to_string(q.y0) + ',' + std::to_string(q.x1) + ',' +
             std::to_string(q.y1);
    return a;
}

void expect_agreement(const request& q, bool with_region) {
    const std::string args = arguments(q, with_region);
    const run_result r = run_nile(args);
    ASSERT_EQ(r.status, 0) << "nile " << args;
    EXPECT_EQ(nile::test::first_line_difference(r.out, expected_csv(q)), "") << "nile " << args;
}

TEST(CliAgreement, ZszPrintsExactlyTheApiFloats) {
    // Non-power-of-two image, odd log2 spp, two passes, dimensions across a 16-dimension band.
    expect_agreement({"zsz", 5, 3, 8, 7, 2, 20, 0, 0, 5, 3}, false);
    // spp 1 on a 1 x 1 image.
    expect_agreement({"zsz", 1, 1, 1, 0, 3, 4, 0, 0, 1, 1}, false);
}

TEST(CliAgreement, ZszSpotPixelsOfTheLargestImageUseEvery256Dimensions) {
    // 64-bit codes well beyond 2^32 (pass 2 of a 65536 x 65536 image), SZ dimension 255.
    expect_agreement({"zsz", 65536, 65536, 4, 123456789, 3, 256, 65534, 65533, 65536, 65536}, true);
}

TEST(CliAgreement, EveryBaselinePrintsExactlyTheApiFloats) {
    for (auto name : nile::baseline_names) {
        SCOPED_TRACE(std::string{name});
        expect_agreement({std::string{name}, 3, 2, 4, 11, 2, 5, 0, 0, 3, 2}, false);
        expect_agreement({std::string{name}, 65536, 65536, 2, 5, 2, 3, 65535, 0, 65536, 2}, true);
        expect_agreement({std::string{name}, 1000, 7, 16, 5, 1, 2, 998, 6, 1000, 7}, true);
    }
}

} // namespace
