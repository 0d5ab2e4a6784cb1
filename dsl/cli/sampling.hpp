// What every front end that draws samples checks the same way (nile sample, nile plot, the Python
// module): the pixel region, the spp, and a spec's sampler with its settings or their overrides.
// Bad values throw std::invalid_argument, which the tool reports as a bad command line (exit 2)
// and Python as ValueError; messages name the value as the caller spells it (`--spp`, `spp`).
// Free of CLI11, so the Python module includes it too.
#pragma once

#include "cli_text.hpp"

#include "nile/baseline/by_name.hpp"
#include "nile/load.hpp"
#include "nile/sampler/sampler_core.hpp"
#include "nile/spec/errors.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace nile::cli {

/// How a caller spells the values in messages: the tool's options, or Python's arguments.
struct value_names {
    std::string_view spp = "--spp", dims = "--dims", region = "--region X0,Y0,X1,Y1";
};

/// Pixels x0 <= x < x1, y0 <= y < y1.
struct region {
    std::uint32_t x0, y0, x1, y1;

    [[nodiscard]] std::uint64_t pixels() const noexcept { return std::uint64_t{x1 - x0} * (y1 - y0); }
};

/// `r` when it is a non-empty part of `img`; else invalid_argument, saying the rule.
inline region checked_region(const region& r, const image& img, const value_names& names = {}) {
    if (r.x0 >= r.x1 || r.y0 >= r.y1 || r.x1 > img.width || r.y1 > img.height)
        throw std::invalid_argument(std::string{names.region} + " needs X0 < X1 <= width and Y0 < Y1 <= height (" +
                                    std::to_string(img.width) + " x " + std::to_string(img.height) + ")");
    return r;
}

/// The whole image without --region; else its four comma-separated decimal bounds, each field
/// one integer (an empty field, a sign, a 0x or a fifth field is an error, not skipped or read
/// another way).
inline region parse_region(const std::optional<std::string>& text, const image& img) {
    if (!text) return {0, 0, img.width, img.height};
    std::array<std::uint32_t, 4> r{};
    std::size_t begin = 0;
    for (std::size_t k = 0; k < r.size(); ++k) {
        const std::size_t end = k + 1 < r.size() ? text->find(',', begin) : text->size();
        const std::optional<std::uint64_t> bound =
            end == std::string::npos ? std::nullopt
                                     : decimal_integer(std::string_view{*text}.substr(begin, end - begin));
        if (!bound || *bound > std::numeric_limits<std::uint32_t>::max())
            throw std::invalid_argument("--region '" + *text + "' must be four decimal integers X0,Y0,X1,Y1");
        r[k] = static_cast<std::uint32_t>(*bound);
        begin = end + 1;
    }
    return checked_region({r[0], r[1], r[2], r[3]}, img);
}

inline std::uint64_t checked_spp(std::uint64_t spp, const value_names& names = {}) {
    if (!is_design_spp(spp))
        throw std::invalid_argument(std::string{names.spp} + " " + std::to_string(spp) +
                                    " must be a power of two in [1, 2^20]");
    return spp;
}

/// spp · passes, the samples of each pixel; invalid_argument when the product overflows.
inline std::uint64_t checked_samples(std::uint64_t spp, std::uint64_t passes) {
    if (passes > std::numeric_limits<std::uint64_t>::max() / spp)
        throw std::invalid_argument("--passes " + std::to_string(passes) + " is too large");
    return spp * passes;
}

/// The sampler of a loaded spec file for `img`, with the spec's spp and seed unless given. A spp
/// other than the spec's must fit the spec's bit budget: an error at the spec's position.
inline dynamic_sampler spec_sampler(const dynamic_spec& spec, const std::string& file, const image& img,
                                    std::optional<std::uint64_t> spp, std::optional<std::uint64_t> seed,
                                    const value_names& names = {}) {
    const sampler_settings defaults = spec.plan().settings;
    const std::uint64_t n = spp.value_or(defaults.spp);
    if (const spec::error e = spp_override_error(spec.plan(), n))
        throw std::invalid_argument(std::string{names.spp} + " " + std::to_string(n) + " does not fit " + file + ":" +
                                    std::to_string(e.at.line) + ":" + std::to_string(e.at.column) + ": " +
                                    std::string{e.message()});
    return dynamic_sampler{spec, img, seed.value_or(defaults.seed), samples_per_pixel{n}};
}

/// The baseline `name` for `img`, `spp` and `seed`; invalid_argument when it has fewer than `dims`
/// dimensions or spp is no power of two.
inline any_baseline checked_baseline(const std::string& name, const image& img, std::uint64_t spp, std::uint64_t seed,
                                     std::uint64_t dims, const value_names& names = {}) {
    any_baseline sampler = make_baseline(name, img, checked_spp(spp, names), seed);
    const int available = std::visit([](const auto& b) { return b.max_dimensions(); }, sampler);
    if (dims > static_cast<std::uint64_t>(available))
        throw std::invalid_argument(std::string{names.dims} + " " + std::to_string(dims) + ": baseline " + name +
                                    " has " + std::to_string(available) + " dimensions");
    return sampler;
}

/// Subspace labels for a message, an array's run of elements as one: `a, bounce[0..15], film`.
inline std::string subspace_choices(const std::vector<std::string>& labels) {
    std::string out;
    for (std::size_t k = 0; k < labels.size();) {
        const std::string& label = labels[k];
        const std::size_t bracket = label.find('[');
        std::size_t end = k + 1;
        if (bracket != std::string::npos)
            while (end < labels.size() && labels[end].starts_with(label.substr(0, bracket + 1))) ++end;
        if (!out.empty()) out += ", ";
        out += end - k > 1 ? label.substr(0, bracket) + "[0.." + std::to_string(end - k - 1) + "]" : label;
        k = end;
    }
    return out;
}

} // namespace nile::cli
