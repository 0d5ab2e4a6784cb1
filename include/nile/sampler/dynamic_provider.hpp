// A provider chosen at run time: the dynamic sampler's stand-in for a provider template argument.
// It forwards digits() to the concrete provider, so an element instantiated with it computes
// exactly what the typed sampler's instantiation with the concrete type computes.
#pragma once

#include "nile/element/element.hpp"

#include <cstdint>
#include <memory>
#include <utility>

namespace nile {

class dynamic_provider {
public:
    /// Providers act on the base-4 digits of 2D hosts (the spec checks reject any other).
    static constexpr int digit_base = 4;

    template <square_provider P>
    static dynamic_provider of(P provider) {
        return dynamic_provider{std::make_shared<const model<P>>(std::move(provider))};
    }

    std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept { return impl_->digits(v, c); }

    /// Hosts take the finest bits of their jitter from the jitter provider's sample.
    fixed2 sample(std::uint32_t v, const element_context& c) const noexcept { return impl_->sample(v, c); }

private:
    struct interface {
        virtual ~interface() = default;
        virtual std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept = 0;
        virtual fixed2 sample(std::uint32_t v, const element_context& c) const noexcept = 0;
    };
    template <class P>
    struct model final : interface {
        explicit model(P p) : provider{std::move(p)} {}
        std::uint32_t digits(std::uint32_t v, const element_context& c) const noexcept override {
            return provider.digits(v, c);
        }
        fixed2 sample(std::uint32_t v, const element_context& c) const noexcept override {
            return provider.sample(v, c);
        }
        P provider;
    };

    explicit dynamic_provider(std::shared_ptr<const interface> impl) : impl_{std::move(impl)} {}
    std::shared_ptr<const interface> impl_;
};

static_assert(square_provider<dynamic_provider>);

} // namespace nile
