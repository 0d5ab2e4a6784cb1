// nile eval's output folder: held by one run at a time, and written so that a run that fails or is
// stopped leaves what an earlier run wrote as it was. Each file is written whole to a temporary
// beside its place, and the temporaries are renamed into place once the run has computed
// everything (a rename replaces a file in one step: a reader sees the old file or the new one).
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace nile::cli {

/// Writes `content` to `file` through a temporary renamed onto it (creating its folder). Throws
/// write_error naming `file`.
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

class output_folder {
public:
    /// Creates `dir` and takes its lock file, DIR/nile-eval.lock, which holds this process's pid.
    /// Throws std::runtime_error when the folder cannot be written or another run holds it; a lock
    /// file that no live run holds (one left by a run that was killed) is taken over, and the
    /// temporaries such a run left are removed.
    explicit output_folder(std::filesystem::path dir);
    output_folder(const output_folder&) = delete;
    output_folder& operator=(const output_folder&) = delete;
    /// Removes the temporaries not committed and the lock file.
    ~output_folder();

    [[nodiscard]] const std::filesystem::path& path() const noexcept { return dir_; }

    /// Writes `content` to a temporary for DIR/`relative`; commit() puts it in place. Throws
    /// write_error naming DIR/`relative`.
    void stage(const std::filesystem::path& relative, std::string_view content);

    /// Renames the staged files onto their places, in the order they were staged.
    void commit();

private:
    std::filesystem::path dir_;
    std::filesystem::path lock_file_;
    int lock_ = -1;
    std::vector<std::filesystem::path> staged_;
};

} // namespace nile::cli
