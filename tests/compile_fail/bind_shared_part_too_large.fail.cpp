// NILE_EXPECT: nile::bind: the element.s shared_part must be trivially copyable and at most 8 bytes
// A user element sharing per-pixel work in a part larger than the 64-bit word a pixel handle keeps
// it in; the control shares a 4-byte part.
#include "nile/sampler/sampler.hpp"

#include <array>

struct wide_part {
#ifdef NILE_COMPILE_FAIL_CONTROL
    using shared_part = std::array<std::uint32_t, 1>;
#else
    using shared_part = std::array<std::uint32_t, 3>;
#endif
    static constexpr int digit_base = 2;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr shared_part shared(std::uint32_t v, const nile::element_context& c) const noexcept {
        return {v << c.log2_spp};
    }
    constexpr nile::fixed1 sample(std::uint32_t v, const nile::element_context& c,
                                  const shared_part& part) const noexcept {
        return {(v & nile::leading_bits(~0u, c.log2_spp)) | (part[0] >> c.log2_spp)};
    }
    constexpr nile::fixed1 sample(std::uint32_t v, const nile::element_context& c) const noexcept {
        return sample(v, c, shared(v, c));
    }
};

using s = nile::sampler<"sampler s { dim 0 = mine as a; }", nile::bind<"mine", wide_part>>;

int main() {
    return static_cast<int>(s{nile::image{2, 2}}.spp()) - 16;
}
