// Static interval order (DESIGN §4, P5) checked while compiling: every catalogue element with a
// C++ type but sobol2 keeps it, sobol2 first breaks it at base-4 level 1 (binary level 2), and the
// spec checks reject sobol2 through the catalogue hook at its name token.
#include "nile/element/catalogue.hpp"
#include "nile/sampler/bind.hpp"
#include "nile/spec/diagnose.hpp"
#include "nile/spec/registry.hpp"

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
static_assert(nile::catalogue_rules::first_violation("sobol2") == 1);
static_assert(nile::catalogue_rules::first_violation("o2") == 0);
static_assert(nile::catalogue_rules::first_violation("raw") == 0);

// Only sobol2 breaks the order. For the elements in order by construction the verdict is a trait;
// their P5 tests (tests/unit/element/) are the run-time proof.
constexpr bool only_sobol2_violates() {
    for (const auto& info : nile::catalogue_rules::elements)
        if ((nile::catalogue_rules::first_violation(info.name) == 0) != (info.name != "sobol2")) return false;
    return true;
}
static_assert(only_sobol2_violates());

using nile::spec::errc;
using nile::spec::error;
using nile::spec::parse;

static_assert(parse<"sampler s { dim 0 = start; dim 1 = sobol2; }", nile::catalogue_rules>().err ==
              error{errc::static_order_violation, {1, 36}});
static_assert(parse<"sampler s {\n  dims 2, 3 = o2;\n  dim 5 = sobol2 as lens;\n}", nile::catalogue_rules>().err ==
              error{errc::static_order_violation, {3, 11}});
// The hook runs after the registry's checks of the binding.
static_assert(parse<"sampler s { dim 1 = sobol2 as film; }", nile::catalogue_rules>().err.code ==
              errc::reserved_subspace);
static_assert(parse<"sampler s { dim 0 = jg { order = sobol2; }; }", nile::catalogue_rules>().err.code ==
              errc::invalid_provider);
// Rules without the hook (the typed sampler's, which checks the element types instead) accept it.
static_assert(parse<"sampler s { dim 0 = sobol2; }", nile::detail::sampler_rules<>>().ok());
static_assert(parse<R"nile(sampler s {
  dim 0 = raw; dims 2, 3 = o2(seed = 4); pairs 4..7 = o2; dim 8 = o2; dim 9 = start;
})nile",
                    nile::catalogue_rules>()
                  .ok());
static_assert(nile::spec::checked_ast<"sampler s { dims 0, 1 = o2; }", nile::catalogue_rules>.binding_count == 1);

} // namespace
