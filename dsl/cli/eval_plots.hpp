// nile eval's plots: the gnuplot scripts of a run, each sampler's line style in them, and the
// radially averaged error spectrum they draw. A script names only the data files beside it; its
// folder and its scene's name reach it as data (`gnuplot -c SCRIPT ARG1 ARG2`), never as gnuplot
// text, so any path and any scene name work.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace nile::cli::eval_plots {

/// `v` with `digits` significant digits, as the report and the scripts write numbers.
[[nodiscard]] std::string number(double v, int digits);

/// The colour and dash of the sampler at `index` in the run's sampler list, as gnuplot options:
/// one colour per sampler in every plot of a run, NILE configurations solid, baselines dashed.
[[nodiscard]] std::string line_style(std::size_t index, std::string_view sampler);

/// The power |DFT|² / pixels of an N × N error image averaged over rings of integer radius
/// (frequency index, rounded) 0 .. N/2. By Parseval the mean power over every frequency is the
/// image's mean squared error, so white noise has a flat curve at the error's variance.
struct radial_spectrum {
    std::vector<double> power; // power[r], r = 0 .. N/2: cycles per pixel r / N
    double mean_nonzero = 0;   // the mean power over every nonzero frequency: the error's variance

    /// Adds `weight` times `other` (of the same N): the mean over seeds is a sum with weight 1/seeds.
    void add(const radial_spectrum& other, double weight);
};

/// The radial spectrum of the N × N image `error` (rows of N values), N even; a separable DFT,
/// rows then columns, so O(N³).
[[nodiscard]] radial_spectrum radial_power_spectrum(const std::vector<double>& error, std::uint32_t n);

/// The mean power below a quarter of Nyquist (radius below N/8, DC left out) over the error's
/// variance: about 1 for white noise, below 1 for blue noise.
[[nodiscard]] double low_band_ratio(const radial_spectrum& spectrum);

/// A radial spectrum as gnuplot data: "cycles-per-pixel power" a line, DC first.
[[nodiscard]] std::string spectrum_text(const radial_spectrum& spectrum);

/// What the plots of one scene show. Its folder holds, for every rendered sampler NAME, NAME.dat
/// ("spp rmse rmse_stderr cpu_seconds_per_image" a line), NAME-error.dat, NAME-image.dat and
/// NAME-spectrum.dat, and reference.dat.
struct scene_plots {
    std::vector<std::string> samplers; // the run's samplers, in order: the position picks the colour
    std::vector<std::string> skipped;  // those that cannot render the scene: no data files
    std::uint64_t max_spp, image_spp;  // the largest spp; the spp of the images and spectra
    int seeds;
    std::uint32_t spectrum_size; // the N × N of the spectra's images
    double floor_rmse;           // the reference's noise floor
    double guide_anchor;         // where the 1/√N and 1/N guides start at spp 1
    double error_scale;          // the error images' colour range is [-error_scale, error_scale]
    double reference_max;        // the images' colour range is [0, reference_max]
    double white_level;          // the flat white-noise line of the spectra (0: none)
    std::string white_level_of;  // the sampler whose error variance white_level is
};

/// The script that draws rmse_vs_spp.png, rmse_vs_time.png, spectra.png, errors.png and images.png.
[[nodiscard]] std::string scene_script(const scene_plots& plots);

/// The script that draws discrepancy.png from discrepancy.csv ("sampler,spp,dimensions,gl2").
[[nodiscard]] std::string discrepancy_script(const std::vector<std::string>& samplers, std::uint64_t spp);

} // namespace nile::cli::eval_plots
