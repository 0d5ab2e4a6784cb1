// NILE_EXPECT: nile: get_as<T>\(\) takes nile::value1, nile::value2 or nile::value3
// get_as<T> converts to the value types a subspace holds: any other T must not compile, with the
// static assertion naming the three; the control asks for a value1.
#include "one_subspace.hpp"

#ifndef NILE_COMPILE_FAIL_CONTROL
float as_float(const demo& s) {
    return s.pixel(0, 0).sample(0).get_as<float>("light");
}
#else
float as_float(const demo& s) {
    return s.pixel(0, 0).sample(0).get_as<nile::value1>("light").x;
}
#endif
