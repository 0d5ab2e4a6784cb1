// Running the built nile tool from a test: its stdout and exit status. The including target
// defines NILE_CLI_PATH (the tool's path, from $<TARGET_FILE:nile_cli>).
#pragma once

#include <cstdio>
#include <string>

#ifndef NILE_CLI_PATH
#error "NILE_CLI_PATH must name the built nile tool"
#endif

namespace nile::test {

struct run_result {
    std::string out;
    int status;
};

/// Runs `nile ARGS` through the shell, stderr discarded.
inline run_result run_nile(const std::string& args) {
    const std::string command = std::string{"'"} + NILE_CLI_PATH + "' " + args + " 2>/dev/null";
    run_result r{{}, -1};
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[1 << 14];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
    r.status = pclose(pipe);
    return r;
}

} // namespace nile::test
