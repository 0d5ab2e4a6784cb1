#include "nile/load.hpp"

#include "nile/runtime/spec_file.hpp"

namespace nile {

dynamic_spec load(const std::filesystem::path& file) {
    return dynamic_spec{runtime::read_spec_file(file)};
}

dynamic_spec load_text(std::string_view text, const std::string& file) {
    return dynamic_spec{runtime::parse_spec_or_throw(text, file)};
}

} // namespace nile
