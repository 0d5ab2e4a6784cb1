// nile::dynamic_sampler: a sampler built at run time from a spec's plan (a spec file read by
// nile::load, in nile::runtime, and compiled once), with the typed sampler's front (front.hpp) but
// subspaces named only at run time. It evaluates through the same sampler_core and the same element types, so its
// values equal the typed sampler's bit for bit for the same spec, image and seed.
#pragma once

#include "nile/element/catalogue.hpp"
#include "nile/element/whitenet.hpp"
#include "nile/sampler/compile.hpp"
#include "nile/sampler/dynamic_elements.hpp"
#include "nile/sampler/front.hpp"
#include "nile/sampler/plan.hpp"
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
#include <type_traits>
#include <vector>

namespace nile {

/// A checked spec and its plan, held for dynamic samplers (cheap to copy).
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
        plan_ = std::make_shared<const sampler_plan>(compile<catalogue_rules>(ast));
    }
    /// The spec, for tools that report on its text (the lint).
    const spec::spec_ast& ast() const noexcept { return *ast_; }
    const sampler_plan& plan() const noexcept { return *plan_; }

private:
    friend class dynamic_sampler;
    std::shared_ptr<const spec::spec_ast> ast_;
    std::shared_ptr<const sampler_plan> plan_;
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

    dynamic_sampler(const dynamic_spec& spec, image img) : dynamic_sampler(spec, img, spec.plan().settings.seed) {}
    dynamic_sampler(const dynamic_spec& spec, image img, std::uint64_t seed)
        : dynamic_sampler(spec, img, seed, samples_per_pixel{spec.plan().settings.spp}) {}
    dynamic_sampler(const dynamic_spec& spec, image img, std::uint64_t seed, samples_per_pixel spp)
        : dynamic_sampler(spec.plan_, img, seed, spp) {}

    /// The plan the sampler serves.
    const sampler_plan& plan() const noexcept { return *plan_; }

private:
    friend sampler_front<dynamic_sampler>;
    using values = pixel_values<cached_dimensions>;

    dynamic_sampler(std::shared_ptr<const sampler_plan> plan, image img, std::uint64_t seed, samples_per_pixel spp)
        : sampler_front<dynamic_sampler>{sampler_core{*plan, sequence_for(*plan), img, seed, spp.value}},
          plan_{std::move(plan)},
          bank_{make_bank(*plan_, core())},
          slots_{bank_->data()},
          cached_{cached_dimensions_of(*plan_)} {}

    const sampler_plan& compiled_plan() const noexcept { return *plan_; }

    static sequence_tables sequence_for(const sampler_plan& plan) noexcept {
        return plan.settings.sequence == sequence_kind::sz ? sequence_of<sequence_kind::sz>::tables()
                                                           : sequence_of<sequence_kind::sobol>::tables();
    }
    dynamic_sampler with_seed(std::uint64_t s) const { return {plan_, frame(), s, samples_per_pixel{spp()}}; }

    /// A pixel's sequence values and the shared parts of its elements in the cached dimensions.
    values values_of(const zindex::pixel_key& key) const {
        values v = core().pixel<cached_dimensions>(key, cached_);
        for (std::size_t b = 0; b < plan_->binding_count; ++b) {
            const binding_slot& slot = slots_[b];
            if (slot.share != nullptr)
                slot.share(slot.element.get(), core(), slot.facts, slot.seeds.data(), cached_, v);
        }
        return v;
    }

    any_value evaluate(int binding, std::size_t i, const values& v, const sample_position& at) const {
        const auto b = static_cast<std::size_t>(binding);
        const binding_slot& slot = slots_[b];
        any_value out;
        slot.evaluate(slot, i, core(), v, at, out);
        return out;
    }

    // What the sampler keeps of each binding, built once: its element object with its providers
    // (type-erased), the function that evaluates it through the same sampler_core::evaluate as in
    // the typed sampler, the one that keeps its shared part in a pixel's values (null for elements
    // that are not pixel_sharing), and the seeds of each of its elements, as the typed sampler
    // keeps them, beside the binding's facts from the plan. Plain function pointers: a get makes
    // one indirect call. The evaluator writes its value into the caller's any_value rather than
    // returning it: a std::variant returned in registers is built with narrow stores and reloaded
    // whole, a store-forwarding stall that cost the dynamic `raw` get about 8 ns
    // (docs/BENCHMARKS.md). It takes the slot and the element's index and reads the element, its
    // dimension and its seeds itself: six arguments, all in registers, where passing those three
    // made seven. Each evaluator is flattened (everything it calls inlined into it), as the typed
    // sampler's get is into its caller: g++ 12 otherwise calls out to an element's sample
    // (StART's, for one), a second call per get, about 190 instructions per Fig. 1 composite sample.
    struct binding_slot;
    using evaluator = void (*)(const binding_slot&, std::size_t, const sampler_core&, const values&,
                               const sample_position&, any_value&);
    using sharer = void (*)(const void*, const sampler_core&, const binding_facts&, const element_seeds*, std::size_t,
                            values&);
    struct binding_slot {
        std::shared_ptr<const void> element;
        evaluator evaluate;
        sharer share;
        binding_facts facts;
        std::vector<element_seeds> seeds; // of each of the binding's elements
    };
    using binding_bank = std::vector<binding_slot>;

    template <class Element, bool Pair>
    [[gnu::flatten]] static void evaluate_as(const binding_slot& slot, std::size_t i, const sampler_core& core,
                                             const values& v, const sample_position& at, any_value& out) {
        out = core.evaluate<Pair>(*static_cast<const Element*>(slot.element.get()), slot.facts.dimension(i),
                                  slot.seeds[i], v, at);
    }

    template <class Element>
    static void share_as(const void* element, const sampler_core& core, const binding_facts& facts,
                         const element_seeds* seeds, std::size_t count, values& v) {
        core.share(*static_cast<const Element*>(element), facts, seeds, count, v);
    }

    static std::shared_ptr<const binding_bank> make_bank(const sampler_plan& plan, const sampler_core& seeds_of) {
        auto bank = std::make_shared<binding_bank>();
        for (std::size_t i = 0; i < plan.binding_count; ++i) {
            const binding_facts& facts = plan.bindings[i].facts;
            const auto make_slot = [&](const auto& element) {
                using element_type = std::decay_t<decltype(element)>;
                binding_slot slot{std::make_shared<const element_type>(element), nullptr, nullptr, facts, {}};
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
            };
            bank->push_back(visit_dynamic_element(plan, plan.bindings[i].root, [&](const auto& element) {
                return with_size_fixed(element, seeds_of.indexer().log2_spp(), make_slot);
            }));
        }
        return bank;
    }

    /// make(element), where whitenet (with its default jitter, StART) becomes the element of its
    /// size as a constant of its type, for nets of 4 to 256 points: its loops compile for that
    /// size, as the typed sampler's do, about 140 instructions a get fewer (docs/BENCHMARKS.md).
    /// The same values: the size is the one the element computes in the sampler's context. Each size
    /// is a copy of the evaluator that every program building a dynamic sampler compiles (about
    /// 0.2 s of g++ -O3 for these four), so other jitters keep the loops over a run-time size.
    template <class Element, class Make>
    static binding_slot with_size_fixed(const Element& element, int log2_spp, const Make& make) {
        if constexpr (std::is_same_v<Element, element::whitenet<>>) {
            switch (element.log2_points(element_context{log2_spp, 0, nullptr})) {
            case 2: return make(element.template with_log2_points<2>());
            case 4: return make(element.template with_log2_points<4>());
            case 6: return make(element.template with_log2_points<6>());
            case 8: return make(element.template with_log2_points<8>());
            default: break; // one point, or 1,024 and more: the loops over a run-time size
            }
        }
        return make(element);
    }

    std::shared_ptr<const sampler_plan> plan_; // copies of the sampler share it
    std::shared_ptr<const binding_bank> bank_;
    // The bank's slots, which bank_ keeps alive: a get reads them directly rather than through
    // bank_, one dependent load fewer before its call.
    const binding_slot* slots_;
    std::size_t cached_; // the dimensions a pixel handle keeps
};

} // namespace nile
