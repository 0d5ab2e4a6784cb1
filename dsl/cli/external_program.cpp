// Running an external program without a shell: PATH search and posix_spawn.
#include "external_program.hpp"

#include <cerrno>
#include <cstdlib>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>

extern char** environ; // POSIX: the environment the program inherits

namespace nile::cli {

namespace fs = std::filesystem;

std::optional<fs::path> find_on_path(std::string_view name) {
    const char* path = std::getenv("PATH");
    std::string_view folders = path ? path : "";
    while (!folders.empty()) {
        const std::size_t colon = folders.find(':');
        const std::string_view folder = folders.substr(0, colon);
        const fs::path candidate = fs::path{folder.empty() ? "." : folder} / name;
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
        if (colon == std::string_view::npos) break;
        folders.remove_prefix(colon + 1);
    }
    return std::nullopt;
}

bool run_program(const fs::path& program, const std::vector<std::string>& arguments, const fs::path& log) {
    std::string name = program.filename().string();
    std::vector<char*> argv{name.data()};
    std::vector<std::string> copies = arguments; // posix_spawn takes char*, not const char*
    for (std::string& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    if (posix_spawn_file_actions_init(&actions) != 0) return false;
    const bool prepared = posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0) == 0 &&
                          posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                                           O_WRONLY | O_CREAT | O_TRUNC, 0644) == 0 &&
                          posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO) == 0;
    pid_t pid = 0;
    const bool started = prepared && posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ) == 0;
    posix_spawn_file_actions_destroy(&actions);
    if (!started) return false;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return false;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

} // namespace nile::cli
