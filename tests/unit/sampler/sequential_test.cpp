// The sequential adapter (sequential.hpp, DESIGN §7): a pbrt-style integrator's requests read the
// spec's subspaces in declaration order while their domains match, padded dimensions otherwise
// and past the spec; the film bit for bit; the same in both samplers.
#include "nile/load.hpp"
#include "nile/sampler/sampler.hpp"
#include "nile/sampler/sequential.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <stdexcept>

namespace {

constexpr char spec_text[] = "sampler seq { spp 16; dim 0 = start1 as time; dim 1 = start as lens; "
                             "dims 2..3 = start as bounce; dim 4 = disc as aperture; dim 5 = start as after; }";
using typed = nile::sampler<spec_text>;

template <class Sampler>
void expect_spec_order(const Sampler& s) {
    nile::sequential seq{s};
    for (std::uint32_t y = 0; y < 2; ++y)
        for (std::uint32_t x = 0; x < 3; ++x)
            for (std::uint64_t i = 0; i < 20; ++i) {
                seq.start_pixel_sample(x, y, i);
                const auto px = s.pixel(x, y);
                const auto smp = px.sample(i);
                const auto v2 = [&](const char* name, std::size_t k) {
                    return std::get<nile::value2>(smp.get(name, k));
                };
                const nile::value2 film = seq.get_pixel_2d();
                EXPECT_EQ(film.x, smp.film().x);
                EXPECT_EQ(film.y, smp.film().y);
                // A 2D request where the cursor is at `time` (1D): padded, request 0; the cursor stays.
                const nile::value2 early = seq.get_2d();
                EXPECT_NE(early.x, std::get<nile::value2>(smp.get("lens")).x);
                EXPECT_EQ(seq.get_1d(), std::get<nile::value1>(smp.get("time")).x); // request 1
                const nile::value2 lens = seq.get_2d();                             // request 2
                EXPECT_EQ(lens.x, std::get<nile::value2>(smp.get("lens")).x);
                EXPECT_EQ(lens.y, std::get<nile::value2>(smp.get("lens")).y);
                EXPECT_EQ(seq.get_2d().y, v2("bounce", 0).y); // request 3
                EXPECT_EQ(seq.get_2d().x, v2("bounce", 1).x); // request 4
                // The cursor is at the disc, which no request matches: `after` is read by name only.
                const nile::value2 padded = seq.get_2d();
                EXPECT_NE(padded.x, std::get<nile::value2>(smp.get("after")).x);
                EXPECT_GE(padded.x, 0.0f);
                EXPECT_LT(padded.x, 1.0f);
                const float one = seq.get_1d();
                EXPECT_GE(one, 0.0f);
                EXPECT_LT(one, 1.0f);
                // Deterministic: the same sample again gives the same requests.
                seq.start_pixel_sample(x, y, i);
                EXPECT_EQ(seq.get_2d().x, early.x);
            }
}

TEST(Sequential, RequestsReadTheSpecInOrderWhileDomainsMatch) {
    expect_spec_order(typed{nile::image{3, 2}, 4});
}

TEST(Sequential, TheDynamicSamplerGivesTheSameRequests) {
    const typed t{nile::image{3, 2}, 4};
    const nile::dynamic_sampler d{nile::load_text(spec_text), nile::image{3, 2}, 4};
    expect_spec_order(d);
    nile::sequential a{t};
    nile::sequential b{d};
    for (std::uint64_t i = 0; i < 16; ++i) {
        a.start_pixel_sample(2, 1, i);
        b.start_pixel_sample(2, 1, i);
        for (int r = 0; r < 12; ++r) { // past the spec
            EXPECT_EQ(a.get_2d().x, b.get_2d().x);
            EXPECT_EQ(a.get_1d(), b.get_1d());
        }
    }
}

// Past the spec each request is its own padded dimension: per pixel a stratified set in s.
TEST(Sequential, RequestsPastTheSpecAreStratifiedPaddedDimensions) {
    const typed s{nile::image{2, 2}, 1};
    nile::sequential seq{s};
    std::array<int, 16> cells{};
    for (std::uint64_t i = 0; i < 16; ++i) {
        seq.start_pixel_sample(1, 0, i);
        float value = 0;
        for (int r = 0; r < 9; ++r) value = seq.get_1d(); // time, then eight padded requests
        ++cells[static_cast<std::size_t>(value * 16)];
    }
    for (const int c : cells) EXPECT_EQ(c, 1);
}

TEST(Sequential, ReadingBeforeASampleStartsIsAnError) {
    const typed s{nile::image{2, 2}};
    nile::sequential seq{s};
    EXPECT_THROW((void)seq.get_1d(), std::logic_error);
    EXPECT_THROW((void)seq.get_pixel_2d(), std::logic_error);
    EXPECT_THROW(seq.start_pixel_sample(2, 0, 0), std::out_of_range);
}

} // namespace
