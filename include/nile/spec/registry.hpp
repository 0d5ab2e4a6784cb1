// The registry the semantic checks read: the settings of a sampler, the sequences, and the element
// catalogue of DESIGN §4 (how each element binds, its digits, parameters and provider roles).
// The element code itself arrives with the elements; this table states what the language needs.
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
    choice        // one of the identifiers in `choices`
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
    none,             // no design digits
    log4_of_param,    // log4 of parameter `design_param` (bn's resolution, whitenet's points)
    order_digit_count, // as many as the order digits (cmj's code digits)
    of_base            // those of the square element parameter `design_param` names (disc's and
                       // triangle's base: none for start, cmj's code digits for cmj)
};

struct element_info {
    std::string_view name;
    binds binding = binds::dim;
    std::uint8_t base = 4;    // digit base: 2 for 1D elements, 4 for 2D ones
    std::uint8_t digits = 16; // how many base-`base` digits of V it reads (32 bits either way)
    design_rule design = design_rule::none;
    std::uint8_t design_param = 0;
    std::uint8_t role_mask = 0; // bit r: accepts role r
    bool static_order = true;   // can act as a provider (DESIGN §4: all but o2 and sobol2)
    parameter_info params[2]{};
    std::uint8_t param_count = 0;
    bool square = true; // samples in the unit square: only such elements may be providers (a
                        // host takes its finest jitter bits from its jitter provider's sample)

    [[nodiscard]] constexpr bool accepts(role r) const noexcept {
        return (role_mask >> static_cast<unsigned>(r)) & 1u;
    }
};

namespace detail {
inline constexpr std::uint8_t roles(std::initializer_list<role> rs) noexcept {
    std::uint8_t m = 0;
    for (role r : rs)
        m = static_cast<std::uint8_t>(m | (1u << static_cast<unsigned>(r)));
    return m;
}
inline constexpr parameter_info seed_param{"seed", value_type::integer, 0, ~std::uint64_t{0}, 0, false, {}};
/// The square element a disc or triangle maps, defaulting to choice `fallback` (0 start, 1 cmj).
constexpr parameter_info base_param(std::uint64_t fallback) noexcept {
    return {"base", value_type::choice, 0, 0, fallback, false, {"start", "cmj"}};
}
} // namespace detail

// The catalogue of DESIGN §4. o2 and sobol2 may not act as providers: o2 needs V unscrambled and
// sobol2 lacks static interval order (it exists so the static-order check has something to reject).
inline constexpr element_info elements[] = {
    {"raw", binds::dim, 2, 32, design_rule::none, 0, 0, true, {}, 0},
    {"start1", binds::dim, 2, 32, design_rule::none, 0, 0, true, {}, 0},
    {"start", binds::dim, 4, 16, design_rule::none, 0, 0, true, {}, 0},
    {"jg", binds::dim, 4, 16, design_rule::none, 0, detail::roles({role::order, role::jitter}), true, {}, 0},
    {"cmj", binds::dim, 4, 16, design_rule::order_digit_count, 0,
     detail::roles({role::order, role::sequence, role::jitter}), true, {}, 0},
    {"bn", binds::dim, 4, 16, design_rule::log4_of_param, 0, detail::roles({role::jitter}), true,
     {{"resolution", value_type::power_of_four, 4, std::uint64_t{1} << 16, 16, false, {}}}, 1},
    {"whitenet", binds::dim, 4, 16, design_rule::log4_of_param, 0, detail::roles({role::jitter}), true,
     {{"points", value_type::power_of_four, 1, max_spp, 0, true, {}}, detail::seed_param}, 2},
    // The default bases are the ones measured better (docs/RESULTS.md): CMJ for the lens's disc
    // (defocus 6 % lower), StART for the triangle (the triangle light 1–3 % lower, within errors).
    {"triangle", binds::dim, 4, 16, design_rule::of_base, 0, 0, true, {detail::base_param(0)}, 1, false},
    {"disc", binds::dim, 4, 16, design_rule::of_base, 0, 0, true, {detail::base_param(1)}, 1, false},
    {"o2", binds::both, 2, 32, design_rule::none, 0, 0, false, {detail::seed_param}, 1},
    {"sobol2", binds::dim, 4, 16, design_rule::none, 0, 0, false, {}, 0},
};

template <class T, std::size_t N>
[[nodiscard]] constexpr const T* find_by_name(const T (&table)[N], std::string_view name) noexcept {
    for (const T& entry : table)
        if (entry.name == name)
            return &entry;
    return nullptr;
}

[[nodiscard]] constexpr std::optional<role> find_role(std::string_view name) noexcept {
    for (std::size_t i = 0; i < std::size(role_names); ++i)
        if (role_names[i] == name)
            return static_cast<role>(i);
    return std::nullopt;
}

} // namespace nile::spec
