// Every value of a typed sampler's sample as a renderer's kernel reads it: film(), then each
// subspace by name in binding order (get<"name">() and get<"name">(k), as list_subspaces lists
// them), then two padded dimensions, each float component in turn. The same code on the host and
// on the device, so the GPU tests compare the two component by component.
#pragma once

#include "nile/core/device.hpp"
#include "nile/sampler/sampler.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>

namespace nile::test {

namespace detail {

/// The name of element `Element` of binding `Binding` (the library's, subspace.hpp).
template <class Sampler, std::size_t Binding, std::size_t Element>
constexpr nile::detail::subspace_name name_text = nile::detail::subspace_name_of(Sampler::plan.bindings[Binding],
                                                                                 Element);

/// get<>'s template argument for that name.
template <class Sampler, std::size_t Binding, std::size_t Element>
constexpr auto subspace_name() {
    constexpr nile::detail::subspace_name n = name_text<Sampler, Binding, Element>;
    char text[n.size + 1]{};
    for (std::size_t i = 0; i < n.size; ++i) text[i] = n.text[i];
    return fixed_string<n.size + 1>{text};
}

// Read in constexpr calls, so that device code reads the plan (host data) only while compiling.
template <class Sampler, std::size_t Binding>
constexpr bool binding_is_array() {
    return Sampler::plan.bindings[Binding].array;
}
template <class Sampler, std::size_t Binding>
constexpr std::size_t binding_elements() {
    return Sampler::plan.bindings[Binding].facts.count;
}
template <class Sampler>
constexpr std::size_t binding_count() {
    return Sampler::plan.binding_count;
}

template <class F>
NILE_HOST_DEVICE void each_component(const value1& v, F& f) {
    f(v.x);
}
template <class F>
NILE_HOST_DEVICE void each_component(const value2& v, F& f) {
    f(v.x);
    f(v.y);
}
template <class F>
NILE_HOST_DEVICE void each_component(const value3& v, F& f) {
    f(v.x);
    f(v.y);
    f(v.z);
}

template <class Sampler, std::size_t Binding, class Sample, class F>
NILE_HOST_DEVICE void each_binding_value(const Sample& sample, F& f) {
    if constexpr (binding_is_array<Sampler, Binding>()) {
        for (std::size_t k = 0; k < binding_elements<Sampler, Binding>(); ++k)
            each_component(sample.template get<subspace_name<Sampler, Binding, 0>()>(k), f);
    } else {
        [&]<std::size_t... Element>(std::index_sequence<Element...>) {
            (each_component(sample.template get<subspace_name<Sampler, Binding, Element>()>(), f), ...);
        }
        (std::make_index_sequence<binding_elements<Sampler, Binding>()>{});
    }
}

} // namespace detail

/// f(component) for every float of the sample's values, in the order of the header comment.
template <class Sampler, class Sample, class F>
NILE_HOST_DEVICE void each_value(const Sample& sample, F&& f) {
    detail::each_component(sample.film(), f);
    [&]<std::size_t... Binding>(std::index_sequence<Binding...>) {
        (detail::each_binding_value<Sampler, Binding>(sample, f), ...);
    }
    (std::make_index_sequence<detail::binding_count<Sampler>()>{});
    detail::each_component(sample.template padded<1>(0x7061646431ull), f); // "padd1"
    detail::each_component(sample.template padded<2>(0x7061646432ull), f);
}

} // namespace nile::test
