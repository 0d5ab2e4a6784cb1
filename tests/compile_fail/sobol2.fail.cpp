// NILE_EXPECT: static_order_violation<nile::element::sobol2, 1, 1>
// sobol2 bound to dimension 1 must not compile: the instantiation names the element, the dimension and the first failing level.
#include "nile/element/sobol2.hpp"
#include "nile/element/o2.hpp"
#include "nile/element/static_order.hpp"

#ifdef NILE_COMPILE_FAIL_CONTROL
static_assert(nile::require_static_order<nile::element::o2, 1>);
#else
static_assert(nile::require_static_order<nile::element::sobol2, 1>);
#endif
