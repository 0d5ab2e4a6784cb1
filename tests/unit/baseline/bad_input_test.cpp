// API misuse of the baselines that baselines_test.cpp does not try (docs/BAD_INPUT.md): a pixel
// outside the image in either axis for the film and the values, and sample indices past what the
// 64-bit index can hold. Each is an exception naming the bad value, never a wrapped result.
#include "nile/baseline/by_name.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace {

template <class F>
std::string message_of(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no exception)";
}

TEST(BaselineBadInput, PixelOutsideTheImageInEitherAxis) {
    const nile::image img{5, 3};
    for (auto name : nile::baseline_names) {
        const auto any = nile::make_baseline(name, img, 4, 0);
        std::visit(
            [&](const auto& b) {
                EXPECT_THROW((void)b.film(5, 0, 0), std::out_of_range) << name;
                EXPECT_THROW((void)b.film(0, 3, 0), std::out_of_range) << name;
                EXPECT_THROW((void)b.value(0, 3, 0, 0), std::out_of_range) << name;
                EXPECT_THROW((void)b.value(~0u, ~0u, 0, 0), std::out_of_range) << name;
                EXPECT_NO_THROW((void)b.film(4, 2, 0)) << name;
                EXPECT_NE(message_of([&] { (void)b.film(0, 3, 0); }).find("(0, 3)"), std::string::npos) << name;
            },
            any);
    }
}

// The Z-indexed samplers and the global Sobol' sampler have a last sample (their index is 64 bits);
// the per-pixel hashed ones (independent, stratified, padded Sobol') take any 64-bit sample index.
TEST(BaselineBadInput, SamplesPastTheSixtyFourBitIndexAreAnError) {
    const nile::image img{65536, 65536};
    const std::uint64_t spp = std::uint64_t{1} << 20;
    const std::uint64_t first_missing = std::uint64_t{1} << 32; // 4096 passes of 52 bits
    const nile::zsz_baseline zsz{img, spp, 0};
    const nile::zsobol_baseline zsobol{img, spp, 0};
    const nile::global_sobol_baseline sobol{img, spp, 0};
    EXPECT_THROW((void)zsz.film(0, 0, first_missing), std::out_of_range);
    EXPECT_THROW((void)zsobol.value(0, 0, first_missing, 0), std::out_of_range);
    EXPECT_THROW((void)zsobol.film(0, 0, first_missing), std::out_of_range);
    EXPECT_THROW((void)sobol.film(0, 0, first_missing), std::out_of_range);
    EXPECT_NE(message_of([&] { (void)zsz.value(0, 0, first_missing, 0); }).find("4294967296"), std::string::npos);
    for (auto name : {"independent", "stratified", "paddedsobol"}) {
        const auto any = nile::make_baseline(name, img, spp, 0);
        std::visit(
            [&](const auto& b) {
                EXPECT_NO_THROW((void)b.value(0, 0, ~std::uint64_t{0}, 0)) << name;
                EXPECT_NO_THROW((void)b.film(65535, 65535, ~std::uint64_t{0})) << name;
            },
            any);
    }
}

TEST(BaselineBadInput, BadNamesAndSppNameTheProblem) {
    const nile::image img{2, 2};
    EXPECT_NE(message_of([&] { (void)nile::make_baseline("", img, 4, 0); }).find("known: independent"),
              std::string::npos);
    EXPECT_THROW((void)nile::make_baseline("ZSZ", img, 4, 0), std::invalid_argument); // names are case-sensitive
    EXPECT_THROW((void)nile::make_baseline("zsz", img, std::uint64_t{1} << 21, 0), std::invalid_argument);
    EXPECT_THROW((void)nile::make_baseline("zsz", img, ~std::uint64_t{0}, 0), std::invalid_argument);
    EXPECT_NE(message_of([&] { (void)nile::make_baseline("zsz", img, 6, 0); }).find("spp 6"), std::string::npos);
}

} // namespace
