// Runs a function on a thread with a small stack, as a host application's worker thread may have:
// for the tests that hold the parsers' recursion to a bound (capacity::nesting).
#pragma once

#include <pthread.h>

#include <cstddef>
#include <exception>
#include <functional>
#include <stdexcept>

namespace nile::test {

/// Runs `body` on a new thread whose stack is `stack_bytes`, and rethrows what it threw.
inline void run_with_stack(std::size_t stack_bytes, const std::function<void()>& body) {
    struct call {
        const std::function<void()>* body;
        std::exception_ptr thrown;
    } c{&body, nullptr};
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, stack_bytes);
    pthread_t thread;
    const int started = pthread_create(
        &thread, &attr,
        [](void* p) -> void* {
            auto* run = static_cast<call*>(p);
            try {
                (*run->body)();
            } catch (...) {
                run->thrown = std::current_exception();
            }
            return nullptr;
        },
        &c);
    pthread_attr_destroy(&attr);
    if (started != 0) throw std::runtime_error("cannot start a thread with a small stack");
    pthread_join(thread, nullptr);
    if (c.thrown) std::rethrow_exception(c.thrown);
}

} // namespace nile::test
