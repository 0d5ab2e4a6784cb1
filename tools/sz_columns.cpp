// Writes include/nile/sequence/data/sz_columns.hpp: the SZ generator matrices' columns as
// constexpr data, for code on a GPU (sequence/device_sequence.hpp), which cannot build them at
// first use as the host does and for which evaluating the construction at compile time takes too
// long (sz.hpp). tests/unit/sequence/device_sequence_test.cpp checks the data against sz_matrix.
#include "nile/sequence/sz.hpp"

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT.hpp\n", argv[0]);
        return 2;
    }
    std::FILE* out = std::fopen(argv[1], "w");
    if (out == nullptr) {
        std::perror(argv[1]);
        return 1;
    }
    std::fprintf(out,
                 "// The SZ generator matrices' columns (sequence/sz_matrices.hpp) for code on a GPU\n"
                 "// (sequence/device_sequence.hpp): written by tools/sz_columns.cpp, do not edit. Regenerate:\n"
                 "//   cmake --build build --target nile_sz_columns\n"
                 "//   build/tools/nile_sz_columns include/nile/sequence/data/sz_columns.hpp\n"
                 "#pragma once\n\n#include <array>\n#include <cstdint>\n\nnamespace nile::sequence_data {\n\n"
                 "/// Column j (index bit j; bit 31 is row 0) of SZ dimension d's matrix at [64 d + j].\n"
                 "inline constexpr std::array<std::uint32_t, %d> sz_columns = {\n",
                 nile::sz_dimensions * 64);
    for (int d = 0; d < nile::sz_dimensions; ++d)
        for (std::size_t j = 0; j < 64; ++j)
            std::fprintf(out, "%s0x%08xu,%s", j % 8 == 0 ? "    " : "", nile::sz_matrix(d).columns[j],
                         j % 8 == 7 ? "\n" : " ");
    std::fprintf(out, "};\n\n} // namespace nile::sequence_data\n");
    return std::fclose(out) == 0 ? 0 : 1;
}
