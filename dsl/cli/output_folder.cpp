// nile eval's output folder: the lock file and the staged writes.
#include "output_folder.hpp"

#include "commands.hpp"
#include "output.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <system_error>
#include <thread>
#include <unistd.h>

namespace nile::cli {

namespace {

namespace fs = std::filesystem;

// Temporaries carry a suffix of their own, so a run can tell the ones a stopped run left.
constexpr std::string_view temporary_suffix = ".nile-partial";

fs::path temporary_for(const fs::path& file) {
    return fs::path{file} += temporary_suffix;
}

std::string last_error() {
    return std::strerror(errno);
}

void write_temporary(const fs::path& file, std::string_view content) {
    std::error_code made;
    fs::create_directories(file.parent_path(), made);
    if (made) throw write_failure(file.string(), made.message());
    const fs::path temporary = temporary_for(file);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw write_failure(file.string(), last_error());
    while (!content.empty()) {
        const ssize_t written = ::write(fd, content.data(), content.size());
        if (written < 0 && errno == EINTR) continue;
        if (written < 0) {
            const std::string reason = last_error();
            ::close(fd);
            ::unlink(temporary.c_str());
            throw write_failure(file.string(), reason);
        }
        content.remove_prefix(static_cast<std::size_t>(written));
    }
    // close reports what a file system defers to it (NFS, a full disk on some).
    if (::close(fd) != 0) {
        const std::string reason = last_error();
        ::unlink(temporary.c_str());
        throw write_failure(file.string(), reason);
    }
}

void put_in_place(const fs::path& file) {
    if (std::rename(temporary_for(file).c_str(), file.c_str()) != 0) {
        const std::string reason = last_error();
        ::unlink(temporary_for(file).c_str());
        throw write_failure(file.string(), reason);
    }
}

/// The pid a lock file holds, as text ("" when it holds none yet).
std::string holder_of(const fs::path& lock_file) {
    char text[32] = {};
    const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return "";
    const ssize_t n = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    std::string pid{text, n > 0 ? static_cast<std::size_t>(n) : 0};
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    return pid;
}

} // namespace

void write_file_atomically(const fs::path& file, std::string_view content) {
    write_temporary(file, content);
    put_in_place(file);
}

output_folder::output_folder(fs::path dir) : dir_{std::move(dir)}, lock_file_{dir_ / "nile-eval.lock"} {
    const auto unwritable = [this](const std::string& reason) {
        return std::runtime_error("cannot write the output folder " + dir_.string() + " (--out): " + reason);
    };
    std::error_code made;
    fs::create_directories(dir_, made);
    if (made) throw unwritable(made.message());
    // The lock is an flock on the lock file, which the kernel releases when its holder exits, however
    // it exits: a file left by a killed run is no lock, and two runs that find one cannot both take
    // it (as they could when each judged the pid inside dead and replaced the file). The pid inside
    // names the holder in the message of a run that is refused.
    for (;;) {
        lock_ = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (lock_ < 0) throw unwritable(last_error());
        if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
            const int error = errno;
            ::close(lock_);
            lock_ = -1;
            if (error != EWOULDBLOCK) throw unwritable(std::strerror(error));
            std::string pid = holder_of(lock_file_);
            if (pid.empty()) { // the holder has locked the file and not yet written its pid
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
                pid = holder_of(lock_file_);
            }
            throw std::runtime_error("the output folder " + dir_.string() + " is in use by another nile eval (pid " +
                                     (pid.empty() ? "unknown" : pid) + ", lock file " + lock_file_.string() + ")");
        }
        // A holder that finished between our open and our flock removed the file: the lock we got
        // is on a file no other run can see. Lock the file that is there now.
        struct stat held {
        }, named{};
        if (::fstat(lock_, &held) == 0 && ::stat(lock_file_.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
            held.st_ino == named.st_ino)
            break;
        ::close(lock_);
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(lock_, 0) != 0 || ::write(lock_, pid.data(), pid.size()) != static_cast<ssize_t>(pid.size())) {
        const std::string reason = last_error();
        ::close(lock_);
        throw unwritable(reason);
    }

    std::error_code walk;
    for (auto it = fs::recursive_directory_iterator{dir_, walk}; !walk && it != fs::recursive_directory_iterator{};
         it.increment(walk))
        if (it->path().string().ends_with(temporary_suffix)) {
            std::error_code removed; // a temporary that cannot be removed is overwritten when its file is written again
            fs::remove(it->path(), removed);
        }
}

output_folder::~output_folder() {
    for (const fs::path& file : staged_) ::unlink(temporary_for(file).c_str());
    // Removed while still locked: a run that locks the removed file after this sees that it is
    // gone and locks a new one (the constructor's loop).
    ::unlink(lock_file_.c_str());
    ::close(lock_);
}

void output_folder::stage(const fs::path& relative, std::string_view content) {
    const fs::path file = dir_ / relative;
    write_temporary(file, content);
    staged_.push_back(file);
}

void output_folder::commit() {
    // Should one rename fail, the destructor removes the temporaries left; unlinking one already
    // renamed finds nothing.
    for (const fs::path& file : staged_) put_in_place(file);
    staged_.clear();
}

} // namespace nile::cli
