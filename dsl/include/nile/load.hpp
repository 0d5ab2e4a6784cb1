// nile::load: a spec file read at run time, parsed by the Spirit X3 front end and checked like a
// C++ spec, ready for nile::dynamic_sampler. Errors throw nile::spec_error with file, line and
// column, and a message in the `FILE:LINE:COL: error:` format.
#pragma once

#include "nile/runtime/spec_error.hpp"
#include "nile/sampler/dynamic_sampler.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace nile {

dynamic_spec load(const std::filesystem::path& file);

/// The same for spec text in memory; `file` names it in messages.
dynamic_spec load_text(std::string_view text, const std::string& file = "<spec>");

} // namespace nile
