// nile::dynamic_sampler: a sampler built at run time from a spec's AST (a spec file read by
// nile::load, in nile::runtime), with the typed sampler's API but subspaces named by strings. It
// evaluates through the same sampler_core and the same element types, so its values equal the
// typed sampler's bit for bit for the same spec, image and seed.
#pragma once

#include "nile/core/hash.hpp"
#include "nile/element/catalogue_order.hpp"
#include "nile/sampler/dynamic_elements.hpp"
#include "nile/sampler/layout.hpp"
#include "nile/sampler/sampler_core.hpp"
#include "nile/spec/ast.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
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
        if (const spec::error e = spec::check<catalogue_order>(ast))
            throw std::invalid_argument("nile: a dynamic sampler needs a valid spec: " + std::string{spec::message(e.code)} +
                                        " (line " + std::to_string(e.at.line) + ", column " +
                                        std::to_string(e.at.column) + ")");
    }
    const spec::spec_ast& ast() const noexcept { return *ast_; }

private:
    std::shared_ptr<const spec::spec_ast> ast_;
};

/// One subspace as a tool lists it: `light`, `d5`, `bounce[3]`. `digest` is its binding's
/// binding_digest, by which a sampler tells an entry of another spec at a glance.
struct subspace_entry {
    std::string label;
    int binding;
    std::size_t index;
    bool pair;
    std::uint64_t digest;
};

/// A digest of everything a binding's labels and values depend on: its target (kind and
/// dimensions), its name and its element's kind. Constexpr, so a typed sampler holds its
/// bindings' digests as constants.
constexpr std::uint64_t binding_digest(const spec::spec_ast& ast, const spec::binding& b) noexcept {
    std::uint64_t h = hash_words({static_cast<std::uint64_t>(b.target), b.first.value, b.second.value, b.named});
    for (const char c : b.subspace.view()) h = hash_combine(h, static_cast<unsigned char>(c));
    for (const char c : ast.elements[b.root].kind.view()) h = hash_combine(h, static_cast<unsigned char>(c));
    return h;
}

/// The label of element k of binding b: its name, `d<dim>` without one, `[k]` for arrays.
inline std::string subspace_label(const spec::binding& b, std::size_t k) {
    // Appended piece by piece: g++ 12 warns spuriously (-Wrestrict) on "literal" + string.
    std::string label{b.named ? b.subspace.view() : std::string_view{"d"}};
    if (!b.named) label += std::to_string(element_dimension(b, k));
    if (is_array(b)) {
        label += '[';
        label += std::to_string(k);
        label += ']';
    }
    return label;
}

/// Every subspace of a spec in binding order, arrays element by element.
inline std::vector<subspace_entry> list_subspaces(const spec::spec_ast& ast) {
    std::vector<subspace_entry> out;
    for (std::size_t i = 0; i < ast.binding_count; ++i) {
        const spec::binding& b = ast.bindings[i];
        for (std::size_t k = 0; k < element_count(b); ++k)
            out.push_back({subspace_label(b, k), static_cast<int>(i), k, spec::detail::is_pair_target(b.target),
                           binding_digest(ast, b)});
    }
    return out;
}

constexpr binding_facts facts_of(const spec::spec_ast& ast, const spec::binding& b) noexcept {
    return {binding_digest(ast, b), element_dimension(b, 0), dimension_step(b), element_count(b),
            spec::detail::is_pair_target(b.target)};
}

/// Throws std::invalid_argument unless `entry` is one list_subspaces gives for the spec whose
/// `bindings` facts these are: an entry of another spec must not index this one's bindings. The
/// check compares numbers (the digests), not labels.
inline void check_entry(const binding_facts* facts, std::size_t bindings, const subspace_entry& entry) {
    const bool fits = entry.binding >= 0 && static_cast<std::size_t>(entry.binding) < bindings &&
                      entry.digest == facts[entry.binding].digest && entry.index < facts[entry.binding].count &&
                      entry.pair == facts[entry.binding].pair;
    if (!fits) throw std::invalid_argument("nile: subspace entry '" + entry.label + "' is not one of this spec's");
}

class dynamic_sampler {
public:
    dynamic_sampler(dynamic_spec spec, image img)
        : dynamic_sampler(spec, img, settings_of(spec.ast()).seed) {}
    dynamic_sampler(dynamic_spec spec, image img, std::uint64_t seed)
        : dynamic_sampler(spec, img, seed, samples_per_pixel{settings_of(spec.ast()).spp}) {}
    dynamic_sampler(dynamic_spec spec, image img, std::uint64_t seed, samples_per_pixel spp)
        : spec_{std::move(spec)}, core_{spec_.ast(), img, seed, spp.value}, bank_{make_bank(spec_.ast(), core_)},
          slots_{bank_->slots.data()}, facts_{bank_->facts.data()}, cached_{cached_dimensions_of(spec_.ast())} {}

    /// The most SZ dimensions whose sequence values a pixel handle keeps; it keeps
    /// [0, cached_dimensions_of(spec)), as the typed sampler does.
    static constexpr std::size_t cached_dimensions = max_cached_dimensions;

    std::uint32_t spp() const noexcept { return core_.indexer().spp(); }
    std::uint64_t seed() const noexcept { return core_.seed(); }
    const nile::image& frame() const noexcept { return core_.indexer().frame(); }
    const spec::spec_ast& ast() const noexcept { return spec_.ast(); }

    class sample_handle {
    public:
        value2 film() const noexcept { return sampler_->core_.film(at_.s, at_.n); }

        /// A scalar subspace; throws std::invalid_argument for an unknown name or an array.
        any_value get(std::string_view name) const {
            const subspace_location at = sampler_->locate(name);
            if (is_array(sampler_->ast().bindings[at.binding]))
                throw std::invalid_argument("nile: subspace '" + std::string{name} + "' is an array: pass an index");
            return sampler_->evaluate(at.binding, at.first, at_);
        }

        /// Element `index` of an array subspace; throws std::out_of_range past its end.
        any_value get(std::string_view name, std::size_t index) const {
            const subspace_location at = sampler_->locate(name);
            if (!is_array(sampler_->ast().bindings[at.binding]))
                throw std::invalid_argument("nile: subspace '" + std::string{name} + "' is not an array");
            if (index >= at.count)
                throw std::out_of_range("nile: index " + std::to_string(index) + " of the " +
                                        std::to_string(at.count) + "-element subspace array '" + std::string{name} + "'");
            return sampler_->evaluate(at.binding, index, at_);
        }

        /// The subspace a list_subspaces entry names.
        any_value get(const subspace_entry& entry) const {
            check_entry(sampler_->facts_, sampler_->ast().binding_count, entry);
            return sampler_->evaluate(entry.binding, entry.index, at_);
        }

        std::uint64_t index() const noexcept { return at_.n; }

    private:
        friend dynamic_sampler;
        // Built in place, as the typed sampler's (sampler.hpp says why).
        sample_handle(const dynamic_sampler& sampler, const zindex::pixel_key& key,
                      const pixel_values<cached_dimensions>& values, std::uint64_t s)
            : sampler_{&sampler}, at_{sampler.core_.sample(key, values, s)} {}
        const dynamic_sampler* sampler_;
        sample_state<cached_dimensions> at_;
    };

    /// The samples of one pixel. Holds a pointer to the sampler, which must outlive it.
    class pixel_handle {
    public:
        sample_handle sample(std::uint64_t s) const { return {*sampler_, key_, values_, s}; }

    private:
        friend dynamic_sampler;
        pixel_handle(const dynamic_sampler& sampler, zindex::pixel_key key)
            : sampler_{&sampler}, key_{key},
              values_{sampler.values_of(key)} {}
        const dynamic_sampler* sampler_;
        zindex::pixel_key key_;
        pixel_values<cached_dimensions> values_;
    };

    /// Pixel (x, y) of any integer types; std::out_of_range outside the image.
    template <image_integer X, image_integer Y>
    pixel_handle pixel(X x, Y y) const {
        const pixel_position p = frame().checked_pixel(x, y);
        return {*this, core_.indexer().pixel(p.x, p.y)};
    }

private:
    subspace_location locate(std::string_view name) const {
        const subspace_location at = find_subspace(ast(), name);
        if (!at.found()) throw std::invalid_argument("nile: the spec defines no subspace '" + std::string{name} + "'");
        return at;
    }

    /// A pixel's sequence values and the shared parts of its elements in the cached dimensions.
    pixel_values<cached_dimensions> values_of(const zindex::pixel_key& key) const {
        pixel_values<cached_dimensions> values = core_.pixel<cached_dimensions>(key, cached_);
        for (std::size_t b = 0; b < ast().binding_count; ++b) {
            const binding_slot& slot = slots_[b];
            if (slot.share != nullptr) slot.share(slot.element.get(), core_, facts_[b], slot.seeds, cached_, values);
        }
        return values;
    }

    any_value evaluate(int binding, std::size_t i, const sample_state<cached_dimensions>& at) const {
        const auto b = static_cast<std::size_t>(binding);
        const binding_slot& slot = slots_[b];
        const binding_facts& facts = facts_[b];
        any_value out;
        slot.evaluate(slot.element.get(), core_, facts.dimension(i), kept_seeds(facts, slot.seeds), at, out);
        return out;
    }

    // What the sampler keeps of each binding, built once: its element object with its providers
    // (type-erased), the function that evaluates it through the same sampler_core::evaluate as in
    // the typed sampler, the one that keeps its shared part in a pixel's values (null for elements
    // that are not pixel_sharing), and its seeds if it is scalar, as the typed
    // sampler keeps them. Plain function pointers: a get makes one indirect call. The evaluator
    // writes its value into the caller's any_value rather than returning it: a std::variant
    // returned in registers is built with narrow stores and reloaded whole, a store-forwarding
    // stall that cost the dynamic `raw` get about 8 ns (docs/BENCHMARKS.md). The facts are a
    // table of their own, which check_entry reads.
    using evaluator = void (*)(const void*, const sampler_core&, std::uint64_t, const element_seeds*,
                               const sample_state<cached_dimensions>&, any_value&);
    using sharer = void (*)(const void*, const sampler_core&, const binding_facts&, const element_seeds&, std::size_t,
                            pixel_values<cached_dimensions>&);
    struct binding_slot {
        std::shared_ptr<const void> element;
        evaluator evaluate;
        sharer share;
        element_seeds seeds;
    };
    struct binding_bank {
        std::vector<binding_slot> slots;
        std::vector<binding_facts> facts;
    };

    template <class Element, bool Pair>
    static void evaluate_as(const void* element, const sampler_core& core, std::uint64_t d, const element_seeds* kept,
                            const sample_state<cached_dimensions>& at, any_value& out) {
        out = core.evaluate<Pair>(*static_cast<const Element*>(element), d, kept, at);
    }

    template <class Element>
    static void share_as(const void* element, const sampler_core& core, const binding_facts& facts,
                         const element_seeds& seeds, std::size_t count, pixel_values<cached_dimensions>& values) {
        core.share(*static_cast<const Element*>(element), facts, seeds, count, values);
    }

    static std::shared_ptr<const binding_bank> make_bank(const spec::spec_ast& ast, const sampler_core& seeds_of) {
        auto bank = std::make_shared<binding_bank>();
        for (std::size_t i = 0; i < ast.binding_count; ++i) {
            const binding_facts facts = facts_of(ast, ast.bindings[i]);
            bank->facts.push_back(facts);
            bank->slots.push_back(visit_dynamic_element(ast, ast.bindings[i].root, [&](const auto& element) {
                using element_type = std::decay_t<decltype(element)>;
                binding_slot slot{std::make_shared<const element_type>(element), nullptr, nullptr,
                                  facts.scalar() ? seeds_of.seeds(facts.first) : element_seeds{}};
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
    sampler_core core_;
    std::shared_ptr<const binding_bank> bank_;
    // The bank's tables, which bank_ keeps alive (copies of the sampler share it): a get reads them
    // directly rather than through bank_, one dependent load fewer before its call.
    const binding_slot* slots_;
    const binding_facts* facts_;
    std::size_t cached_; // the dimensions a pixel handle keeps
};

} // namespace nile
