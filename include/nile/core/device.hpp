// What the typed sampler's sample path needs to run on a GPU as well (docs/GPU.md): the mark that
// makes nvcc compile a function for the device too, the device copies of the tables it reads, and
// its range checks, which throw on the host and are preconditions on the device. Every macro here
// is empty or plain C++ for other compilers, and a user defines none of them.
#pragma once

#include <cassert>

/// On the functions of the sample path that are not constexpr (constexpr ones need no mark under
/// nvcc's --expt-relaxed-constexpr), and on their classes' constructors: callable from a kernel.
#if defined(__CUDACC__)
#define NILE_HOST_DEVICE __host__ __device__
#else
#define NILE_HOST_DEVICE
#endif

/// A namespace-scope constexpr table is host memory, which device code cannot index at run time.
/// NILE_DEVICE_TABLE(name), after the table, gives it a copy in the device's global memory,
/// name_on_device, static data of the translation unit's device code that the module loader sets
/// (no host call; constexpr, so it is read through the read-only cache); NILE_TABLE(name) is the
/// table its reader indexes: the copy when nvcc compiles device code, the table itself otherwise.
#if defined(__CUDACC__)
#define NILE_DEVICE_TABLE(name) static constexpr __device__ auto name##_on_device = name;
#else
#define NILE_DEVICE_TABLE(name)
#endif
#if defined(__CUDA_ARCH__)
#define NILE_TABLE(name) name##_on_device
#else
#define NILE_TABLE(name) name
#endif

/// A range check on the sample path: on the host, `if (!(ok)) throwing;` where `throwing` throws
/// the documented exception; on the device, where nothing throws, `ok` is the caller's
/// precondition, asserted in debug builds (without NDEBUG) with `what` as the message.
#if defined(__CUDA_ARCH__)
#define NILE_CHECK_RANGE(ok, what, throwing) assert((ok) && what)
#else
#define NILE_CHECK_RANGE(ok, what, throwing)                                                                           \
    do {                                                                                                               \
        if (!(ok)) throwing;                                                                                           \
    } while (false)
#endif
