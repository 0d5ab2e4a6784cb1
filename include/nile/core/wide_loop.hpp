// A loop over independent iterations that the compiler vectorises, compiled for the widest x86-64
// vector instruction set the CPU offers and chosen once at run time, so the default build stays
// portable (the x86-64 baseline, no -march) while a batch of samples still runs on AVX2 or
// AVX-512 where the machine has them (the batch path: sampler_core::fill).
//
// Every version gives the same values for what nile runs in it: elements compute in integers and
// their only float operations are exact conversions (DESIGN §7), so neither the vector width nor
// FMA, which AVX-512 brings, can change a bit (tests/unit/sampler/batch_test.cpp compares every
// version the CPU runs). The dispatch needs GCC's `target` attribute; other compilers, CUDA and
// other architectures run the plain loop, which their optimiser may still vectorise for the flags
// they were given.
#pragma once

#include <cstddef>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__CUDACC__)
#define NILE_WIDE_LOOP_DISPATCH 1
#endif

namespace nile {

namespace detail {

template <class Body>
void plain_loop(std::size_t n, Body& body) {
    for (std::size_t i = 0; i < n; ++i) body(i);
}

#ifdef NILE_WIDE_LOOP_DISPATCH
template <class Body>
[[gnu::target("avx2")]] void avx2_loop(std::size_t n, Body& body) {
    for (std::size_t i = 0; i < n; ++i) body(i);
}

template <class Body>
[[gnu::target("avx512f,avx512vl,avx512bw,avx512dq")]] void avx512_loop(std::size_t n, Body& body) {
    for (std::size_t i = 0; i < n; ++i) body(i);
}

#endif

} // namespace detail

/// The versions of the loop: the baseline's, and where GCC builds them, AVX2's and AVX-512's.
enum class vector_level { baseline, avx2, avx512 };

/// The widest version this CPU runs (baseline where no wide version is built), asked once.
inline vector_level cpu_vector_level() noexcept {
#ifdef NILE_WIDE_LOOP_DISPATCH
    static const vector_level level = [] {
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
            __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq"))
            return vector_level::avx512;
        return __builtin_cpu_supports("avx2") ? vector_level::avx2 : vector_level::baseline;
    }();
    return level;
#else
    return vector_level::baseline;
#endif
}

/// body(i) for every i in [0, n) in the version `level` (one the CPU runs: at most
/// cpu_vector_level()), for tests that compare the versions. The iterations must be independent
/// (each writes only its own outputs).
template <class Body>
void wide_for_at(vector_level level, std::size_t n, Body body) {
#ifdef NILE_WIDE_LOOP_DISPATCH
    if (level == vector_level::avx512) return detail::avx512_loop(n, body);
    if (level == vector_level::avx2) return detail::avx2_loop(n, body);
#endif
    (void)level;
    detail::plain_loop(n, body);
}

/// body(i) for every i in [0, n), in the widest version this CPU runs, the body inlined into it.
template <class Body>
void wide_for(std::size_t n, Body body) {
    wide_for_at(cpu_vector_level(), n, body);
}

} // namespace nile
