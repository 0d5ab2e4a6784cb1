// Compiled, not run: the headers `nile compile` writes (through nile_add_sampler) for samplers
// named like the library's namespace (it names the library as ::nile), like std or one of its
// types, or close to a predefined macro (`Linux`, `unix_time`: `linux` and `unix` are refused).
#include <nile_specs/Linux.hpp>
#include <nile_specs/nile.hpp>
#include <nile_specs/size_t.hpp>
#include <nile_specs/std.hpp>
#include <nile_specs/unix_time.hpp>

#include <type_traits>

static_assert(std::is_same_v<nile_specs::nile_with<>, nile_specs::nile>);
static_assert(nile_specs::nile::defaults.spp == 16);
static_assert(std::is_same_v<nile_specs::std_with<>, nile_specs::std>);
static_assert(nile_specs::size_t::defaults.spp == 16 && nile_specs::Linux::defaults.spp == 16);
static_assert(nile_specs::unix_time::defaults.spp == 16);
