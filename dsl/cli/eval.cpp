// nile eval: accuracy versus time. For each scene × sampler × spp (powers of two) ×
// seed it renders the scene with the simulator (dsl/eval/), measures the RMSE over the
// image against a cached high-spp reference with the reference's own variance subtracted, times
// the sampler alone and each image's render (wall and CPU time), measures the error's spectrum on
// larger images against a reference of their own, and writes DIR/results.csv, gnuplot plots (when
// gnuplot is on PATH, eval_plots.hpp) and DIR/report.md. The output folder is held by one run at a
// time and its files are replaced only once a run has computed everything (output_folder.hpp).
#include "commands.hpp"
#include "eval_plots.hpp"
#include "external_program.hpp"
#include "output.hpp"
#include "output_folder.hpp"

// The evaluation's headline, scenes, simulator and sample sources (dsl/eval/).
#include "headline.hpp"
#include "scene.hpp"
#include "simulator.hpp"
#include "sources.hpp"

#include "nile/load.hpp"
#include "nile_eval_scenes.hpp" // generated from examples/scenes/*.scene

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace nile::cli {

namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;
using eval::scene;

double seconds_since(clock_type::time_point t0) {
    return std::chrono::duration<double>(clock_type::now() - t0).count();
}

/// The CPU time of the calling thread.
double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

/// The `q` quantile (0 to 1) of `values`, interpolating between the two nearest; 0 for none.
double quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const double position = q * static_cast<double>(values.size() - 1);
    const auto below = static_cast<std::size_t>(position);
    const std::size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

int thread_count() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

bool main_thread() {
#ifdef _OPENMP
    return omp_get_thread_num() == 0;
#else
    return true;
#endif
}

/// The sizes of one run.
struct plan {
    std::string mode;
    int image_shift; // each side of a scene's image (`image W H`, 32 × 32 unless it says) times 2^shift
    int max_log2_spp;
    int seeds;
    std::uint64_t reference_spp;
    int reference_seeds;
    std::uint64_t image_spp;             // the spp of the error images, spectra and low-spp images
    std::uint32_t width = 0, height = 0; // the image of the scene at hand (sized_for)
};

/// The plan with the image of scene `sc`.
plan sized_for(plan p, const scene& sc) {
    const auto side = [&p](std::uint32_t s) {
        return p.image_shift >= 0 ? s << p.image_shift : std::max(1u, s >> -p.image_shift);
    };
    p.width = side(sc.width);
    p.height = side(sc.height);
    return p;
}

/// "each scene's image (32x32 unless it sets one) halved": a plan's image as --help and the report state it.
std::string image_text(const plan& p) {
    const std::string what = "each scene's image (32x32 unless it sets one)";
    return p.image_shift < 0 ? what + " halved" : p.image_shift > 0 ? what + " doubled" : what;
}

plan plan_for(bool quick, bool full) {
    // The default goes to 1024 spp with 8 seeds within the 12 minutes on 2 idle cores that
    // docs/RESULTS.md measures, references included; for that the two eight-bounce scenes render a
    // smaller image (their `image` lines). Its references take 8192 spp, so the noise floor stays
    // below the error at 1024 spp.
    if (quick) return {"quick", -1, 6, 4, 1024, 4, 4};
    if (full) return {"full", 1, 12, 16, 1u << 16, 4, 16};
    return {"default", 0, 10, 8, 8192, 4, 16};
}

/// "each scene's image (32x32 unless it sets one), spp up to 1024, 8 seeds": a plan's sizes as
/// --help states them.
std::string describe(const plan& p) {
    std::string out = image_text(p);
    out += ", spp up to ";
    out += std::to_string(std::uint64_t{1} << p.max_log2_spp);
    out += ", ";
    out += std::to_string(p.seeds);
    out += " seeds";
    return out;
}

// ---- rendering ----------------------------------------------------------------------------------

using image_buffer = std::vector<double>;

/// One sampler prepared for a scene at one spp: renders an image per seed and times the sampler.
class prepared_sampler {
public:
    prepared_sampler(const scene& sc, const std::string& name, std::uint64_t spp, image img)
        : sc_{&sc}, name_{name}, spp_{spp}, img_{img}, layout_{eval::layout_for_baselines(sc)} {
        // The scene parser keeps every scene within what these specs hold; were one not, the
        // error must not name a file that does not exist.
        if (eval::is_nile_config(name))
            spec_ = std::make_unique<dynamic_spec>(load_text(
                eval::nile_spec_text(sc, name, spp), "(the " + name + " spec generated for scene " + sc.name + ")"));
    }

    /// The per-pixel estimates of seed `seed`, rendered on all threads; `on_pixel`, when given,
    /// runs after each pixel (on the thread that rendered it). `cpu_seconds`, when given, receives
    /// the CPU time of the render, all threads summed (for_each_source).
    image_buffer render(std::uint64_t seed, const std::function<void()>& on_pixel = {},
                        double* cpu_seconds = nullptr) const {
        image_buffer out(static_cast<std::size_t>(img_.width) * img_.height);
        const eval::camera cam{*sc_, img_.width, img_.height};
        const double cpu = for_each_source(
            seed,
            [&](std::uint32_t x, std::uint32_t y, const auto& make_source) {
                double sum = 0;
                for (std::uint64_t s = 0; s < spp_; ++s) sum += eval::radiance(*sc_, cam, x, y, make_source(s));
                out[static_cast<std::size_t>(y) * img_.width + x] = sum / static_cast<double>(spp_);
                if (on_pixel) on_pixel();
            },
            true);
        if (cpu_seconds) *cpu_seconds = cpu;
        require_finite(out);
        return out;
    }

    /// Nanoseconds per sample of the sampler alone, on one thread: every subspace of the scene
    /// (every array element, and the film when the scene filters) for the first pixels, up to
    /// about 2^16 samples.
    double sampler_ns_per_sample(std::uint64_t seed) const {
        const std::uint64_t budget = 1u << 16;
        const std::uint64_t pixels =
            std::clamp<std::uint64_t>(budget / spp_, 1, std::uint64_t{img_.width} * img_.height);
        double sink = 0;
        std::uint64_t count = 0;
        const auto t0 = clock_type::now();
        for_each_source(
            seed,
            [&](std::uint32_t x, std::uint32_t y, const auto& make_source) {
                if (std::uint64_t{y} * img_.width + x >= pixels) return;
                for (std::uint64_t s = 0; s < spp_; ++s) {
                    const auto src = make_source(s);
                    if (sc_->film != eval::film_filter::none) {
                        const eval::point2 f = src.film();
                        sink += f.x + f.y;
                    }
                    for (std::size_t i = 0; i < sc_->subspaces.size(); ++i)
                        for (int k = 0; k < sc_->subspaces[i].count; ++k) {
                            const eval::point2 v = src.get(static_cast<int>(i), k);
                            sink += v.x + v.y;
                        }
                    ++count;
                }
            },
            false);
        const double ns = seconds_since(t0) * 1e9 / static_cast<double>(std::max<std::uint64_t>(count, 1));
        volatile double keep = sink;
        (void)keep;
        return ns;
    }

    /// A baseline with fewer dimensions than the scene needs cannot sample it.
    bool fits() const {
        if (spec_) return true;
        const auto b = make_baseline(name_, img_, spp_, 0);
        return std::visit([&](const auto& s) { return s.max_dimensions() >= layout_.dimensions; }, b);
    }

private:
    // A pixel of inf or NaN makes the image's MSE NaN, which the noise-floor subtraction turned
    // into an RMSE of 0, a perfect score: an error naming the scene instead.
    void require_finite(const image_buffer& out) const {
        for (std::size_t i = 0; i < out.size(); ++i)
            if (!std::isfinite(out[i]))
                throw std::runtime_error("scene " + sc_->name + ": " + name_ + " at " + std::to_string(spp_) +
                                         " spp renders pixel (" + std::to_string(i % img_.width) + ", " +
                                         std::to_string(i / img_.width) + ") as " + std::to_string(out[i]) +
                                         ": the scene's values overflow the simulator");
    }

    // Calls body(x, y, make_source) for every pixel (in parallel when `parallel`), where
    // make_source(s) gives the sample_source of sample s of that pixel. Returns the CPU seconds of
    // the sampler's setup and of every thread's pixels, summed.
    template <class Body>
    double for_each_source(std::uint64_t seed, Body&& body, bool parallel) const {
        const auto n = static_cast<std::int64_t>(img_.width) * img_.height;
        const std::uint32_t w = img_.width;
        const double setup_start = thread_cpu_seconds();
        if (spec_) {
            const dynamic_sampler sampler{*spec_, img_, seed, samples_per_pixel{spp_}};
            const auto entries = eval::entries_for(*sc_, sampler.plan());
            const double setup = thread_cpu_seconds() - setup_start;
            return setup + cpu_timed_loop(n, parallel, [&](std::int64_t i) {
                       const auto x = static_cast<std::uint32_t>(i % w), y = static_cast<std::uint32_t>(i / w);
                       const auto px = sampler.pixel(x, y);
                       body(x, y, [&](std::uint64_t s) { return eval::dynamic_source{px.sample(s), &entries}; });
                   });
        }
        const auto any = make_baseline(name_, img_, spp_, seed);
        return std::visit(
            [&](const auto& b) {
                using B = std::decay_t<decltype(b)>;
                const double setup = thread_cpu_seconds() - setup_start;
                return setup + cpu_timed_loop(n, parallel, [&](std::int64_t i) {
                           const auto x = static_cast<std::uint32_t>(i % w), y = static_cast<std::uint32_t>(i / w);
                           body(x, y,
                                [&](std::uint64_t s) { return eval::baseline_source<B>{&b, &layout_, sc_, x, y, s}; });
                       });
            },
            any);
    }

    // Runs body(i) for i in [0, n), on all threads when `parallel`, and returns the CPU seconds
    // the threads spent on it, summed. Each thread's clock stops when its share is done: the
    // process's CPU clock also counts the time OpenMP's idle threads spin waiting for work, which
    // on a busy machine outweighed a small image's work and broke the time curves' order.
    template <class Body>
    static double cpu_timed_loop(std::int64_t n, bool parallel, Body&& body) {
        double cpu = 0;
#pragma omp parallel reduction(+ : cpu) if (parallel)
        {
            const double start = thread_cpu_seconds();
#pragma omp for schedule(dynamic, 4) nowait
            for (std::int64_t i = 0; i < n; ++i) body(i);
            cpu += thread_cpu_seconds() - start;
        }
        return cpu;
    }

    const scene* sc_;
    std::string name_;
    std::uint64_t spp_;
    image img_;
    eval::dimension_layout layout_;
    std::unique_ptr<dynamic_spec> spec_;
};

// ---- references ---------------------------------------------------------------------------------

struct reference {
    image_buffer mean;
    image_buffer variance; // of the mean, per pixel
    double floor = 0;      // the mean over pixels of the variance: what an MSE cannot go below
    bool cached = false;
};

std::uint64_t fnv1a(std::string_view bytes) {
    std::uint64_t h = 1469598103934665603ull;
    for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h;
}

/// A cache entry starts with this header; the mean image and the variance image follow (doubles,
/// this machine's byte order). An entry whose header or checksum does not match is damaged: a
/// file of the right size with garbage inside was once used as it was.
struct cache_header {
    char magic[8] = {'n', 'i', 'l', 'e', '-', 'r', 'e', 'f'};
    std::uint32_t format_version = 1;
    std::uint32_t width = 0, height = 0, seeds = 0;
    std::uint64_t spp = 0;
    std::uint64_t scene_hash = 0; // of the scene's text and the plan's sizes
    std::uint64_t checksum = 0;   // of the two images' bytes
};
static_assert(sizeof(cache_header) == 48, "the header has no padding: its bytes are the file's");

/// The cached reference in `file`, or nothing: none cached, or a damaged entry (with a warning).
std::optional<reference> read_cached_reference(const fs::path& file, const cache_header& expected, std::size_t pixels) {
    std::ifstream in{file, std::ios::binary};
    if (!in) return std::nullopt;
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const std::string entry = bytes.str();
    const auto damaged = [&file](const std::string& why) {
        std::cerr << "nile eval: warning: the cached reference " << file.string() << " is damaged (" << why
                  << "): rendering it again\n";
        return std::nullopt;
    };
    const std::size_t image_bytes = pixels * sizeof(double);
    if (entry.size() != sizeof(cache_header) + 2 * image_bytes)
        return damaged(std::to_string(entry.size()) + " bytes, expected " +
                       std::to_string(sizeof(cache_header) + 2 * image_bytes));
    cache_header h;
    std::memcpy(&h, entry.data(), sizeof h);
    const std::string_view images = std::string_view{entry}.substr(sizeof h);
    if (std::memcmp(h.magic, expected.magic, sizeof h.magic) != 0) return damaged("no nile reference header");
    if (h.format_version != expected.format_version)
        return damaged("format version " + std::to_string(h.format_version) + ", expected " +
                       std::to_string(expected.format_version));
    if (h.width != expected.width || h.height != expected.height || h.seeds != expected.seeds ||
        h.spp != expected.spp || h.scene_hash != expected.scene_hash)
        return damaged("the header is another scene's or another plan's");
    if (h.checksum != fnv1a(images)) return damaged("checksum mismatch");
    reference ref;
    ref.mean.resize(pixels);
    ref.variance.resize(pixels);
    std::memcpy(ref.mean.data(), images.data(), image_bytes);
    std::memcpy(ref.variance.data(), images.data() + image_bytes, image_bytes);
    ref.cached = true;
    return ref;
}

/// Caches a reference; a cache that cannot be written is a warning, not the run's failure.
void write_cached_reference(const fs::path& file, cache_header header, const reference& ref,
                            const std::string& scene_name) {
    std::string images(2 * ref.mean.size() * sizeof(double), '\0');
    std::memcpy(images.data(), ref.mean.data(), ref.mean.size() * sizeof(double));
    std::memcpy(images.data() + ref.mean.size() * sizeof(double), ref.variance.data(),
                ref.variance.size() * sizeof(double));
    header.checksum = fnv1a(images);
    std::string entry(sizeof header, '\0');
    std::memcpy(entry.data(), &header, sizeof header);
    try {
        write_file_atomically(file, entry + images);
    } catch (const write_error& e) {
        std::cerr << "nile eval: warning: cannot cache the reference of " << scene_name << " in " << file.string()
                  << ": " << e.reason << '\n';
    }
}

/// A line on stderr redrawn in place: a label, a bar of the work done, the time left, and what is
/// being done now. add() may be called from any thread; the others from one thread only.
class progress_bar {
public:
    progress_bar(std::string label, std::uint64_t total)
        : label_{std::move(label)}, total_{total}, t0_{clock_type::now()} {}
    void add(std::uint64_t n) { done_ += n; }
    /// Names the step now running after the time left, from the next draw on.
    void set_detail(std::string detail) { detail_ = std::move(detail); }
    void draw(bool force = false) {
        const double elapsed = seconds_since(t0_);
        if (!force && elapsed - last_ < 0.25) return;
        last_ = elapsed;
        const double f = total_ ? static_cast<double>(done_.load()) / static_cast<double>(total_) : 1;
        const int width = 30, filled = static_cast<int>(f * width);
        std::ostringstream line;
        line << '\r' << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
             << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << std::setw(3)
             << static_cast<int>(f * 100) << "% ";
        if (f > 0 && f < 1)
            line << std::fixed << std::setprecision(1) << elapsed * (1 - f) / f << " s left";
        else
            line << std::fixed << std::setprecision(1) << elapsed << " s";
        if (!detail_.empty()) line << "  " << detail_;
        std::string text = line.str();
        // Blanks over the rest of a longer line drawn before.
        const std::size_t length = text.size();
        text.append(drawn_ > length ? drawn_ - length : 0, ' ');
        drawn_ = length;
        std::cerr << text << std::flush;
    }
    void finish() {
        done_ = total_;
        detail_.clear();
        draw(true);
        std::cerr << '\n';
    }

private:
    std::string label_;
    std::uint64_t total_;
    std::atomic<std::uint64_t> done_{0};
    clock_type::time_point t0_;
    double last_ = -1;
    std::string detail_;
    std::size_t drawn_ = 0; // the length of the line last drawn
};

/// The reference of a scene: nile-start (the paper's reference sampler) at plan.reference_spp over
/// plan.reference_seeds seeds of its own, cached under DIR/cache in a file named by the hash of
/// the scene and the plan (a scene's name can be as long as a file name may be).
reference make_reference(const scene& sc, const plan& p, const fs::path& cache_dir) {
    const image img{p.width, p.height};
    const std::size_t n = static_cast<std::size_t>(p.width) * p.height;
    const std::string key = sc.text + "|" + std::to_string(p.width) + "x" + std::to_string(p.height) + "|" +
                            std::to_string(p.reference_spp) + "x" + std::to_string(p.reference_seeds) + "|simulator-1";
    cache_header header;
    header.width = p.width;
    header.height = p.height;
    header.seeds = static_cast<std::uint32_t>(p.reference_seeds);
    header.spp = p.reference_spp;
    header.scene_hash = fnv1a(key);
    std::ostringstream name;
    name << "reference-" << std::hex << header.scene_hash << ".ref";
    const fs::path file = cache_dir / name.str();
    if (std::optional<reference> cached = read_cached_reference(file, header, n)) {
        cached->floor = std::accumulate(cached->variance.begin(), cached->variance.end(), 0.0) / static_cast<double>(n);
        return *cached;
    }
    reference ref;

    const int seeds = p.reference_seeds;
    std::vector<image_buffer> per_seed;
    progress_bar bar{"reference " + sc.name + " " + std::to_string(p.width) + "x" + std::to_string(p.height),
                     static_cast<std::uint64_t>(seeds) * n};
    const prepared_sampler reference_sampler{sc, "nile-start", p.reference_spp, img};
    for (int r = 0; r < seeds; ++r)
        per_seed.push_back(reference_sampler.render(0x5eed0000u + static_cast<std::uint64_t>(r), [&bar] {
            bar.add(1);
            if (main_thread()) bar.draw();
        }));
    bar.finish();
    ref.mean.assign(n, 0);
    ref.variance.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        double m = 0;
        for (const auto& img_s : per_seed) m += img_s[i];
        m /= seeds;
        double v = 0;
        for (const auto& img_s : per_seed) v += (img_s[i] - m) * (img_s[i] - m);
        ref.mean[i] = m;
        ref.variance[i] = seeds > 1 ? v / (seeds - 1) / seeds : 0; // the variance of the mean
    }
    ref.floor = std::accumulate(ref.variance.begin(), ref.variance.end(), 0.0) / static_cast<double>(n);
    write_cached_reference(file, header, ref, sc.name);
    return ref;
}

// ---- measurements -------------------------------------------------------------------------------

struct result_row {
    std::string scene, sampler;
    std::uint64_t spp;
    double rmse, rmse_stderr, sampler_ns, total_seconds, rmse_uncorrected, floor_rmse;
    int seeds;
    double cpu_seconds_per_image; // the median over the seeds
    std::uint32_t width, height;  // the scene's image in this run
    std::uint64_t reference_spp;
};

double mse(const image_buffer& a, const image_buffer& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return s / static_cast<double>(a.size());
}

/// The spectra's images are this many pixels square whatever the plan's size: the radial curve of
/// a 32 × 32 image has only 17 points, each the mean of few frequencies.
constexpr std::uint32_t spectrum_size = 64;

/// The plan of the spectra's reference: spectrum_size² pixels with at most as many samples in all
/// as the plan's own reference (its spp the power of two below that share), so it costs no more
/// (and is the same reference when the sizes match).
plan spectrum_reference_plan(plan p) {
    p.reference_spp = std::bit_floor(
        std::max<std::uint64_t>(1, p.reference_spp * p.width * p.height / (spectrum_size * spectrum_size)));
    p.width = p.height = spectrum_size;
    return p;
}

/// A W × H image as gnuplot's matrix data: a line per row.
std::string matrix_text(const image_buffer& m, std::uint32_t w, std::uint32_t h) {
    std::ostringstream out;
    out << std::setprecision(7);
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) out << (x ? " " : "") << m[static_cast<std::size_t>(y) * w + x];
        out << '\n';
    }
    return out.str();
}

// ---- discrepancy ---------------------------------------------------------------------------------

/// Hickernell's generalised L2 discrepancy (squared) of N points in [0,1)^s.
double gl2_squared(const std::vector<std::vector<double>>& pts, std::size_t s) {
    const double n = static_cast<double>(pts.size());
    double a = 0, b = 0;
    for (const auto& p : pts) {
        double prod = 1, diag = 1;
        for (std::size_t k = 0; k < s; ++k) {
            prod *= (3 - p[k] * p[k]) / 2;
            diag *= 2 - p[k];
        }
        a += prod;
        b += diag;
    }
    for (std::size_t i = 0; i < pts.size(); ++i)
        for (std::size_t j = i + 1; j < pts.size(); ++j) {
            double prod = 1;
            for (std::size_t k = 0; k < s; ++k) prod *= 2 - std::max(pts[i][k], pts[j][k]);
            b += 2 * prod;
        }
    return std::pow(4.0 / 3.0, static_cast<double>(s)) - 2 / n * a + b / (n * n);
}

/// GL2 discrepancy of per-pixel sample sets in the first s = 2, 4, ..., 2 + 2·pairs dimensions
/// (film, then `pairs` 2D subspaces), averaged over `pixels` pixels and `seeds` seeds.
std::vector<double> pixel_discrepancy(const std::string& name, std::uint64_t spp, int pairs, int pixels, int seeds) {
    std::vector<double> out(static_cast<std::size_t>(pairs + 1), 0.0);
    const image img{16, 16};
    std::unique_ptr<dynamic_spec> spec;
    if (eval::is_nile_config(name))
        spec = std::make_unique<dynamic_spec>(
            load_text("sampler disc {\n  dims 0.." + std::to_string(pairs - 1) + " = " + name.substr(5) + " as d;\n}\n",
                      name + ".nile"));
    for (int seed = 0; seed < seeds; ++seed) {
        std::vector<std::vector<std::vector<double>>> sets(static_cast<std::size_t>(pixels));
        if (spec) {
            const dynamic_sampler sampler{*spec, img, static_cast<std::uint64_t>(seed), samples_per_pixel{spp}};
            for (int p = 0; p < pixels; ++p) {
                const auto px = sampler.pixel(static_cast<std::uint32_t>(p % 16), static_cast<std::uint32_t>(p / 16));
                for (std::uint64_t s = 0; s < spp; ++s) {
                    const auto smp = px.sample(s);
                    const value2 f = smp.film();
                    std::vector<double> v{f.x, f.y};
                    for (int k = 0; k < pairs; ++k) {
                        const value2 d = std::get<value2>(smp.get("d", static_cast<std::size_t>(k)));
                        v.push_back(d.x);
                        v.push_back(d.y);
                    }
                    sets[static_cast<std::size_t>(p)].push_back(std::move(v));
                }
            }
        } else {
            const auto any = make_baseline(name, img, spp, static_cast<std::uint64_t>(seed));
            std::visit(
                [&](const auto& b) {
                    for (int p = 0; p < pixels; ++p) {
                        const auto x = static_cast<std::uint32_t>(p % 16), y = static_cast<std::uint32_t>(p / 16);
                        for (std::uint64_t s = 0; s < spp; ++s) {
                            const film_fixed f = b.film(x, y, s);
                            std::vector<double> v{to_unit_float(f.x), to_unit_float(f.y)};
                            for (int d = 0; d < 2 * pairs; ++d) v.push_back(to_unit_float(b.value(x, y, s, d)));
                            sets[static_cast<std::size_t>(p)].push_back(std::move(v));
                        }
                    }
                },
                any);
        }
        for (const auto& set : sets)
            for (int k = 0; k <= pairs; ++k)
                out[static_cast<std::size_t>(k)] +=
                    std::sqrt(std::max(0.0, gl2_squared(set, static_cast<std::size_t>(2 + 2 * k))));
    }
    for (double& v : out) v /= pixels * seeds;
    return out;
}

// ---- plots and report ----------------------------------------------------------------------------

/// A gnuplot script to run once the data it plots is in place. Its folder and its scene's name
/// reach it as data (`gnuplot -c SCRIPT ARG1 ARG2`: the script reads ARG1 and ARG2), never as
/// gnuplot text, so any path and any name work: a quote in a path ended the string it was written
/// into and lost every plot.
struct gnuplot_job {
    fs::path script;
    std::vector<std::string> arguments;
};

struct scene_outcome {
    std::string name, effects, subspaces;
    std::uint32_t width = 0, height = 0;
    double floor_rmse;
    bool reference_cached;
    std::map<std::string, eval_plots::radial_spectrum> spectra; // sampler → error spectrum, mean over seeds
    double error_scale = 0;   // the error images' colour range: the 99th percentile of |error| over them all
    double reference_max = 0; // the brightest reference pixel (the images' colour range)
    std::vector<std::string> skipped;
};

std::string fmt(double v, int precision = 3) {
    return eval_plots::number(v, precision);
}

// ---- headline -------------------------------------------------------------------------------------

/// The baseline the headline does not count as a rival: `sobol`'s film is the same for every seed,
/// so its standard error is not the spread of a randomised sampler (owensobol is its randomised twin).
constexpr std::string_view deterministic_baseline = "sobol";

/// Every sampler's measurement of one scene at one spp.
std::vector<eval::measurement> measurements(const std::vector<result_row>& rows, const std::string& scene,
                                            std::uint64_t spp) {
    std::vector<eval::measurement> out;
    for (const result_row& r : rows)
        if (r.scene == scene && r.spp == spp) out.push_back({r.sampler, r.rmse, r.rmse_stderr});
    return out;
}

/// The best NILE configuration against the best randomised baseline at `spp`.
eval::comparison best_against_best(const std::vector<result_row>& rows, const std::string& scene, std::uint64_t spp) {
    std::vector<eval::measurement> nile, rivals;
    for (eval::measurement& m : measurements(rows, scene, spp)) {
        if (eval::is_nile_config(m.sampler))
            nile.push_back(std::move(m));
        else if (m.sampler != deterministic_baseline)
            rivals.push_back(std::move(m));
    }
    return eval::compare_best(nile, rivals);
}

std::string verdict_text(eval::comparison::verdict v) {
    switch (v) {
    case eval::comparison::verdict::nile_lower: return "NILE lower";
    case eval::comparison::verdict::tie: return "tie";
    default: return "**baseline lower**";
    }
}

/// "## Headline": per scene, the best NILE configuration against the best randomised baseline at
/// `low` and `top` spp, then where NILE loses and which configuration to use for each scene's effects.
std::string headline_section(const std::vector<result_row>& rows, const std::vector<scene>& scenes, std::uint64_t low,
                             std::uint64_t top, int seeds) {
    const auto cell = [](const std::vector<eval::measurement>& best) {
        return eval::tie_text(best) + " " + fmt(best.front().rmse) + " ± " + fmt(best.front().standard_error, 2);
    };
    std::ostringstream md;
    md << "## Headline\n\nPer scene, the best NILE configuration against the best randomised baseline (every baseline "
          "but `"
       << deterministic_baseline << "`, whose film does not vary with the seed), RMSE ± standard error over " << seeds
       << " seeds. Two samplers **tie** when they differ by at most one standard error of their difference (the root "
          "sum "
       << "of squares of their standard errors); a side's best lists what ties with it. Ratio: NILE over baseline.\n\n"
       << "| scene | best NILE @ " << low << " | best baseline @ " << low << " | ratio | | best NILE @ " << top
       << " | best baseline @ " << top << " | ratio | |\n|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::string> losses, advice;
    for (const scene& sc : scenes) {
        md << "| " << sc.name;
        for (const std::uint64_t spp : {low, top}) {
            const eval::comparison c = best_against_best(rows, sc.name, spp);
            md << " | " << cell(c.nile) << " | " << cell(c.baseline) << " | " << fmt(c.ratio()) << " | "
               << verdict_text(c.outcome);
            if (c.outcome == eval::comparison::verdict::baseline_lower)
                losses.push_back(sc.name + " at " + std::to_string(spp) + " spp (" + eval::tie_text(c.baseline) +
                                 ", ratio " + fmt(c.ratio()) + ")");
            if (spp == top) {
                std::string effects;
                for (const auto& e : sc.effects()) effects += (effects.empty() ? "" : ", ") + e;
                const bool all_tie = c.nile.size() == eval::nile_elements.size();
                advice.push_back("- " + (effects.empty() ? std::string{"no effect"} : effects) + " (" + sc.name +
                                 "): " +
                                 (all_tie ? std::string{"any; every configuration ties"}
                                          : eval::tie_text(c.nile) + (c.nile.size() > 1 ? " (a tie)" : "")));
            }
        }
        md << " |\n";
    }
    md << "\nWhere NILE loses (baseline lower by more than one standard error): ";
    if (losses.empty())
        md << "nowhere.\n";
    else {
        for (std::size_t i = 0; i < losses.size(); ++i) md << (i ? "; " : "") << losses[i];
        md << ".\n";
    }
    md << "\nWhich NILE configuration to use, by the effects of each scene (the best at " << top << " spp):\n\n";
    for (const std::string& line : advice) md << line << "\n";
    return md.str() + "\n";
}

/// The largest scene file nile eval reads (docs/SCENES.md).
constexpr std::size_t max_scene_file_bytes = std::size_t{16} << 20;

struct options {
    std::string scene;
    std::string out = "nile-eval";
    bool quick = false, full = false;
};

std::vector<scene> select_scenes(const options& opt) {
    std::vector<scene> out;
    if (opt.scene.empty()) {
        for (const auto& [name, text] : eval_scenes::all)
            out.push_back(eval::parse_scene(text, std::string{name} + ".scene", std::string{name}));
        return out;
    }
    for (const auto& [name, text] : eval_scenes::all)
        if (opt.scene == name) {
            out.push_back(eval::parse_scene(text, std::string{name} + ".scene", std::string{name}));
            return out;
        }
    const fs::path file{opt.scene};
    // A directory opens as a stream and reads as nothing, which would be reported as a scene
    // without a camera.
    if (std::error_code ec; fs::is_directory(file, ec))
        throw std::runtime_error("'" + opt.scene + "' is a directory, not a scene file");
    std::ifstream in{file, std::ios::binary};
    if (!in) {
        std::string known;
        for (const auto& [name, text] : eval_scenes::all) known += (known.empty() ? "" : ", ") + std::string{name};
        throw std::runtime_error("no built-in scene '" + opt.scene + "' (built in: " + known + ") and no such file");
    }
    // Read up to the limit: a device (/dev/urandom) or a pipe may never end.
    std::string text, chunk(std::size_t{1} << 16, '\0');
    while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
        text.append(chunk, 0, static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_scene_file_bytes)
            throw std::runtime_error("the scene file " + file.string() +
                                     " is larger than 16 MiB, the limit of a scene file");
    }
    if (in.bad()) throw std::runtime_error("cannot read the scene file " + file.string());
    out.push_back(eval::parse_scene(text, file.string(), file.stem().string()));
    return out;
}

/// A scene made ready for its sampler runs: its plan (with the scene's image), its references and
/// a sampler's work in samples, for the progress line.
struct scene_run {
    const scene* sc;
    plan p;
    image img;
    reference ref, spectrum_ref;
    std::uint64_t samples; // spp 1 .. 2^max_log2_spp over the seeds, and the spectra's renders
    fs::path dir;          // in the output folder; a scene's name is an identifier
};

/// The scene's name, effects and subspaces as the report states them.
scene_outcome outcome_of(const scene& sc, const plan& p) {
    scene_outcome out;
    out.name = sc.name;
    out.width = p.width;
    out.height = p.height;
    for (const auto& e : sc.effects()) out.effects += (out.effects.empty() ? "" : ", ") + e;
    if (sc.film != eval::film_filter::none) out.subspaces = "film";
    for (const auto& s : sc.subspaces)
        out.subspaces +=
            (out.subspaces.empty() ? "" : ", ") + s.name + (s.array ? "[" + std::to_string(s.count) + "]" : "");
    if (out.subspaces.empty()) out.subspaces = "none";
    return out;
}

/// Per pixel rendered: `spp` samples more on the progress line, drawn by the main thread.
std::function<void()> count_pixels_of(progress_bar& bar, std::uint64_t spp) {
    return [&bar, spp] {
        bar.add(spp);
        if (main_thread()) bar.draw();
    };
}

void show_step(progress_bar& bar, const plan& p, const std::string& what, int seed) {
    bar.set_detail(what + ", seed " + std::to_string(seed + 1) + "/" + std::to_string(p.seeds));
}

/// One sampler at one spp over every seed: its results row. The error and the image of seed 0 at
/// the plan's image_spp are staged, and their magnitudes added to `error_magnitudes`.
result_row measure_spp(const scene_run& s, const std::string& name, std::uint64_t spp, progress_bar& bar,
                       output_folder& folder, std::vector<double>& error_magnitudes) {
    const plan& p = s.p;
    const prepared_sampler ps{*s.sc, name, spp, s.img};
    const auto t0 = clock_type::now();
    std::vector<double> rmses, cpu_seconds;
    double raw = 0;
    for (int seed = 0; seed < p.seeds; ++seed) {
        show_step(bar, p, std::to_string(spp) + " spp", seed);
        double cpu = 0;
        const image_buffer est = ps.render(static_cast<std::uint64_t>(seed), count_pixels_of(bar, spp), &cpu);
        cpu_seconds.push_back(cpu);
        const double e = mse(est, s.ref.mean);
        raw += e;
        rmses.push_back(std::sqrt(std::max(0.0, e - s.ref.floor)));
        if (spp == p.image_spp && seed == 0) {
            image_buffer err(est.size());
            for (std::size_t i = 0; i < est.size(); ++i) err[i] = est[i] - s.ref.mean[i];
            for (double v : err) error_magnitudes.push_back(std::abs(v));
            folder.stage(s.dir / (name + "-error.dat"), matrix_text(err, p.width, p.height));
            folder.stage(s.dir / (name + "-image.dat"), matrix_text(est, p.width, p.height));
        }
    }
    const double total = seconds_since(t0);
    const double mean = std::accumulate(rmses.begin(), rmses.end(), 0.0) / static_cast<double>(rmses.size());
    double var = 0;
    for (double r : rmses) var += (r - mean) * (r - mean);
    const double stderr_ =
        rmses.size() > 1 ? std::sqrt(var / static_cast<double>(rmses.size() - 1) / static_cast<double>(rmses.size()))
                         : 0;
    return {s.sc->name,
            name,
            spp,
            mean,
            stderr_,
            ps.sampler_ns_per_sample(0),
            total,
            std::sqrt(raw / p.seeds),
            std::sqrt(s.ref.floor),
            p.seeds,
            quantile(std::move(cpu_seconds), 0.5),
            p.width,
            p.height,
            p.reference_spp};
}

/// One sampler's error spectrum at the plan's image_spp, the mean over the seeds; rendered after the
/// timed renders, so it is no part of any spp's time.
eval_plots::radial_spectrum measure_spectrum(const scene_run& s, const std::string& name, progress_bar& bar) {
    const plan& p = s.p;
    const prepared_sampler sampler{*s.sc, name, p.image_spp, image{spectrum_size, spectrum_size}};
    eval_plots::radial_spectrum spectrum;
    for (int seed = 0; seed < p.seeds; ++seed) {
        show_step(bar, p, "spectrum at " + std::to_string(p.image_spp) + " spp", seed);
        image_buffer err = sampler.render(static_cast<std::uint64_t>(seed), count_pixels_of(bar, p.image_spp));
        for (std::size_t i = 0; i < err.size(); ++i) err[i] -= s.spectrum_ref.mean[i];
        spectrum.add(eval_plots::radial_power_spectrum(err, spectrum_size), 1.0 / p.seeds);
    }
    return spectrum;
}

/// Every sampler on one scene: its rows are appended to `rows`, its data files staged; the scene's outcome.
scene_outcome evaluate_scene(const scene& sc, const plan& run, const fs::path& cache,
                             const std::vector<std::string>& samplers, output_folder& folder,
                             std::vector<result_row>& rows) {
    const plan p = sized_for(run, sc);
    scene_outcome outcome = outcome_of(sc, p);
    const std::uint64_t pixels = std::uint64_t{p.width} * p.height,
                        spectrum_pixels = std::uint64_t{spectrum_size} * spectrum_size;
    const scene_run s{&sc,
                      p,
                      image{p.width, p.height},
                      make_reference(sc, p, cache),
                      make_reference(sc, spectrum_reference_plan(p), cache), // the spectra's images have their own size
                      static_cast<std::uint64_t>(p.seeds) *
                          (pixels * ((std::uint64_t{2} << p.max_log2_spp) - 1) + spectrum_pixels * p.image_spp),
                      sc.name};
    outcome.floor_rmse = std::sqrt(s.ref.floor);
    outcome.reference_cached = s.ref.cached;
    outcome.reference_max = *std::max_element(s.ref.mean.begin(), s.ref.mean.end());
    folder.stage(s.dir / "reference.dat", matrix_text(s.ref.mean, p.width, p.height));

    std::vector<double> error_magnitudes; // of every sampler's error image
    const auto t_scene = clock_type::now();
    for (const std::string& name : samplers) {
        if (!prepared_sampler{sc, name, 1, s.img}.fits()) {
            outcome.skipped.push_back(name);
            std::cerr << "  " << sc.name << ": " << name << " skipped (too few dimensions)\n";
            continue;
        }
        std::ostringstream label;
        label << "  " << sc.name << ": " << std::left << std::setw(14) << name;
        progress_bar bar{label.str(), s.samples};
        for (int m = 0; m <= p.max_log2_spp; ++m)
            rows.push_back(measure_spp(s, name, std::uint64_t{1} << m, bar, folder, error_magnitudes));
        eval_plots::radial_spectrum spectrum = measure_spectrum(s, name, bar);
        folder.stage(s.dir / (name + "-spectrum.dat"), eval_plots::spectrum_text(spectrum));
        outcome.spectra[name] = std::move(spectrum);
        bar.finish();
    }
    outcome.error_scale = quantile(std::move(error_magnitudes), 0.99);
    std::cerr << "scene " << sc.name << " done in " << std::fixed << std::setprecision(1) << seconds_since(t_scene)
              << " s\n"
              << std::defaultfloat;
    return outcome;
}

/// results.csv: the documented columns, a row per scene, sampler and spp.
std::string csv_text(const std::vector<result_row>& rows) {
    std::ostringstream csv;
    csv << "scene,sampler,spp,rmse,rmse_stderr,sampler_ns_per_sample,total_seconds,seconds_per_image,rmse_uncorrected,"
           "noise_floor_rmse,seeds,width,height,reference_spp,cpu_seconds_per_image\n";
    for (const result_row& r : rows)
        csv << r.scene << ',' << r.sampler << ',' << r.spp << ',' << std::setprecision(6) << r.rmse << ','
            << r.rmse_stderr << ',' << r.sampler_ns << ',' << r.total_seconds << ',' << r.total_seconds / r.seeds << ','
            << r.rmse_uncorrected << ',' << r.floor_rmse << ',' << r.seeds << ',' << r.width << ',' << r.height << ','
            << r.reference_spp << ',' << r.cpu_seconds_per_image << '\n';
    return csv.str();
}

/// The discrepancy of per-pixel sample sets, independent of the scenes: sampler → GL2 in 2, 4, ... dimensions.
struct discrepancy_table {
    std::uint64_t spp;
    int pairs; // 2D subspaces after the film
    std::map<std::string, std::vector<double>> gl2;
};

discrepancy_table measure_discrepancy(const std::vector<std::string>& samplers, bool quick, output_folder& folder) {
    discrepancy_table out{quick ? 16u : 64u, quick ? 3 : 7, {}};
    std::ostringstream dcsv;
    dcsv << "sampler,spp,dimensions,gl2\n";
    for (const auto& name : samplers) {
        out.gl2[name] = pixel_discrepancy(name, out.spp, out.pairs, quick ? 4 : 16, quick ? 2 : 4);
        for (int k = 0; k <= out.pairs; ++k)
            dcsv << name << ',' << out.spp << ',' << 2 + 2 * k << ',' << std::setprecision(6)
                 << out.gl2[name][static_cast<std::size_t>(k)] << '\n';
    }
    folder.stage("discrepancy.csv", dcsv.str());
    return out;
}

/// Stages every scene's plot data and gnuplot script, and the discrepancy plot's: the scripts to run
/// once the folder is committed.
std::vector<gnuplot_job> stage_plots(const std::vector<scene_outcome>& outcomes, const std::vector<result_row>& rows,
                                     const std::vector<std::string>& samplers, const plan& run, std::uint64_t disc_spp,
                                     output_folder& folder) {
    const fs::path& dir = folder.path();
    std::vector<gnuplot_job> jobs;
    const std::uint64_t max_spp = std::uint64_t{1} << run.max_log2_spp;
    for (const auto& o : outcomes) {
        const fs::path sd = o.name;
        std::vector<double> rmse_at_1;
        for (const auto& name : samplers) {
            std::ostringstream d;
            bool any = false;
            for (const auto& r : rows)
                if (r.scene == o.name && r.sampler == name) {
                    d << r.spp << ' ' << std::max(r.rmse, 1e-12) << ' ' << r.rmse_stderr << ' '
                      << r.cpu_seconds_per_image << '\n';
                    if (r.spp == 1) rmse_at_1.push_back(r.rmse);
                    any = true;
                }
            if (any) folder.stage(sd / (name + ".dat"), d.str());
        }
        eval_plots::scene_plots sp{samplers,
                                   o.skipped,
                                   max_spp,
                                   run.image_spp,
                                   run.seeds,
                                   spectrum_size,
                                   o.floor_rmse,
                                   quantile(std::move(rmse_at_1), 0.5),
                                   o.error_scale > 0 ? o.error_scale : 1,
                                   o.reference_max > 0 ? o.reference_max : 1,
                                   0,
                                   ""};
        // Independent uniform samples are white noise by construction: the level to compare with.
        if (const auto white = o.spectra.find("independent"); white != o.spectra.end()) {
            sp.white_level = white->second.mean_nonzero;
            sp.white_level_of = white->first;
        }
        folder.stage(sd / "plots.gp", eval_plots::scene_script(sp));
        jobs.push_back({dir / sd / "plots.gp", {(dir / sd).string(), o.name}});
    }
    folder.stage("discrepancy.gp", eval_plots::discrepancy_script(samplers, disc_spp));
    jobs.push_back({dir / "discrepancy.gp", {dir.string()}});
    return jobs;
}

/// The report's first paragraphs: the command, the sizes and what the columns mean.
std::string report_intro(const options& opt, const plan& run, double seconds) {
    std::ostringstream md;
    md << "# nile eval report (" << run.mode << ")\n\n"
       << "Command: `nile eval" << (opt.scene.empty() ? "" : " --scene " + opt.scene) << (opt.quick ? " --quick" : "")
       << (opt.full ? " --full" : "") << " --out " << opt.out << "`; " << image_text(run) << ", spp 1.."
       << (1u << run.max_log2_spp) << " (powers of two), " << run.seeds << " seeds, " << thread_count()
       << " thread(s); wall time " << fmt(seconds, 4) << " s.\n\n"
       << "RMSE is over the image, against a reference rendered with nile-start at " << run.reference_spp
       << " spp over " << run.reference_seeds
       << " seeds of its own; the reference's own variance (the noise floor) is subtracted from each "
       << "seed's MSE before the square root, and the table gives the mean over seeds ± its standard error. "
       << "`sampler ns` is the sampler alone (film and every subspace of the scene, one thread); time is the wall time "
          "of "
       << "one image (sampler and simulator, all threads). Columns of results.csv: scene, sampler, spp, rmse, "
          "rmse_stderr, "
       << "sampler_ns_per_sample, total_seconds (all seeds), seconds_per_image, rmse_uncorrected, noise_floor_rmse, "
          "seeds, "
       << "width, height, reference_spp, cpu_seconds_per_image (the median over seeds of one image's CPU time, all "
          "threads "
       << "summed, which the time plot shows).\n\n";
    return md.str();
}

/// One sampler's line of a scene's table: RMSE at image_spp and the top spp, the slope over the
/// last four levels, the times and the error spectrum's low-band ratio.
std::string sampler_line(const scene_outcome& o, const std::string& name, const std::vector<result_row>& rows,
                         const plan& run) {
    std::vector<const result_row*> rs;
    for (const auto& r : rows)
        if (r.scene == o.name && r.sampler == name) rs.push_back(&r);
    if (rs.empty()) return "";
    const result_row* low = nullptr;
    for (auto* r : rs)
        if (r->spp == run.image_spp) low = r;
    const result_row* hi = rs.back();
    double slope = 0;
    if (rs.size() >= 4) {
        const auto* a = rs[rs.size() - 4];
        if (a->rmse > 0 && hi->rmse > 0)
            slope = std::log(hi->rmse / a->rmse) / std::log(static_cast<double>(hi->spp) / static_cast<double>(a->spp));
    }
    return "| " + name + " | " + (low ? fmt(low->rmse) + " ± " + fmt(low->rmse_stderr, 2) : "-") + " | " +
           fmt(hi->rmse) + " ± " + fmt(hi->rmse_stderr, 2) + " | " + fmt(slope, 2) + " | " + fmt(hi->sampler_ns, 3) +
           " | " + fmt(hi->total_seconds / hi->seeds, 3) + " | " +
           fmt(o.spectra.count(name) ? eval_plots::low_band_ratio(o.spectra.at(name)) : 0, 2) + " |\n";
}

/// A scene's section of the report: what it requests, a line per sampler, the ranking and its plots.
std::string scene_section(const scene_outcome& o, const std::vector<result_row>& rows,
                          const std::vector<std::string>& samplers, const plan& run, bool plots) {
    const std::uint64_t top = std::uint64_t{1} << run.max_log2_spp;
    std::ostringstream md;
    md << "## " << o.name << "\n\nImage: " << o.width << "x" << o.height
       << " pixels. Effects: " << (o.effects.empty() ? "none" : o.effects) << ". Subspaces requested: " << o.subspaces
       << ". Reference noise floor (RMSE): " << fmt(o.floor_rmse) << (o.reference_cached ? " (cached reference)" : "")
       << ".\n\n";
    if (!o.skipped.empty()) {
        md << "Skipped (the baseline has fewer dimensions than the scene needs):";
        for (const auto& s : o.skipped) md << ' ' << s;
        md << "\n\n";
    }
    md << "| sampler | RMSE @ " << run.image_spp << " spp | RMSE @ " << top
       << " spp | slope (log-log, last 4 spp) | sampler ns/sample | s/image @ " << top << " | error low-band ratio @ "
       << run.image_spp << " spp, " << spectrum_size << "x" << spectrum_size << " |\n|---|---|---|---|---|---|---|\n";
    for (const auto& name : samplers) md << sampler_line(o, name, rows, run);
    md << "\nRanking at " << top << " spp (lowest RMSE first, ties joined by =): "
       << eval::ranking_text(eval::ranked_with_ties(measurements(rows, o.name, top))) << ".\n\n";
    if (plots)
        md << "![RMSE vs spp](" << o.name << "/rmse_vs_spp.png)\n![RMSE vs CPU time](" << o.name
           << "/rmse_vs_time.png)\n\n"
           << "Error images, the radially averaged power spectra of the errors of " << spectrum_size << "x"
           << spectrum_size << " images and " << run.image_spp << "-spp images next to the reference: [errors]("
           << o.name << "/errors.png), [spectra](" << o.name << "/spectra.png), [images](" << o.name
           << "/images.png).\n\n";
    return md.str();
}

/// The report's discrepancy section: a row per sampler.
std::string discrepancy_section(const discrepancy_table& d, const std::vector<std::string>& samplers, bool plots) {
    std::ostringstream md;
    md << "## Generalised L2 discrepancy of per-pixel sample sets\n\n"
       << d.spp << " samples per pixel, the film then " << d.pairs
       << " 2D subspaces (NILE: the element on SZ dimensions 0.." << d.pairs - 1 << "; baselines: dimensions 0.."
       << 2 * d.pairs - 1 << "), Hickernell's GL2, averaged over pixels and seeds.\n\n| sampler |";
    for (int k = 0; k <= d.pairs; ++k) md << ' ' << 2 + 2 * k << "D |";
    md << "\n|---|";
    for (int k = 0; k <= d.pairs; ++k) md << "---|";
    md << '\n';
    for (const auto& name : samplers) {
        md << "| " << name << " |";
        for (double v : d.gl2.at(name)) md << ' ' << fmt(v) << " |";
        md << '\n';
    }
    if (plots) md << "\n![discrepancy](discrepancy.png)\n";
    return md.str();
}

int run_eval(const options& opt) {
    const plan run = plan_for(opt.quick, opt.full);
    const std::vector<scene> scenes = select_scenes(opt);
    // The output folder is made and locked before any work, so one that cannot be written or is
    // in use fails now, naming --out, rather than after the first reference.
    output_folder folder{opt.out};
    const fs::path& dir = folder.path();
    const auto t_all = clock_type::now();
    const std::vector<std::string> samplers = eval::sampler_names();
    std::cerr << "nile eval (" << run.mode << "): " << scenes.size() << " scene(s), " << samplers.size()
              << " samplers, spp 1.." << (1u << run.max_log2_spp) << ", " << run.seeds << " seeds, " << image_text(run)
              << ", " << thread_count() << " thread(s); output in " << dir.string() << "\n";

    std::vector<result_row> rows;
    std::vector<scene_outcome> outcomes;
    for (const scene& sc : scenes) outcomes.push_back(evaluate_scene(sc, run, dir / "cache", samplers, folder, rows));
    const discrepancy_table discrepancy = measure_discrepancy(samplers, opt.quick, folder);

    const std::optional<fs::path> gnuplot = find_on_path("gnuplot");
    std::vector<gnuplot_job> plot_jobs;
    if (gnuplot)
        plot_jobs = stage_plots(outcomes, rows, samplers, run, discrepancy.spp, folder);
    else
        std::cerr << "nile eval: gnuplot not found: no plots (install gnuplot-nox; scripts/install-deps does)\n";

    const std::uint64_t top = std::uint64_t{1} << run.max_log2_spp;
    std::string report = report_intro(opt, run, seconds_since(t_all)) +
                         headline_section(rows, scenes, std::min<std::uint64_t>(16, top), top, run.seeds);
    for (const auto& o : outcomes) report += scene_section(o, rows, samplers, run, gnuplot.has_value());
    report += discrepancy_section(discrepancy, samplers, gnuplot.has_value());
    folder.stage("results.csv", csv_text(rows));
    folder.stage("report.md", report);
    folder.commit();

    for (const gnuplot_job& job : plot_jobs) {
        std::vector<std::string> arguments{"-c", job.script.string()};
        arguments.insert(arguments.end(), job.arguments.begin(), job.arguments.end());
        if (!run_program(*gnuplot, arguments, fs::path{job.script} += ".log"))
            std::cerr << "nile eval: gnuplot failed on " << job.script.string() << " (see its .log)\n";
    }
    std::cout << "nile eval: " << rows.size() << " rows in " << (dir / "results.csv").string()
              << "; report: " << (dir / "report.md").string() << " (" << fmt(seconds_since(t_all), 4) << " s)\n";
    return exit_ok;
}

} // namespace

action add_eval_command(CLI::App& app) {
    auto opt = std::make_shared<options>();
    auto* cmd = app.add_subcommand("eval", "Accuracy versus time: render scenes with every sampler and write a report");
    // An empty value would read as the option's absence (every scene, the current folder).
    const CLI::Validator not_empty{
        [](const std::string& value) { return value.empty() ? std::string{"must not be empty"} : std::string{}; }, ""};
    cmd->add_option("--scene", opt->scene, "a built-in scene name or a .scene file (default: every built-in scene)")
        ->check(not_empty);
    auto* quick = cmd->add_flag("--quick", opt->quick,
                                "a small run: " + describe(plan_for(true, false)) +
                                    " (default: " + describe(plan_for(false, false)) + ")");
    auto* full = cmd->add_flag("--full", opt->full, "a large run: " + describe(plan_for(false, true)));
    quick->excludes(full);
    cmd->add_option("--out", opt->out, "the output folder (default nile-eval)")->check(not_empty);
    return [opt] { return run_eval(*opt); };
}

} // namespace nile::cli
