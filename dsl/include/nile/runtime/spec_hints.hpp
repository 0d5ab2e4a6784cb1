// What would fix a spec's error, for the run-time front end's messages (`nile check`, nile::load,
// the Python module): the valid names where a name is unknown, with the nearest one, and the
// allowed values where a value is bad. The compile-time diagnostics keep the bare message.
#pragma once

#include "nile/spec/ast.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace nile::runtime {

/// The message of ast.err with its hint: "unknown element 'strat': did you mean 'start'?
/// (elements: raw, start1, ...)", "bad value: spp is a power of two in [1, 1048576]". The bare
/// message where the error's position names no setting, element, parameter or role.
[[nodiscard]] std::string describe_error(const spec::spec_ast& ast);

/// The optimal-string-alignment distance (insertions, deletions, substitutions and swaps of two
/// adjacent letters, each 1), for the nearest valid name.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

} // namespace nile::runtime
