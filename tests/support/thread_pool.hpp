// The pool the determinism tests share: body(t) for t = 0 .. threads − 1, each on its own thread,
// returning once every thread has finished.
#pragma once

#include <thread>
#include <vector>

namespace nile::test {

template <class Body>
void on_threads(unsigned threads, const Body& body) {
    std::vector<std::jthread> pool; // joined when it goes out of scope
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(body, t);
}

} // namespace nile::test
