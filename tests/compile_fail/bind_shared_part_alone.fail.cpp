// NILE_EXPECT: nile::bind: the element names a shared_part but not shared
// A user element that names a shared part but does not compute it: it would silently share
// nothing. The control adds shared(V, context) and sample(V, context, part).
#include "nile/sampler/sampler.hpp"

struct half_shared {
    using shared_part = std::uint32_t;
    static constexpr int digit_base = 2;
    static constexpr nile::order_proof order = nile::order_proof::by_construction;
#ifdef NILE_COMPILE_FAIL_CONTROL
    constexpr shared_part shared(std::uint32_t, const nile::element_context& c) const noexcept {
        return static_cast<std::uint32_t>(c.seed);
    }
    constexpr nile::fixed1 sample(std::uint32_t v, const nile::element_context&, shared_part part) const noexcept {
        return {v ^ part};
    }
#endif
    constexpr nile::fixed1 sample(std::uint32_t v, const nile::element_context& c) const noexcept {
        return {v ^ static_cast<std::uint32_t>(c.seed)};
    }
};

using s = nile::sampler<"sampler s { dim 0 = mine as a; }", nile::bind<"mine", half_shared>>;

int main() {
    return static_cast<int>(s{nile::image{2, 2}}.spp()) - 16;
}
