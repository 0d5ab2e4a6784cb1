// Checked output (output.hpp).
#include "output.hpp"

#include "nile/runtime/printable.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <utility>

namespace nile::cli {

namespace {

constexpr std::string_view standard_output = "standard output";

[[noreturn]] void fail(std::string_view what, int error) {
    if (error == EPIPE && what == standard_output) throw output_closed{};
    throw write_failure(what, std::strerror(error != 0 ? error : EIO));
}

} // namespace

write_error write_failure(std::string_view what, std::string reason) {
    return {runtime::printable(what), std::move(reason)};
}

void write_stdout(std::string_view bytes) {
    errno = 0;
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size()) fail(standard_output, errno);
}

void finish_stdout() {
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) fail(standard_output, errno);
    // Some file systems (NFS, FUSE) report a failed write only when the file is closed. Closing
    // a duplicate of the descriptor asks the same of the file, and leaves standard output open for
    // a caller that runs the tool's main in-process (the CLI fuzzer).
    const int copy = ::dup(::fileno(stdout));
    if (copy >= 0 && ::close(copy) != 0) fail(standard_output, errno);
}

void write_file(const std::string& path, std::string_view bytes) {
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) fail(path, errno);
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    const int write_errno = errno;
    if (std::fclose(file) != 0 || !written) fail(path, written ? errno : write_errno);
}

} // namespace nile::cli
