// nile::sampler<spec>: a spec written in C++ compiled into a specialised sampler type (DESIGN §7).
// The spec is parsed, checked and compiled into its plan (compile.hpp) while the program
// compiles, each subspace's element is a type built from the plan, and get<"name">() computes
// that subspace only: one Z-index, one SZ dimension (two for a pair), one element. The handles
// are the front both samplers share (front.hpp); nothing allocates. The sampler keeps every
// element's seeds and the pixel handle its pixel's sequence values (sampler_core.hpp), which get
// would otherwise derive on every call.
#pragma once

#include "nile/element/static_order.hpp"
#include "nile/sampler/bind.hpp"
#include "nile/sampler/compile.hpp"
#include "nile/sampler/element_factory.hpp"
#include "nile/sampler/front.hpp"
#include "nile/sampler/plan.hpp"
#include "nile/sampler/sampler_core.hpp"
#include "nile/sampler/subspace.hpp"
#include "nile/sequence/sz.hpp"
#include "nile/spec/diagnose.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

namespace nile {

/// A spec's text as a type whose template arguments are its characters (its terminating NUL
/// included), the typed sampler's first template argument. Not the fixed_string itself: nvcc's host
/// stub of a kernel spells the kernel's template arguments and the types a device lambda captures,
/// and it spells a class-type argument holding an array as `fixed_string<N>{char [N]{...}}`, which
/// g++ does not parse, so no kernel template could take a sampler (docs/GPU.md). Characters it
/// spells as characters.
template <char... Text>
struct spec_text {
    static constexpr fixed_string<sizeof...(Text)> value{{Text...}};
};

namespace detail {
/// The plan of the checked spec Text under the sampler's rules, compiled while the program
/// compiles; empty for a bad spec, whose one error checked_spec reports.
template <class Text, class... Binds>
inline constexpr sampler_plan typed_plan = [] {
    constexpr const spec::spec_ast& ast = spec::checked_ast<Text::value, sampler_rules<Binds...>>;
    return ast.ok() ? compile<sampler_rules<Binds...>>(ast) : sampler_plan{};
}();

/// Spec's spec_text: a member type, which nvcc's host pass spells as the type it names.
template <fixed_string Spec>
struct spec_text_of {
    template <class Indices>
    struct of;
    template <std::size_t... I>
    struct of<std::index_sequence<I...>> {
        using type = spec_text<Spec.data[I]...>;
    };
    using type = typename of<std::make_index_sequence<sizeof(Spec.data)>>::type;
};
} // namespace detail

template <class Text, class... Binds>
class typed_sampler : public sampler_front<typed_sampler<Text, Binds...>> {
public:
    static constexpr bool typed = true;
    // auto&: nvcc's front end takes a `const spec::spec_ast&` member here for initialised twice.
    /// The checked spec the sampler was compiled from.
    static constexpr auto& ast = spec::checked_ast<Text::value, detail::sampler_rules<Binds...>>;
    /// Its plan, all that the sampler reads of it (empty for a bad spec, whose error is reported).
    static constexpr auto& plan = detail::typed_plan<Text, Binds...>;
    static constexpr bool valid_spec = ast.ok();
    static constexpr sampler_settings defaults = plan.settings;
    /// How many bindings the spec has (a constant that device code may read, unlike the plan).
    static constexpr std::size_t binding_count = plan.binding_count;

    /// The SZ dimensions [0, cached_dimensions) whose sequence values a pixel handle keeps.
    static constexpr std::size_t cached_dimensions = cached_dimensions_of(plan);

    using pixel_handle = nile::pixel_handle<typed_sampler>;
    /// A sample of a named pixel handle (front.hpp: lifetimes).
    using sample_handle = nile::sample_handle<typed_sampler, const pixel_handle*>;

    /// Where each binding's elements' seeds start in the sampler's table of them.
    static constexpr std::array<std::size_t, plan.binding_count + 1> seed_offsets = [] {
        std::array<std::size_t, plan.binding_count + 1> out{};
        for (std::size_t i = 0; i < plan.binding_count; ++i) out[i + 1] = out[i] + plan.bindings[i].facts.count;
        return out;
    }();

    explicit typed_sampler(image img) : typed_sampler(img, defaults.seed) {}
    typed_sampler(image img, std::uint64_t seed) : typed_sampler(img, seed, samples_per_pixel{defaults.spp}) {}
    typed_sampler(image img, std::uint64_t seed, samples_per_pixel spp)
        : sampler_front<typed_sampler>{
              sampler_core{plan, sequence_of<defaults.sequence>::tables(), img, seed, spp.value}} {
        for (std::size_t b = 0; b < plan.binding_count; ++b)
            for (std::size_t i = 0; i < plan.bindings[b].facts.count; ++i)
                seeds_[seed_offsets[b] + i] = this->core().seeds(plan.bindings[b].facts.dimension(i));
    }

private:
    friend sampler_front<typed_sampler>;
    using values = pixel_values<cached_dimensions>;

    const sampler_plan& compiled_plan() const noexcept { return plan; }
    typed_sampler with_seed(std::uint64_t s) const { return {this->frame(), s, samples_per_pixel{this->spp()}}; }

    /// Binding `Binding`'s element. Made in a function of the class rather than in the gets, so
    /// that device code reads the plan, host data, only through constexpr calls (docs/GPU.md).
    template <int Binding>
    static constexpr auto element_of() {
        return detail::make_element<plan, plan.bindings[Binding].root, Binds...>();
    }
    /// Binding `Binding`'s facts, read from the plan in a constexpr call for the same reason.
    template <int Binding>
    static constexpr binding_facts facts_of() {
        return plan.bindings[Binding].facts;
    }

    /// A pixel's sequence values and the shared parts of its elements in the cached dimensions.
    NILE_HOST_DEVICE values values_of(const zindex::pixel_key& key) const {
#if defined(__CUDA_ARCH__)
        static_assert(defaults.sequence == sequence_kind::sz,
                      "nile: on a GPU a sampler's sequence is SZ: the Sobol' table (Boost's 3667 dimensions, "
                      "built at first use on the host) has no device copy (docs/GPU.md)");
#endif
        values v = this->core().template pixel<cached_dimensions>(key, cached_dimensions);
        [&]<std::size_t... Binding>(std::index_sequence<Binding...>) {
            (share<static_cast<int>(Binding)>(v), ...);
        }
        (std::make_index_sequence<binding_count>{});
        return v;
    }

    template <int Binding>
    NILE_HOST_DEVICE void share(values& v) const {
        // Constants copied out of the class's tables, which are host data to device code.
        constexpr binding_facts f = facts_of<Binding>();
        constexpr std::size_t seeds = seed_offsets[Binding];
        this->core().share(element_of<Binding>(), f, &seeds_[seeds], cached_dimensions, v);
    }

    template <int Binding>
    NILE_HOST_DEVICE auto evaluate(std::size_t i, const values& v, const sample_position& at) const {
        constexpr binding_facts f = facts_of<Binding>();
        constexpr std::size_t seeds = seed_offsets[Binding];
        return this->core().template evaluate<f.pair>(element_of<Binding>(), f.dimension(i), seeds_[seeds + i], v, at);
    }

    template <int Binding, class Value>
    void fill(std::size_t i, const values& v, std::span<const sample_position> at, Value* out) const {
        constexpr binding_facts f = facts_of<Binding>();
        this->core().template fill<f.pair>(element_of<Binding>(), f.dimension(i), seeds_[seed_offsets[Binding] + i], v,
                                           at, out);
    }

    /// Binding `binding` chosen at run time (a get by entry or by a run-time name).
    any_value evaluate(int binding, std::size_t i, const values& v, const sample_position& at) const {
        any_value out;
        [&]<std::size_t... Binding>(std::index_sequence<Binding...>) {
            (void)((binding == static_cast<int>(Binding) &&
                    (out = evaluate<static_cast<int>(Binding)>(i, v, at), true)) ||
                   ...);
        }
        (std::make_index_sequence<binding_count>{});
        return out;
    }

    std::array<element_seeds, seed_offsets.back()> seeds_{}; // of every element, binding by binding
};

namespace detail {

/// Instantiates require_static_order for each binding's element type at its first dimension, so a
/// violation is a compile error naming the type, the dimension and the level. A spec with an error
/// has been reported already (checked_spec): its element types are not built, which would only
/// bury that one message under errors about elements that do not exist.
template <fixed_string Spec, class... Binds, std::size_t... Binding>
consteval bool elements_have_static_order(std::index_sequence<Binding...>) {
    if constexpr (!spec::checked_spec<Spec, sampler_rules<Binds...>>::ast.ok()) {
        return true;
    } else {
        using text = typename spec_text_of<Spec>::type;
        constexpr const sampler_plan& plan = typed_plan<text, Binds...>;
        return (require_static_order<decltype(make_element<plan, plan.bindings[Binding].root, Binds...>()),
                                     static_cast<int>(plan.bindings[Binding].facts.first)> &&
                ...);
    }
}

// Deriving from checked_spec instantiates its static assertion, so a bad spec is reported where
// the alias below is named, before any member of the sampler is; then the element types' order.
template <fixed_string Spec, class... Binds>
struct checked_sampler : spec::checked_spec<Spec, sampler_rules<Binds...>> {
    static_assert(elements_have_static_order<Spec, Binds...>(
        std::make_index_sequence<spec::checked_spec<Spec, sampler_rules<Binds...>>::ast.binding_count>{}));
    static_assert(
        requires { sequence_of<typed_plan<typename spec_text_of<Spec>::type, Binds...>.settings.sequence>::tables(); },
        "nile: a spec with `sequence sobol` needs #include <nile/sequence/sobol.hpp>: the Sobol' "
        "table is left out of <nile/nile.hpp> for the specs that do not use it");
    using type = typed_sampler<typename spec_text_of<Spec>::type, Binds...>;
};

} // namespace detail

/// The checked, specialised sampler type of a spec: naming it with a bad spec fails right there.
template <fixed_string Spec, class... Binds>
using sampler = typename detail::checked_sampler<Spec, Binds...>::type;

} // namespace nile
