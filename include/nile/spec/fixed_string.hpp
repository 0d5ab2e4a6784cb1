// fixed_string: a string literal as a C++20 class-type template argument, so a spec written in C++
// (`nile::spec::parse<"sampler s { ... }", rules>()`) is parsed while the program compiles.
#pragma once

#include <cstddef>
#include <string_view>

namespace nile::spec {

/// The characters of a string literal, including its terminating NUL (so N ≥ 1). Structural: its
/// only member is a public array, as a template argument requires.
template <std::size_t N>
struct fixed_string {
    char data[N]{};

    constexpr fixed_string(const char (&text)[N]) noexcept {
        for (std::size_t i = 0; i < N; ++i) data[i] = text[i];
    }

    /// The text without the terminating NUL.
    [[nodiscard]] constexpr std::string_view view() const noexcept { return {data, N - 1}; }
    [[nodiscard]] static constexpr std::size_t size() noexcept { return N - 1; }
};

} // namespace nile::spec
