// nile eval's plots (eval_plots.hpp).
#include "eval_plots.hpp"

#include "sources.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <iomanip>
#include <numbers>
#include <sstream>

namespace nile::cli::eval_plots {

namespace {

/// Colours far enough apart to tell 16 curves apart on white; none is black or grey, which the
/// noise floor and the guide lines use.
constexpr std::array<std::string_view, 16> palette{
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
    "#bcbd22", "#000080", "#ff00ff", "#008080", "#800000", "#ffb000", "#00e000", "#6a3d9a",
};

constexpr std::string_view guide_grey = "#a0a0a0";

/// Whether sampler `name` has data files in the scene's folder.
bool rendered(const scene_plots& plots, const std::string& name) {
    return std::find(plots.skipped.begin(), plots.skipped.end(), name) == plots.skipped.end();
}

/// The curves of every rendered sampler from its file NAME`suffix`, `columns` of it.
std::vector<std::string> sampler_curves(const scene_plots& plots, std::string_view suffix, std::string_view columns,
                                        std::string_view options = "") {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < plots.samplers.size(); ++i) {
        const std::string& name = plots.samplers[i];
        if (rendered(plots, name))
            out.push_back("'" + name + std::string{suffix} + "' " + std::string{options} + "using " +
                          std::string{columns} + " with linespoints lw 1.5 pt 7 ps 0.6 " + line_style(i, name) +
                          " title '" + name + "'");
    }
    return out;
}

/// A plot command of `curves`, then `more`.
std::string plot_command(std::vector<std::string> curves, const std::vector<std::string>& more = {}) {
    curves.insert(curves.end(), more.begin(), more.end());
    std::string out = "plot ";
    for (std::size_t i = 0; i < curves.size(); ++i) out += (i ? ", " : "") + curves[i];
    return out + '\n';
}

/// One multiplot panel per rendered sampler, from its matrix file NAME`suffix`.
void panels(std::ostringstream& g, const scene_plots& plots, std::string_view suffix) {
    for (const auto& name : plots.samplers)
        if (rendered(plots, name))
            g << "set title '" << name << "'\nplot '" << name << suffix << "' matrix with image\n";
}

} // namespace

std::string number(double v, int digits) {
    std::ostringstream out;
    out << std::setprecision(digits) << v;
    return out.str();
}

std::string line_style(std::size_t index, std::string_view sampler) {
    return std::string{"dt "} + (eval::is_nile_config(sampler) ? "1" : "2") + " lc rgb '" +
           std::string{palette[index % palette.size()]} + "'";
}

void radial_spectrum::add(const radial_spectrum& other, double weight) {
    power.resize(other.power.size(), 0.0);
    for (std::size_t r = 0; r < power.size(); ++r) power[r] += weight * other.power[r];
    mean_nonzero += weight * other.mean_nonzero;
}

radial_spectrum radial_power_spectrum(const std::vector<double>& error, std::uint32_t n) {
    std::vector<std::complex<double>> twiddle(n);
    for (std::uint32_t k = 0; k < n; ++k) twiddle[k] = std::polar(1.0, -2 * std::numbers::pi * k / n);
    const auto at = [n](std::uint32_t row, std::uint32_t column) { return static_cast<std::size_t>(row) * n + column; };
    // Along each row, then along each column of the result: the 2D DFT in 2N³ steps, not N⁴.
    std::vector<std::complex<double>> rows(static_cast<std::size_t>(n) * n), both(rows.size());
    for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t u = 0; u < n; ++u) {
            std::complex<double> sum = 0;
            for (std::uint32_t x = 0; x < n; ++x) sum += error[at(y, x)] * twiddle[(u * x) % n];
            rows[at(y, u)] = sum;
        }
    for (std::uint32_t v = 0; v < n; ++v)
        for (std::uint32_t u = 0; u < n; ++u) {
            std::complex<double> sum = 0;
            for (std::uint32_t y = 0; y < n; ++y) sum += rows[at(y, u)] * twiddle[(v * y) % n];
            both[at(v, u)] = sum;
        }
    radial_spectrum out;
    out.power.assign(n / 2 + 1, 0.0);
    std::vector<int> count(out.power.size(), 0);
    const double pixels = static_cast<double>(n) * n;
    for (std::uint32_t v = 0; v < n; ++v)
        for (std::uint32_t u = 0; u < n; ++u) {
            // Frequency index u and n - u are the same frequency of opposite sign.
            const double fu = std::min(u, n - u), fv = std::min(v, n - v);
            const double p = std::norm(both[at(v, u)]) / pixels;
            if (u || v) out.mean_nonzero += p / (pixels - 1);
            const auto r = static_cast<std::size_t>(std::lround(std::hypot(fu, fv)));
            if (r < out.power.size()) {
                out.power[r] += p;
                ++count[r];
            }
        }
    for (std::size_t r = 0; r < out.power.size(); ++r) out.power[r] /= count[r];
    return out;
}

double low_band_ratio(const radial_spectrum& spectrum) {
    const std::size_t n = 2 * (spectrum.power.size() - 1);
    double low = 0;
    std::size_t bins = 0;
    for (std::size_t r = 1; r < n / 8; ++r, ++bins) low += spectrum.power[r];
    return bins && spectrum.mean_nonzero > 0 ? low / static_cast<double>(bins) / spectrum.mean_nonzero : 0;
}

std::string spectrum_text(const radial_spectrum& spectrum) {
    const double n = 2.0 * static_cast<double>(spectrum.power.size() - 1);
    std::ostringstream out;
    out << std::setprecision(7);
    for (std::size_t r = 0; r < spectrum.power.size(); ++r)
        out << static_cast<double>(r) / n << ' ' << spectrum.power[r] << '\n';
    return out.str();
}

std::string scene_script(const scene_plots& plots) {
    const std::string floor =
        number(plots.floor_rmse, 6) + " with lines dt 3 lw 2 lc rgb 'black' title 'noise floor (dotted)'";
    const std::string grey = " with lines lw 1 lc rgb '" + std::string{guide_grey} + "'";
    const std::string anchor = number(plots.guide_anchor, 6);
    std::ostringstream g;
    g << "cd ARG1\n"
      << "set terminal pngcairo size 900,600 noenhanced\nset logscale xy\nset format y '%g'\nset grid\nset key outside "
         "right\n"
      << "set output 'rmse_vs_spp.png'\nset title ARG2.': RMSE vs spp (reference noise floor dotted; grey guides "
         "1/sqrt(N), 1/N)'\n"
      << "set xlabel 'samples per pixel'\nset ylabel 'RMSE (reference variance subtracted)'\n"
      << "set xrange [1:" << plots.max_spp << "]\n"
      << plot_command(sampler_curves(plots, ".dat", "1:2"), {anchor + "/sqrt(x)" + grey + " dt 1 title '1/sqrt(N)'",
                                                             anchor + "/x" + grey + " dt 4 title '1/N'", floor})
      // CPU time, summed over the threads, follows an image's work; its wall time also follows
      // whatever else shares the cores.
      << "set output 'rmse_vs_time.png'\nset title ARG2.': RMSE vs CPU time (reference noise floor dotted)'\n"
      << "set xlabel 'CPU seconds per image (all threads; median of " << plots.seeds
      << " seeds)'\nset xrange [*:*]\nset autoscale xfix\n"
      << plot_command(sampler_curves(plots, ".dat", "4:2"), {floor});

    g << "reset\nset terminal pngcairo size 900,600 noenhanced\nset output 'spectra.png'\nset logscale y\nset "
         "grid\nset key outside right\n"
      // A double-quoted gnuplot string, where \n is a line break.
      << "set title ARG2.\": error spectrum, radially averaged (" << plots.spectrum_size << "x" << plots.spectrum_size
      << ", " << plots.image_spp << " spp, mean of " << plots.seeds << " seeds)";
    std::vector<std::string> white;
    if (plots.white_level > 0) {
        g << "\\ngrey: white noise at the error variance of " << plots.white_level_of;
        white.push_back(number(plots.white_level, 6) + grey + " title 'white noise (" + plots.white_level_of + ")'");
    }
    g << "\"\nset xlabel 'radial frequency (cycles per pixel)'\nset ylabel '|DFT|^2 / pixels'\nset xrange [0:0.5]\n"
      << plot_command(sampler_curves(plots, "-spectrum.dat", "1:2", "every ::1 "), white);

    const std::size_t count = plots.samplers.size();
    const int cols = 4;
    const std::size_t rows = (count + cols - 1) / cols;
    g << "reset\nunset key\nset size ratio -1\nunset xtics\nunset ytics\nset yrange [*:*] reverse\n"
      << "set terminal pngcairo size " << 240 * cols << "," << 240 * rows << " noenhanced\n"
      << "set output 'errors.png'\nset palette defined (-1 'blue', 0 'white', 1 'red')\n"
      << "set cbrange [-" << number(plots.error_scale, 6) << ":" << number(plots.error_scale, 6) << "]\n"
      << "set multiplot layout " << rows << "," << cols << " title \"error (estimate - reference) at "
      << plots.image_spp << " spp, seed 0\\ncolour range [-s, s] in every panel, s = " << number(plots.error_scale, 3)
      << ": the 99th percentile of |error| over all samplers\"\n";
    panels(g, plots, "-error.dat");
    const std::size_t image_rows = (count + 1 + cols - 1) / cols; // the reference, then every sampler
    g << "unset multiplot\nset terminal pngcairo size " << 240 * cols << "," << 240 * image_rows << " noenhanced\n"
      << "set output 'images.png'\nset palette grey\nset cbrange [0:" << number(plots.reference_max, 6) << "]\n"
      << "set multiplot layout " << image_rows << "," << cols << " title '" << plots.image_spp
      << " spp images next to the reference'\n"
      << "set title 'reference'\nplot 'reference.dat' matrix with image\n";
    panels(g, plots, "-image.dat");
    g << "unset multiplot\n";
    return g.str();
}

std::string discrepancy_script(const std::vector<std::string>& samplers, std::uint64_t spp) {
    std::ostringstream g;
    g << "cd ARG1\nset terminal pngcairo size 900,600 noenhanced\nset output 'discrepancy.png'\nset logscale y\nset "
         "grid\n"
      << "set key outside right\nset datafile separator ','\nset title 'generalised L2 discrepancy of per-pixel sets, "
      << spp << " spp'\nset xlabel 'dimensions (film, then 2D subspaces)'\nset ylabel 'GL2'\n";
    std::vector<std::string> curves;
    for (std::size_t i = 0; i < samplers.size(); ++i)
        curves.push_back("'discrepancy.csv' using ($3):(strcol(1) eq '" + samplers[i] +
                         "' ? $4 : 1/0) with linespoints lw 1.5 pt 7 ps 0.6 " + line_style(i, samplers[i]) +
                         " title '" + samplers[i] + "'");
    g << plot_command(std::move(curves));
    return g.str();
}

} // namespace nile::cli::eval_plots
