// NILE_EXPECT: two binds have the same name
// Two user elements under one name: the spec could only ever reach the first; the control names
// them apart.
#include "nile/sampler/sampler.hpp"

template <int Shift>
struct quadrants {
    static constexpr int digit_base = 4;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr nile::fixed2 sample(std::uint32_t v, const nile::element_context&) const noexcept {
        return nile::deinterleave(v ^ (Shift << 30));
    }
};

#ifdef NILE_COMPILE_FAIL_CONTROL
using s = nile::sampler<"sampler s { dim 0 = mine as a; dim 1 = yours as b; }", nile::bind<"mine", quadrants<0>>,
                        nile::bind<"yours", quadrants<1>>>;
#else
using s = nile::sampler<"sampler s { dim 0 = mine as a; dim 1 = mine as b; }", nile::bind<"mine", quadrants<0>>,
                        nile::bind<"mine", quadrants<1>>>;
#endif

int main() {
    return static_cast<int>(s{nile::image{2, 2}}.spp()) - 16;
}
