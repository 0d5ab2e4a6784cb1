// Fuzz target: the nile command line, in-process. The input is split at whitespace into argv words
// and handed to the tool's own main (compiled in as nile_main, tests/fuzz/CMakeLists.txt). Every
// exit code is acceptable; a crash, a sanitizer report, an uncaught exception or a hang is a
// finding. scripts/fuzz runs it with -close_fd_mask=3, so the tool's output goes to /dev/null.
//
// `nile eval` is replaced by a stand-in that takes no options (an evaluation renders scenes for
// minutes and writes a report: not something to run per input). The tool runs in a scratch
// folder holding copies of the spec files (sandbox_folders), so that `nile compile -o` writes
// there and never into the working tree. Two kinds of input are skipped (returned -1, so they
// never enter the corpus) because what they do is valid and merely slow or outside the tool: a
// `sample` request for more rows than row_cap (the tool prints every row of 65536 x 65536 at
// spp 2^20 if asked, and has no output cap), and paths that leave the scratch folder (/dev/stdin
// would block, /dev/zero never ends, ../ reaches the tree).
#include "commands.hpp"

#include "nile/load.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

int nile_main(int argc, char** argv);

namespace nile::cli {

// main.cpp registers every command and pairs each with the subcommand it added last, so the
// stand-in adds one too.
action add_eval_command(CLI::App& app) {
    app.add_subcommand("eval", "not fuzzed");
    return [] { return exit_ok; };
}

} // namespace nile::cli

namespace {

constexpr std::size_t max_words = 64;
constexpr const char* sandbox_folders[] = {"examples/specs", "tests/cli/specs", "tests/specs/invalid"};
constexpr std::uint64_t row_cap = 16384;

std::vector<std::string> split_words(std::string_view text) {
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < text.size() && words.size() < max_words) {
        const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0'; };
        while (i < text.size() && space(text[i])) ++i;
        const std::size_t start = i;
        while (i < text.size() && !space(text[i])) ++i;
        if (i > start) words.emplace_back(text.substr(start, i - start));
    }
    return words;
}

/// A number as CLI11 2.1 converts one (strtoull, base 0, the whole word), or nothing: then the tool
/// rejects the value, so it cannot make rows.
std::optional<std::uint64_t> number(const std::string& word) {
    if (word.empty() || word[0] == '-') return std::nullopt;
    char* end = nullptr;
    const std::uint64_t v = std::strtoull(word.c_str(), &end, 0);
    if (end != word.c_str() + word.size()) return std::nullopt;
    return v;
}

std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b) {
    if (a != 0 && b > UINT64_MAX / a) return UINT64_MAX;
    return a * b;
}

/// The values given to option `name`, as `--name V` or `--name=V`; `count` words follow a bare
/// `--name` (CLI11 takes --region's four numbers as one comma list or separate words).
std::vector<std::string> values_of(const std::vector<std::string>& words, std::string_view name, std::size_t count) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string_view w = words[i];
        if (w == name)
            for (std::size_t k = i + 1; k < words.size() && k <= i + count; ++k) out.push_back(words[k]);
        else if (w.size() > name.size() && w.substr(0, name.size()) == name && w[name.size()] == '=')
            out.emplace_back(w.substr(name.size() + 1));
    }
    return out;
}

/// The largest value any occurrence of `name` gives (a repeated option is an error anyway).
std::optional<std::uint64_t> largest(const std::vector<std::string>& words, std::string_view name) {
    std::optional<std::uint64_t> best;
    for (const std::string& v : values_of(words, name, 1))
        if (const auto n = number(v); n && (!best || *n > *best)) best = n;
    return best;
}

/// The spp a `sample` without --spp uses: the largest of the spec files among the words, or the
/// baselines' default.
std::uint64_t default_spp(const std::vector<std::string>& words) {
    std::uint64_t spp = 16;
    for (const std::string& w : words) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(w, ec)) continue;
        try {
            spp = std::max(spp, nile::load(w).plan().settings.spp);
        } catch (const nile::spec_error&) {
        }
    }
    return spp;
}

/// An upper bound of the rows `nile sample` could print for these words.
std::uint64_t rows_requested(const std::vector<std::string>& words) {
    std::uint64_t area =
        saturating_product(largest(words, "--width").value_or(0), largest(words, "--height").value_or(0));
    std::vector<std::uint64_t> region;
    for (const std::string& v : values_of(words, "--region", 4)) {
        std::size_t start = 0;
        while (start <= v.size()) {
            const std::size_t comma = std::min(v.find(',', start), v.size());
            if (const auto n = number(v.substr(start, comma - start))) region.push_back(*n);
            start = comma + 1;
        }
    }
    if (region.size() == 4 && region[0] < region[2] && region[1] < region[3])
        area = std::min(area, saturating_product(region[2] - region[0], region[3] - region[1]));
    const std::uint64_t spp = largest(words, "--spp").value_or(default_spp(words));
    return saturating_product(saturating_product(area, spp), largest(words, "--passes").value_or(1));
}

bool names_a_file_outside_the_tree(const std::vector<std::string>& words) {
    for (const std::string& w : words)
        if (w.find('/') == 0 || w.find("..") != std::string::npos || w.find("=/") != std::string::npos) return true;
    return false;
}

} // namespace

// Runs once, before the corpus is read: scripts/fuzz passes absolute paths for the corpus, the
// dictionary and the artifacts, since the working folder changes here.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    namespace fs = std::filesystem;
    const fs::path root = fs::current_path();
    std::string folder = (fs::temp_directory_path() / "nile-cli-fuzz-XXXXXX").string();
    if (!mkdtemp(folder.data())) std::abort();
    for (const char* sub : sandbox_folders) {
        fs::create_directories(fs::path{folder} / sub);
        fs::copy(root / sub, fs::path{folder} / sub,
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
    fs::current_path(folder);
    static const std::string sandbox = folder;
    std::atexit([] {
        std::error_code ec;
        fs::remove_all(sandbox, ec);
    });
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::string> words = split_words({reinterpret_cast<const char*>(data), size});
    if (names_a_file_outside_the_tree(words) || rows_requested(words) > row_cap) return -1;
    std::vector<std::string> storage{"nile"};
    storage.insert(storage.end(), words.begin(), words.end());
    std::vector<char*> argv;
    for (std::string& w : storage) argv.push_back(w.data());
    argv.push_back(nullptr);
    (void)nile_main(static_cast<int>(storage.size()), argv.data());
    return 0;
}
