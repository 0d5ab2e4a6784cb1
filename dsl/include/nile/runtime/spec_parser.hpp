// The run-time front end of the spec language: the Spirit X3 parser for spec files, compiled once
// into nile::runtime. It builds the same AST as the constexpr parser (nile/spec/parse.hpp) and
// runs the same semantic checks, the catalogue's static interval order included
// (nile/element/catalogue.hpp).
#pragma once

#include "nile/spec/ast.hpp"

#include <string_view>

namespace nile::runtime {

/// The AST of `text`, or the first syntax, capacity or semantic error in `err`.
[[nodiscard]] spec::spec_ast parse_spec(std::string_view text);

} // namespace nile::runtime
