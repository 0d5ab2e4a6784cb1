// Differential fuzz target: the same bytes go to the Spirit X3 parser and to the constexpr parser
// (run at run time), and both must give the same AST or the same error at the same position.
#include "nile/element/catalogue.hpp"
#include "nile/runtime/spec_parser.hpp"
#include "nile/spec/parse.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const nile::spec::spec_ast x3 = nile::runtime::parse_spec(text);
    const nile::spec::spec_ast ce = nile::spec::parse<nile::catalogue_rules>(text);
    if (!(x3 == ce)) {
        std::fprintf(stderr, "parsers disagree: x3 %s at %u:%u, constexpr %s at %u:%u\n",
                     nile::spec::code_name(x3.err.code).data(), x3.err.at.line, x3.err.at.column,
                     nile::spec::code_name(ce.err.code).data(), ce.err.at.line, ce.err.at.column);
        std::abort();
    }
    return 0;
}
