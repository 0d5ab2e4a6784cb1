// nile::sampler<spec>: a spec written in C++ compiled into a specialised sampler type (DESIGN §7).
// The spec is parsed and checked while the program compiles, each subspace's element is a type,
// and get<"name">() computes that subspace only: one Z-index, one SZ dimension (two for a pair),
// one element. Pixel and sample handles hold copies of the sampler; nothing allocates. The
// sampler keeps each scalar subspace's seeds and the pixel handle its pixel's sequence values
// (sampler_core.hpp), which get would otherwise derive on every call.
#pragma once

#include "nile/element/static_order.hpp"
#include "nile/sampler/bind.hpp"
#include "nile/sampler/dynamic_sampler.hpp"
#include "nile/sampler/element_factory.hpp"
#include "nile/sampler/layout.hpp"
#include "nile/sampler/sampler_core.hpp"
#include "nile/spec/diagnose.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace nile {

using spec::fixed_string;

namespace detail {

/// Instantiated for a name the spec does not define: the compiler prints the name. (The condition
/// depends on Name so that it fails only here, and it holds for no name, the empty one included.)
template <fixed_string Name>
struct no_subspace_named {
    static_assert(Name.size() == ~std::size_t{0}, "nile: the spec defines no subspace of this name");
    static constexpr bool reported = true;
};

} // namespace detail

template <fixed_string Spec, class... Binds>
class typed_sampler {
public:
    static constexpr const spec::spec_ast& ast = spec::checked_ast<Spec, detail::sampler_rules<Binds...>>;
    static constexpr sampler_settings defaults = settings_of(ast);
    static constexpr std::array<binding_facts, ast.binding_count> facts = [] {
        std::array<binding_facts, ast.binding_count> out{};
        for (std::size_t i = 0; i < ast.binding_count; ++i) out[i] = facts_of(ast, ast.bindings[i]);
        return out;
    }();

    /// The SZ dimensions [0, cached_dimensions) whose sequence values a pixel handle keeps.
    static constexpr std::size_t cached_dimensions = cached_dimensions_of(ast);

    explicit typed_sampler(image img) : typed_sampler(img, defaults.seed) {}
    typed_sampler(image img, std::uint64_t seed) : typed_sampler(img, seed, samples_per_pixel{defaults.spp}) {}
    typed_sampler(image img, std::uint64_t seed, samples_per_pixel spp)
        : core_{ast, img, seed, spp.value, detail::sampler_rules<Binds...>{}} {
        for (std::size_t i = 0; i < ast.binding_count; ++i)
            if (facts[i].scalar()) seeds_[i] = core_.seeds(facts[i].first);
    }

    std::uint32_t spp() const noexcept { return core_.indexer().spp(); }
    std::uint64_t seed() const noexcept { return core_.seed(); }
    const nile::image& frame() const noexcept { return core_.indexer().frame(); }

    class sample_handle;

    /// The samples of one pixel; holds the pixel's part of the Z-index and its sequence values.
    class pixel_handle {
    public:
        sample_handle sample(std::uint64_t s) const { return {sampler_, key_, values_, s}; }

    private:
        friend typed_sampler;
        pixel_handle(const typed_sampler& sampler, zindex::pixel_key key)
            : sampler_{sampler}, key_{key}, values_{sampler.values_of(key, std::make_index_sequence<ast.binding_count>{})} {}
        typed_sampler sampler_;
        zindex::pixel_key key_;
        pixel_values<cached_dimensions> values_;
    };

    /// One sample: its composite index, shared by every subspace.
    class sample_handle {
    public:
        /// Position inside the pixel, [0, 1)².
        value2 film() const noexcept { return sampler_.core_.film(at_.s, at_.n); }

        template <fixed_string Name>
        auto get() const {
            constexpr subspace_location at = find_subspace(ast, Name.view());
            if constexpr (!at.found()) {
                static_assert(detail::no_subspace_named<Name>::reported);
            } else {
                static_assert(!is_array(ast.bindings[at.binding]),
                              "nile: this subspace is an array: use get<\"name\">(index)");
                return sampler_.template evaluate<at.binding>(at.first, at_);
            }
        }

        /// Element `index` of an array subspace (`bounce[index]`).
        template <fixed_string Name>
        auto get(std::size_t index) const {
            constexpr subspace_location at = find_subspace(ast, Name.view());
            if constexpr (!at.found()) {
                static_assert(detail::no_subspace_named<Name>::reported);
            } else {
                static_assert(is_array(ast.bindings[at.binding]),
                              "nile: this subspace is not an array: use get<\"name\">() without an index");
                if (index >= at.count)
                    throw std::out_of_range("nile: index " + std::to_string(index) + " of a " +
                                            std::to_string(at.count) + "-element subspace array");
                return sampler_.template evaluate<at.binding>(index, at_);
            }
        }

        /// Any subspace, chosen at run time (for tools that list a spec's subspaces).
        any_value get(const subspace_entry& entry) const {
            check_entry(facts.data(), facts.size(), entry);
            return dispatch(entry, std::make_index_sequence<ast.binding_count>{});
        }

        std::uint64_t index() const noexcept { return at_.n; }

    private:
        template <std::size_t... Binding>
        any_value dispatch(const subspace_entry& entry, std::index_sequence<Binding...>) const {
            any_value out;
            (void)((entry.binding == static_cast<int>(Binding) &&
                    (out = sampler_.template evaluate<static_cast<int>(Binding)>(entry.index, at_), true)) ||
                   ...);
            return out;
        }

        friend pixel_handle;
        // The state is built in place: a copy of it, just written, would be read back whole before
        // its narrow stores had landed (a store-forwarding stall on every sample).
        sample_handle(const typed_sampler& sampler, const zindex::pixel_key& key,
                      const pixel_values<cached_dimensions>& values, std::uint64_t s)
            : sampler_{sampler}, at_{sampler.core_.sample(key, values, s)} {}
        typed_sampler sampler_;
        sample_state<cached_dimensions> at_;
    };

    /// Pixel (x, y) of any integer types; std::out_of_range outside the image.
    template <image_integer X, image_integer Y>
    pixel_handle pixel(X x, Y y) const {
        const pixel_position p = frame().checked_pixel(x, y);
        return {*this, core_.indexer().pixel(p.x, p.y)};
    }

private:
    /// A pixel's sequence values and the shared parts of its elements in the cached dimensions.
    template <std::size_t... Binding>
    pixel_values<cached_dimensions> values_of(const zindex::pixel_key& key, std::index_sequence<Binding...>) const {
        pixel_values<cached_dimensions> values = core_.template pixel<cached_dimensions>(key, cached_dimensions);
        (share<static_cast<int>(Binding)>(values), ...);
        return values;
    }

    template <int Binding>
    void share(pixel_values<cached_dimensions>& values) const {
        core_.share(detail::make_element<ast, ast.bindings[Binding].root, Binds...>(), facts[Binding], seeds_[Binding],
                    cached_dimensions, values);
    }

    template <int Binding>
    auto evaluate(std::size_t i, const sample_state<cached_dimensions>& at) const {
        constexpr binding_facts f = facts[Binding];
        return core_.template evaluate<f.pair>(detail::make_element<ast, ast.bindings[Binding].root, Binds...>(),
                                               f.dimension(i), kept_seeds(f, seeds_[Binding]), at);
    }

    sampler_core core_;
    std::array<element_seeds, ast.binding_count> seeds_{}; // of the scalar bindings
};

namespace detail {

/// Instantiates require_static_order for each binding's element type at its first dimension, so a
/// violation is a compile error naming the type, the dimension and the level. A spec with an error
/// has been reported already (checked_spec): its element types are not built, which would only
/// bury that one message under errors about elements that do not exist.
template <const spec::spec_ast& Ast, class... Binds, std::size_t... Binding>
consteval bool elements_have_static_order(std::index_sequence<Binding...>) {
    if constexpr (!Ast.ok()) {
        return true;
    } else {
        return (require_static_order<decltype(make_element<Ast, Ast.bindings[Binding].root, Binds...>()),
                                     static_cast<int>(Ast.bindings[Binding].first.value)> &&
                ...);
    }
}

// Deriving from checked_spec instantiates its static assertion, so a bad spec is reported where
// the alias below is named, before any member of the sampler is; then the element types' order.
template <fixed_string Spec, class... Binds>
struct checked_sampler : spec::checked_spec<Spec, sampler_rules<Binds...>> {
    static_assert(elements_have_static_order<spec::checked_spec<Spec, sampler_rules<Binds...>>::ast, Binds...>(
        std::make_index_sequence<spec::checked_spec<Spec, sampler_rules<Binds...>>::ast.binding_count>{}));
    using type = typed_sampler<Spec, Binds...>;
};

} // namespace detail

/// The checked, specialised sampler type of a spec: naming it with a bad spec fails right there.
template <fixed_string Spec, class... Binds>
using sampler = typename detail::checked_sampler<Spec, Binds...>::type;

/// get<"name">(sample) as a free function, for use in templates.
template <fixed_string Name, class Sample>
auto get(const Sample& sample) {
    return sample.template get<Name>();
}

template <fixed_string Name, class Sample>
auto get(const Sample& sample, std::size_t index) {
    return sample.template get<Name>(index);
}

} // namespace nile
