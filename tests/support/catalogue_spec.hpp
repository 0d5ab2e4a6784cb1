// The spec layer's parse, check and checked_ast under the catalogue's rules (element/catalogue.hpp),
// for the spec layer's tests: their specs name catalogue elements, which the spec layer alone
// does not know.
#pragma once

#include "nile/element/catalogue.hpp"
#include "nile/spec/diagnose.hpp"
#include "nile/spec/parse.hpp"

#include <cstdint>
#include <string_view>

namespace nile::test {

constexpr spec::spec_ast parse(std::string_view text) noexcept {
    return spec::parse<catalogue_rules>(text);
}

template <spec::fixed_string Text>
consteval spec::spec_ast parse() noexcept {
    return spec::parse<Text, catalogue_rules>();
}

constexpr spec::error check(const spec::spec_ast& ast, std::uint64_t spp = 0) noexcept {
    return spec::check<catalogue_rules>(ast, spp);
}

template <spec::fixed_string Text>
inline constexpr const spec::spec_ast& checked_ast = spec::checked_ast<Text, catalogue_rules>;

} // namespace nile::test
