// nile::dynamic_sampler: a sampler built at run time from a spec's AST (a spec file read by
// nile::load, in nile::runtime), with the typed sampler's front (front.hpp) but subspaces named
// only at run time. It evaluates through the same sampler_core and the same element types, so its
// values equal the typed sampler's bit for bit for the same spec, image and seed.
#pragma once

#include "nile/element/catalogue.hpp"
#include "nile/sampler/dynamic_elements.hpp"
#include "nile/sampler/front.hpp"
#include "nile/sampler/layout.hpp"
#include "nile/sampler/sampler_core.hpp"
#include "nile/sampler/subspace.hpp"
#include "nile/sampler/subspace_list.hpp"
#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"
#include "nile/spec/ast.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace nile {

/// A checked spec held for dynamic samplers (cheap to copy).
class dynamic_spec {
public:
    /// Throws std::invalid_argument when the AST carries an error or fails the spec checks with
    /// static interval order: an AST from parse<> without the catalogue hook, or one edited by
    /// hand, is checked here, not trusted.
    explicit dynamic_spec(const spec::spec_ast& ast) : ast_{std::make_shared<const spec::spec_ast>(ast)} {
        if (!ast.ok()) throw std::invalid_argument("nile: a dynamic sampler needs a valid spec");
        if (const spec::error e = spec::check<catalogue_rules>(ast))
            throw std::invalid_argument("nile: a dynamic sampler needs a valid spec: " + std::string{e.message()} +
                                        " (line " + std::to_string(e.at.line) + ", column " +
                                        std::to_string(e.at.column) + ")");
    }
    const spec::spec_ast& ast() const noexcept { return *ast_; }

private:
    std::shared_ptr<const spec::spec_ast> ast_;
};

class dynamic_sampler : public sampler_front<dynamic_sampler> {
public:
    static constexpr bool typed = false;
    /// The most SZ dimensions whose sequence values a pixel handle keeps; it keeps
    /// [0, cached_dimensions_of(spec)), as the typed sampler does.
    static constexpr std::size_t cached_dimensions = max_cached_dimensions;

    using pixel_handle = nile::pixel_handle<dynamic_sampler>;
    /// A sample of a named pixel handle (front.hpp: lifetimes).
    using sample_handle = nile::sample_handle<dynamic_sampler, const pixel_handle*>;

    dynamic_sampler(dynamic_spec spec, image img) : dynamic_sampler(spec, img, settings_of(spec.ast()).seed) {}
    dynamic_sampler(dynamic_spec spec, image img, std::uint64_t seed)
        : dynamic_sampler(spec, img, seed, samples_per_pixel{settings_of(spec.ast()).spp}) {}
    dynamic_sampler(dynamic_spec spec, image img, std::uint64_t seed, samples_per_pixel spp)
        : sampler_front<dynamic_sampler>{sampler_core{spec.ast(), sequence_for(spec.ast()), img, seed, spp.value}},
          spec_{std::move(spec)},
          bank_{make_bank(spec_.ast(), core())},
          slots_{bank_->slots.data()},
          facts_{bank_->facts.data()},
          cached_{cached_dimensions_of(spec_.ast())} {}

    const spec::spec_ast& ast() const noexcept { return spec_.ast(); }

private:
    friend sampler_front<dynamic_sampler>;
    using values = pixel_values<cached_dimensions>;

    const spec::spec_ast& spec_ast() const noexcept { return spec_.ast(); }

    static sequence_tables sequence_for(const spec::spec_ast& ast) noexcept {
        return settings_of(ast).sequence == sequence_kind::sz ? sequence_of<sequence_kind::sz>::tables()
                                                              : sequence_of<sequence_kind::sobol>::tables();
    }
    const binding_facts* binding_table() const noexcept { return facts_; }
    dynamic_sampler with_seed(std::uint64_t s) const { return {spec_, frame(), s, samples_per_pixel{spp()}}; }

    /// A pixel's sequence values and the shared parts of its elements in the cached dimensions.
    values values_of(const zindex::pixel_key& key) const {
        values v = core().pixel<cached_dimensions>(key, cached_);
        for (std::size_t b = 0; b < ast().binding_count; ++b) {
            const binding_slot& slot = slots_[b];
            if (slot.share != nullptr) slot.share(slot.element.get(), core(), facts_[b], slot.seeds.data(), cached_, v);
        }
        return v;
    }

    any_value evaluate(int binding, std::size_t i, const values& v, const sample_position& at) const {
        const auto b = static_cast<std::size_t>(binding);
        const binding_slot& slot = slots_[b];
        const binding_facts& facts = facts_[b];
        any_value out;
        slot.evaluate(slot.element.get(), core(), facts.dimension(i), slot.seeds[i], v, at, out);
        return out;
    }

    // What the sampler keeps of each binding, built once: its element object with its providers
    // (type-erased), the function that evaluates it through the same sampler_core::evaluate as in
    // the typed sampler, the one that keeps its shared part in a pixel's values (null for elements
    // that are not pixel_sharing), and the seeds of each of its elements, as the typed sampler
    // keeps them. Plain function pointers: a get makes one indirect call. The evaluator
    // writes its value into the caller's any_value rather than returning it: a std::variant
    // returned in registers is built with narrow stores and reloaded whole, a store-forwarding
    // stall that cost the dynamic `raw` get about 8 ns (docs/BENCHMARKS.md). The facts are a
    // table of their own, which check_entry reads.
    using evaluator = void (*)(const void*, const sampler_core&, std::uint64_t, const element_seeds&, const values&,
                               const sample_position&, any_value&);
    using sharer = void (*)(const void*, const sampler_core&, const binding_facts&, const element_seeds*, std::size_t,
                            values&);
    struct binding_slot {
        std::shared_ptr<const void> element;
        evaluator evaluate;
        sharer share;
        std::vector<element_seeds> seeds; // of each of the binding's elements
    };
    struct binding_bank {
        std::vector<binding_slot> slots;
        std::vector<binding_facts> facts;
    };

    template <class Element, bool Pair>
    static void evaluate_as(const void* element, const sampler_core& core, std::uint64_t d, const element_seeds& seeds,
                            const values& v, const sample_position& at, any_value& out) {
        out = core.evaluate<Pair>(*static_cast<const Element*>(element), d, seeds, v, at);
    }

    template <class Element>
    static void share_as(const void* element, const sampler_core& core, const binding_facts& facts,
                         const element_seeds* seeds, std::size_t count, values& v) {
        core.share(*static_cast<const Element*>(element), facts, seeds, count, v);
    }

    static std::shared_ptr<const binding_bank> make_bank(const spec::spec_ast& ast, const sampler_core& seeds_of) {
        auto bank = std::make_shared<binding_bank>();
        for (std::size_t i = 0; i < ast.binding_count; ++i) {
            const binding_facts facts = facts_of(ast, ast.bindings[i]);
            bank->facts.push_back(facts);
            bank->slots.push_back(visit_dynamic_element(ast, ast.bindings[i].root, [&](const auto& element) {
                using element_type = std::decay_t<decltype(element)>;
                binding_slot slot{std::make_shared<const element_type>(element), nullptr, nullptr, {}};
                for (std::size_t k = 0; k < facts.count; ++k) slot.seeds.push_back(seeds_of.seeds(facts.dimension(k)));
                if constexpr (pair_element<element_type>)
                    if (facts.pair) slot.evaluate = &evaluate_as<element_type, true>;
                if constexpr (dim_element<element_type>) {
                    if (!facts.pair) slot.evaluate = &evaluate_as<element_type, false>;
                    if constexpr (pixel_sharing<element_type>) slot.share = &share_as<element_type>;
                }
                if (slot.evaluate == nullptr)
                    throw std::logic_error("nile: element bound with the wrong arity (the spec checks prevent this)");
                return slot;
            }));
        }
        return bank;
    }

    dynamic_spec spec_;
    std::shared_ptr<const binding_bank> bank_;
    // The bank's tables, which bank_ keeps alive (copies of the sampler share it): a get reads them
    // directly rather than through bank_, one dependent load fewer before its call.
    const binding_slot* slots_;
    const binding_facts* facts_;
    std::size_t cached_; // the dimensions a pixel handle keeps
};

} // namespace nile
