// NILE_EXPECT: digit_base must be 2 \(a 1D element
// A user element whose digits are neither binary (1D) nor base 4 (2D): V's digits have no such
// reading; the control declares base 4.
#include "nile/sampler/sampler.hpp"

struct quadrants {
#ifdef NILE_COMPILE_FAIL_CONTROL
    static constexpr int digit_base = 4;
#else
    static constexpr int digit_base = 3;
#endif
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr nile::fixed2 sample(std::uint32_t v, const nile::element_context&) const noexcept {
        return nile::deinterleave(v);
    }
};

using s = nile::sampler<"sampler s { dim 0 = mine as a; }", nile::bind<"mine", quadrants>>;

int main() {
    return static_cast<int>(s{nile::image{2, 2}}.spp()) - 16;
}
