// Names a sampler may not have although they are no C++ keyword: the header `nile compile` writes
// declares nile_specs::NAME, NAME_text and NAME_with, and a name that some header or the compiler
// defines as a macro, or one the C++ standard reserves to the implementation, breaks it or is
// undefined behaviour. The lists follow the C++20 standard library's macros (the C library's,
// [headers] and C17 7.31's reserved prefixes), the compilers' own predefined names in GNU modes,
// glibc's lower-case macros that <nile/nile.hpp> brings in, and every name with no lower-case
// letter (the shape of a macro).
#pragma once

#include "nile/spec/lexical.hpp"

#include <string_view>

namespace nile::spec {

/// Macros of the standard library and of the compilers that a name cannot be told from.
inline constexpr std::string_view cpp_macro_names[] = {
    // The standard library's (<cassert>, <cerrno>, <cstddef>, <csetjmp>, <cstdarg>, <cstdio>,
    // <cstdlib>, <climits>, <cstdint>, <cfloat>, <cmath>, <csignal>, <ctime>, <cwchar>), less those
    // the prefixes below cover.
    "assert",
    "errno",
    "NULL",
    "offsetof",
    "setjmp",
    "va_arg",
    "va_copy",
    "va_end",
    "va_start",
    "BUFSIZ",
    "FILENAME_MAX",
    "FOPEN_MAX",
    "L_tmpnam",
    "SEEK_CUR",
    "SEEK_END",
    "SEEK_SET",
    "TMP_MAX",
    "stdin",
    "stdout",
    "stderr",
    "MB_CUR_MAX",
    "RAND_MAX",
    "CHAR_BIT",
    "CHAR_MAX",
    "CHAR_MIN",
    "SCHAR_MAX",
    "SCHAR_MIN",
    "UCHAR_MAX",
    "SHRT_MAX",
    "SHRT_MIN",
    "USHRT_MAX",
    "LONG_MAX",
    "LONG_MIN",
    "ULONG_MAX",
    "LLONG_MAX",
    "LLONG_MIN",
    "ULLONG_MAX",
    "MB_LEN_MAX",
    "PTRDIFF_MAX",
    "PTRDIFF_MIN",
    "SIZE_MAX",
    "WCHAR_MAX",
    "WCHAR_MIN",
    "WINT_MAX",
    "WINT_MIN",
    "WEOF",
    "DECIMAL_DIG",
    "HUGE_VAL",
    "HUGE_VALF",
    "HUGE_VALL",
    "INFINITY",
    "NAN",
    "MATH_ERRNO",
    "MATH_ERREXCEPT",
    "math_errhandling",
    "CLOCKS_PER_SEC",
    // Predefined by gcc and clang in GNU modes (-std=gnu++20, CMake's default) on some target.
    "linux",
    "unix",
    "i386",
    "sun",
    "sparc",
    "mips",
    // glibc's lower-case macros, which <nile/nile.hpp> includes through the standard headers.
    "alloca",
    "assert_perror",
    "sigmask",
    "sigsetjmp",
    "strdupa",
    "strndupa",
    "issubnormal",
    "be16toh",
    "be32toh",
    "be64toh",
    "le16toh",
    "le32toh",
    "le64toh",
    "htobe16",
    "htobe32",
    "htobe64",
    "htole16",
    "htole32",
    "htole64",
    "sa_handler",
    "sa_sigaction",
    "sched_priority",
    "sigev_notify_attributes",
    "sigev_notify_function",
};

/// Prefixes of macro families: those C17 7.31 reserves to the library (LC_, FE_, TIME_; SIG_ and
/// the others with a character class are in is_reserved_cpp_name), <cfloat>'s and <cmath>'s, and
/// glibc's si_ fields of siginfo_t.
inline constexpr std::string_view cpp_macro_prefixes[] = {"LC_", "FE_", "TIME_", "FLT_", "DBL_", "LDBL_", "FP_", "si_"};

namespace detail {

[[nodiscard]] constexpr bool is_upper(char c) noexcept {
    return c >= 'A' && c <= 'Z';
}
[[nodiscard]] constexpr bool is_lower(char c) noexcept {
    return c >= 'a' && c <= 'z';
}
[[nodiscard]] constexpr bool is_underscore(char c) noexcept {
    return c == '_';
}
[[nodiscard]] constexpr bool is_x(char c) noexcept {
    return c == 'X';
}

/// INT or UINT, then anything, then _MAX, _MIN, _WIDTH or _C (C17 7.31.10): <cstdint>'s limits
/// and constant macros, INT_MAX and UINT64_C among them.
[[nodiscard]] constexpr bool is_integer_limit_macro(std::string_view w) noexcept {
    if (!w.starts_with("INT") && !w.starts_with("UINT")) return false;
    for (std::string_view end : {"_MAX", "_MIN", "_WIDTH", "_C"})
        if (w.ends_with(end)) return true;
    return false;
}

} // namespace detail

/// Whether `word` (an identifier) names a macro of the lists above, or is reserved: a leading
/// underscore and a capital, or a double underscore anywhere ([lex.name]), or a trailing
/// underscore, which makes the header's NAME_text and NAME_with hold a double underscore.
[[nodiscard]] constexpr bool is_reserved_cpp_name(std::string_view word) noexcept {
    if (word.empty()) return false;
    // A name without a lower-case letter has the shape of a macro: the headers <nile/nile.hpp>
    // brings in define some 800 of them (POSIX's PATH_MAX, glibc's BIG_ENDIAN, Boost's BOOST_*),
    // which no list can follow, so every such name is refused.
    if (word.find_first_of("abcdefghijklmnopqrstuvwxyz") == std::string_view::npos) return true;
    if ((word[0] == '_' && word.size() > 1 && detail::is_upper(word[1])) || word.find("__") != std::string_view::npos ||
        word.back() == '_')
        return true;
    for (std::string_view m : cpp_macro_names)
        if (word == m) return true;
    for (std::string_view p : cpp_macro_prefixes)
        if (word.starts_with(p)) return true;
    // C17 7.31: E and a digit or capital (<errno.h>: EOF, EDOM, EXIT_SUCCESS), SIG and a capital
    // or an underscore (<signal.h>: SIGINT, SIG_IGN), PRI or SCN and a lower-case letter or X
    // (<inttypes.h>: PRId64).
    const auto next_is = [&](std::string_view prefix, auto... classes) {
        return word.size() > prefix.size() && word.starts_with(prefix) && (classes(word[prefix.size()]) || ...);
    };
    return next_is("E", detail::is_upper, is_digit) || next_is("SIG", detail::is_upper, detail::is_underscore) ||
           next_is("PRI", detail::is_lower, detail::is_x) || next_is("SCN", detail::is_lower, detail::is_x) ||
           detail::is_integer_limit_macro(word);
}

} // namespace nile::spec
