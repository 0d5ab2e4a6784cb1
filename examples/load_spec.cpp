// A spec file loaded at run time: nile::load (library nile::runtime) parses and checks it, and
// nile::dynamic_sampler gives the values of the compiled sampler, bit for bit, with subspaces named
// by strings. A bad spec throws nile::spec_error carrying the file, line and column.
#include <nile/load.hpp>

#include <cstdio>
#include <variant>

namespace {

// A subspace's value is a value1, value2 or value3, as its element makes.
struct print_value {
    void operator()(nile::value1 v) const { std::printf(" %.6f", double(v.x)); }
    void operator()(nile::value2 v) const { std::printf(" %.6f %.6f", double(v.x), double(v.y)); }
    void operator()(nile::value3 v) const { std::printf(" %.6f %.6f %.6f", double(v.x), double(v.y), double(v.z)); }
};

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s SPEC.nile\n", argv[0]);
        return 2;
    }
    try {
        const nile::dynamic_sampler sampler{nile::load(argv[1]), nile::image{32, 32}, /*seed*/ 1};
        const auto sample = sampler.pixel(4, 5).sample(0);
        for (const nile::subspace_entry& entry : nile::list_subspaces(sampler.plan())) {
            std::printf("%-16s", entry.label.c_str());
            std::visit(print_value{}, sample.get(entry));
            std::printf("\n");
        }
    } catch (const nile::spec_error& e) {
        std::fputs(e.what(), stderr); // FILE:LINE:COL: error: MESSAGE, the line and a caret
        return 1;
    }
    return 0;
}
