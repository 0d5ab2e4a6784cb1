// The registry the semantic checks read: the settings of a sampler, the sequences, and the
// vocabulary in which elements describe themselves to the language (how an element binds, its
// digits, parameters and provider roles). The element catalogue itself is element/catalogue.hpp:
// the checks receive it through their rules, so the spec layer names no element.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string_view>

namespace nile::spec {

enum class value_type : std::uint8_t {
    integer,      // any integer in [min, max]
    power_of_two, // a power of two in [min, max]
    power_of_four,
    choice // one of the identifiers in `choices`
};

/// A setting of the sampler or a parameter of an element.
struct parameter_info {
    std::string_view name;
    value_type type = value_type::integer;
    std::uint64_t min = 0;
    std::uint64_t max = ~std::uint64_t{0};
    std::uint64_t fallback = 0;   // the default of an integer; of a choice, its index
    bool defaults_to_spp = false; // the default is the sampler's spp (whitenet's points)
    std::string_view choices[2]{};
};

inline constexpr std::uint64_t max_spp = std::uint64_t{1} << 20;

inline constexpr parameter_info settings[] = {
    {"sequence", value_type::choice, 0, 0, 0, false, {"sz", "sobol"}},
    {"pixels", value_type::choice, 0, 0, 0, false, {"zorder", "morton"}},
    {"spp", value_type::power_of_two, 1, max_spp, 16, false, {}},
    {"seed", value_type::integer, 0, ~std::uint64_t{0}, 0, false, {}},
};

/// A high-dimensional sequence: how many dimensions it has and which pairs are (0,2)-pairs.
struct sequence_info {
    std::string_view name;
    std::uint64_t dimensions;
    bool every_aligned_pair; // false: only (0, 1)
};

inline constexpr sequence_info sequences[] = {
    {"sz", 256, true},
    // Boost.Random's Joe–Kuo table size (boost::random::detail::sobol::max_dimension).
    {"sobol", 3667, false},
};

enum class role : std::uint8_t { order, sequence, jitter };
inline constexpr std::string_view role_names[] = {"order", "sequence", "jitter"};

/// How an element binds: to one dimension, to an aligned pair, or either.
enum class binds : std::uint8_t { dim, pair, both };

/// Where an element's design digits come from (DESIGN §4: design digits = log_base(resolution)).
enum class design_rule : std::uint8_t {
    none,              // no design digits
    log4_of_param,     // log4 of parameter `design_param` (bn's resolution, whitenet's points)
    order_digit_count, // as many as the order digits (cmj's code digits)
    of_base            // those of the square element parameter `design_param` names (disc's and
                       // triangle's base: none for start, cmj's code digits for cmj)
};

/// What an element tells the spec language beyond what its type shows (DESIGN §4): its name, the
/// provider roles it accepts, its parameters and where its design digits come from. Each catalogue
/// element declares one as `spec_entry`; element/catalogue.hpp adds what the type itself says.
struct element_declaration {
    std::string_view name;
    std::uint8_t role_mask = 0; // bit r: accepts role r; the providers are its template arguments, in role order
    parameter_info params[2]{};
    std::uint8_t param_count = 0;
    design_rule design = design_rule::none;
    std::uint8_t design_param = 0;

    [[nodiscard]] constexpr bool accepts(role r) const noexcept { return (role_mask >> static_cast<unsigned>(r)) & 1u; }
};

/// An element as the checks see it: its declaration and the facts its type implies.
struct element_info : element_declaration {
    binds binding = binds::dim;
    std::uint8_t base = 4;    // digit base: 2 for 1D elements, 4 for 2D ones
    std::uint8_t digits = 16; // how many base-`base` digits of V it reads (32 bits either way)
    bool static_order = true; // can act as a provider: a digit map keeping static order (DESIGN §4;
                              // not o2, sobol2, or disc and triangle, whose samples leave the square)
    bool square = true;       // samples in the unit square: only such elements may be providers (a
                              // host takes its finest jitter bits from its jitter provider's sample)
};

[[nodiscard]] constexpr std::uint8_t roles(std::initializer_list<role> rs) noexcept {
    std::uint8_t m = 0;
    for (role r : rs) m = static_cast<std::uint8_t>(m | (1u << static_cast<unsigned>(r)));
    return m;
}

/// The seed parameter of an element with its own randomisation (whitenet, o2).
inline constexpr parameter_info seed_parameter{"seed", value_type::integer, 0, ~std::uint64_t{0}, 0, false, {}};

/// The entry of a table (an array of entries with a `name`) called `name`, or null.
template <class Table>
[[nodiscard]] constexpr auto find_by_name(const Table& table, std::string_view name) noexcept -> decltype(&table[0]) {
    for (const auto& entry : table)
        if (entry.name == name) return &entry;
    return nullptr;
}

[[nodiscard]] constexpr std::optional<role> find_role(std::string_view name) noexcept {
    for (std::size_t i = 0; i < std::size(role_names); ++i)
        if (role_names[i] == name) return static_cast<role>(i);
    return std::nullopt;
}

} // namespace nile::spec
