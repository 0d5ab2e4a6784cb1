// Whether a 2D digit map's samples lie where its digits say (DESIGN §2): the leading 16 bits of
// each axis of the sample are those of the deinterleaved digit string, so the sample stays in the
// slice its digits name, and the float conversion stays below one. Shared by the elements whose
// samples are their digits plus a jitter below them.
#pragma once

#include "nile/element/digits.hpp"
#include "nile/element/element.hpp"

#include <cstdint>
#include <initializer_list>
#include <string>

namespace nile::test {

/// "" when, for every m in `ms` and V among 0, all ones and two mixed words, the sample under
/// context(m) lies in the 16-digit square its digits name and both its floats are below one;
/// otherwise the first m and V where it does not.
template <class Element, class Context>
std::string first_sample_off_its_digits(const Element& e, Context context, std::initializer_list<int> ms) {
    for (int m : ms) {
        const element_context c = context(m);
        for (std::uint32_t v : {0u, 0xffffffffu, 0x9e3779b9u, 0x12345678u}) {
            const std::string where = "m " + std::to_string(m) + ", V " + std::to_string(v);
            const auto cell = deinterleave(e.digits(v, c));
            const auto s = e.sample(v, c);
            if (s.x >> 16 != cell.x >> 16 || s.y >> 16 != cell.y >> 16)
                return where + ": the sample leaves the square of its digits";
            if (!(to_value(s).x < 1.0f) || !(to_value(s).y < 1.0f)) return where + ": a float is not below one";
        }
    }
    return "";
}

} // namespace nile::test
