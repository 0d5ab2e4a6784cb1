// Static interval order (DESIGN §4, P5) checked while compiling: every catalogue element with a
// C++ type but sobol2 keeps it, sobol2 first breaks it at base-4 level 1 (binary level 2), and the
// spec checks reject sobol2 through the catalogue hook at its name token.
#include "nile/element/catalogue_order.hpp"
#include "nile/spec/diagnose.hpp"
#include "nile/spec/registry.hpp"

#include <iterator>
#include <string_view>

namespace {

using nile::first_order_violation;

static_assert(first_order_violation<nile::element::raw>() == 0);
static_assert(first_order_violation<nile::element::o2>() == 0);
static_assert(first_order_violation<nile::element::start>() == 0);
static_assert(first_order_violation<nile::element::sobol2>() == 1);
static_assert(nile::detail::first_failing_binary_level(nile::detail::output_digits<nile::element::sobol2>()) == 2);
static_assert(nile::require_static_order<nile::element::raw, 0>);
static_assert(nile::require_static_order<nile::element::o2, 8>);

// Each catalogue entry is the checker's verdict, and only sobol2 breaks the order.
static_assert(nile::catalogue_order::first_violation("sobol2") == 1);
static_assert(nile::catalogue_order::first_violation("o2") == 0);
static_assert(nile::catalogue_order::first_violation("raw") == 0);

// Every element of the spec registry has an entry, so none escapes the check by being absent
// (first_violation reads a name it does not list as in order: a user's bind, checked by the
// sampler), and every one of them but sobol2 is accepted. For the elements in order by
// construction the entry is a trait; their P5 tests (tests/unit/element/) are the run-time proof.
constexpr bool listed_in_catalogue_order(std::string_view name) {
    for (const auto& e : nile::catalogue_order::entries)
        if (e.name == name) return true;
    return false;
}
constexpr bool every_registry_element_has_its_verdict() {
    for (const auto& info : nile::spec::elements)
        if (!listed_in_catalogue_order(info.name) ||
            (nile::catalogue_order::first_violation(info.name) == 0) != (info.name != "sobol2"))
            return false;
    return true;
}
static_assert(every_registry_element_has_its_verdict());
static_assert(std::size(nile::spec::elements) == std::size(nile::catalogue_order::entries));

using nile::spec::errc;
using nile::spec::error;
using nile::spec::parse;

static_assert(parse<"sampler s { dim 0 = start; dim 1 = sobol2; }", nile::catalogue_order>().err ==
              error{errc::static_order_violation, {1, 36}});
static_assert(parse<"sampler s {\n  dims 2, 3 = o2;\n  dim 5 = sobol2 as lens;\n}", nile::catalogue_order>().err ==
              error{errc::static_order_violation, {3, 11}});
// The hook runs after the registry's checks of the binding.
static_assert(parse<"sampler s { dim 1 = sobol2 as film; }", nile::catalogue_order>().err.code ==
              errc::reserved_subspace);
static_assert(parse<"sampler s { dim 0 = jg { order = sobol2; }; }", nile::catalogue_order>().err.code ==
              errc::invalid_provider);
// Without the hook the spec layer alone accepts sobol2.
static_assert(parse<"sampler s { dim 0 = sobol2; }">().ok());
static_assert(parse<R"nile(sampler s {
  dim 0 = raw; dims 2, 3 = o2(seed = 4); pairs 4..7 = o2; dim 8 = o2; dim 9 = start;
})nile", nile::catalogue_order>().ok());
static_assert(nile::spec::checked_ast<"sampler s { dims 0, 1 = o2; }", nile::catalogue_order>.binding_count == 1);

} // namespace
