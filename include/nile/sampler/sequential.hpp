// nile::sequential: a sampler read pbrt-style, for renderers written against a sequential sampler
// (DESIGN §7): start_pixel_sample(x, y, i), then get_pixel_2d(), get_1d(), get_2d() in the
// integrator's order. get_pixel_2d() is film() bit for bit. One cursor walks the spec's
// subspaces in declaration order (arrays element by element): a request takes the next subspace
// when its domain matches ([0,1) for get_1d, [0,1)² for get_2d; disc, triangle, O2 and user
// elements never match) and advances the cursor; otherwise it is served from a padded dimension
// keyed by the request's position (padded.hpp) and the cursor stays. Past the spec every request is
// padded, so a renderer never runs out of dimensions.
//
// Not in <nile/nile.hpp>: include <nile/sampler/sequential.hpp>. Like a pbrt sampler, one per
// thread; it refers to its sampler, which must outlive it.
#pragma once

#include "nile/core/hash.hpp"
#include "nile/element/catalogue.hpp"
#include "nile/element/value.hpp"
#include "nile/pixel/image.hpp"
#include "nile/sampler/front.hpp"
#include "nile/sampler/subspace.hpp"
#include "nile/sampler/subspace_list.hpp"
#include "nile/spec/registry.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

namespace nile {

template <class Sampler>
class sequential {
public:
    explicit sequential(const Sampler& sampler) : sampler_{&sampler} {
        const sampler_plan& plan = plan_of(sampler);
        for (subspace_entry& e : list_subspaces(plan)) {
            domains_.push_back(domain_of(plan, e));
            entries_.push_back(std::move(e));
        }
    }

    /// Starts sample i of pixel (x, y) (any integer types; std::out_of_range outside the image):
    /// the next request reads the spec's first subspace again.
    template <image_integer X, image_integer Y>
    void start_pixel_sample(X x, Y y, std::uint64_t i) {
        const pixel_position p = sampler_->frame().checked_pixel(x, y);
        if (!pixel_ || p.x != at_.x || p.y != at_.y) {
            pixel_.emplace(sampler_->pixel(p.x, p.y)); // a pixel's values are computed once for its samples
            at_ = p;
        }
        sample_ = i;
        cursor_ = 0;
        requests_ = 0;
    }

    /// The position inside the pixel, film() of the sample.
    value2 get_pixel_2d() const { return current().film(); }

    float get_1d() {
        if (const auto e = take(domain::one_d)) return std::get<value1>(current().get(*e)).x;
        return current().template padded<1>(padded_key()).x;
    }

    value2 get_2d() {
        if (const auto e = take(domain::two_d)) return std::get<value2>(current().get(*e));
        return current().template padded<2>(padded_key());
    }

private:
    enum class domain : std::uint8_t { one_d, two_d, other };

    static const sampler_plan& plan_of(const Sampler& sampler) noexcept {
        if constexpr (Sampler::typed)
            return Sampler::plan;
        else
            return sampler.plan();
    }

    /// [0,1) for 1D catalogue elements, [0,1)² for square 2D ones; anything else (a pair, disc,
    /// triangle, a user element the catalogue does not describe) only by name.
    static domain domain_of(const sampler_plan& plan, const subspace_entry& e) {
        const std::size_t listed = plan.nodes[plan.bindings[e.binding].root].catalogue_index;
        if (e.pair || listed >= catalogue_rules::elements.size()) return domain::other;
        const spec::element_info* info = &catalogue_rules::elements[listed];
        if (info->binding != spec::binds::dim) return domain::other;
        if (info->base == 2) return domain::one_d;
        return info->square ? domain::two_d : domain::other;
    }

    auto current() const {
        if (!pixel_) throw std::logic_error("nile::sequential: call start_pixel_sample before reading a sample");
        return pixel_->sample(sample_);
    }

    /// The entry the next request reads when its domain is `want` (advancing the cursor), or null.
    const subspace_entry* take(domain want) {
        if (cursor_ < entries_.size() && domains_[cursor_] == want) {
            ++requests_;
            return &entries_[cursor_++];
        }
        return nullptr;
    }

    /// The key of the request served from a padded dimension: its position among the sample's
    /// requests, apart from the small keys an integrator would pick for its own padded calls.
    std::uint64_t padded_key() { return hash_combine(0x5e9e47a1d0c0ffeeull, requests_++); }

    const Sampler* sampler_;
    std::vector<subspace_entry> entries_;
    std::vector<domain> domains_;
    std::optional<pixel_handle<Sampler>> pixel_;
    pixel_position at_{};
    std::uint64_t sample_ = 0;
    std::size_t cursor_ = 0;
    std::uint64_t requests_ = 0;
};

} // namespace nile
