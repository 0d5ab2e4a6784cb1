// Compiled, not run: the header `nile compile` writes (through nile_add_sampler) for a sampler
// named like the library's namespace still compiles, because it names the library as ::nile.
#include <nile_specs/nile.hpp>

#include <type_traits>

static_assert(std::is_same_v<nile_specs::nile_with<>, nile_specs::nile>);
static_assert(nile_specs::nile::defaults.spp == 16);
