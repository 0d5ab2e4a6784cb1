// The message of the exception a call throws, for the tests of error texts.
#pragma once

#include <string>

namespace nile::test {

/// The message of the exception `f` throws as E ("" if it throws nothing).
template <class E, class F>
std::string message_of(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return "";
}

} // namespace nile::test
