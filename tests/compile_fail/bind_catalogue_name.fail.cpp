// NILE_EXPECT: the name is a catalogue element's: choose another name
// A user element bound under a catalogue name would silently replace that element wherever the
// spec names it; the control binds it under a name of its own.
#include "nile/sampler/sampler.hpp"

struct quadrants {
    static constexpr int digit_base = 4;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
    constexpr nile::fixed2 sample(std::uint32_t v, const nile::element_context&) const noexcept {
        return nile::deinterleave(v);
    }
};

#ifdef NILE_COMPILE_FAIL_CONTROL
using s = nile::sampler<"sampler s { dim 0 = mine as a; }", nile::bind<"mine", quadrants>>;
#else
using s = nile::sampler<"sampler s { dim 0 = start as a; }", nile::bind<"start", quadrants>>;
#endif

int main() {
    return static_cast<int>(s{nile::image{2, 2}}.spp()) - 16;
}
