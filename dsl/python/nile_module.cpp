// The Python module `nile` (docs/PYTHON.md): spec files and text loaded into dynamic samplers,
// baselines, and the spec check, with samples as float32 numpy arrays of shape (H, W, spp, dims),
// bit for bit the floats of the C++ API and of `nile sample`. Its checks are the tool's
// (dsl/cli/sampling.hpp); a bad spec raises nile.SpecError and a bad argument ValueError.
#include "sampling.hpp"

#include "nile/baseline/by_name.hpp"
#include "nile/core/fixed_point.hpp"
#include "nile/load.hpp"
#include "nile/runtime/spec_file.hpp"
#include "nile/runtime/spec_lint.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace py = pybind11;

namespace nile::python {

namespace {

using pixel_bounds = std::array<std::uint32_t, 4>; // x0, y0, x1, y1, as --region

/// The arguments as messages name them.
constexpr cli::value_names names{"spp", "dims", "region (X0, Y0, X1, Y1)"};

/// An image of any Python integers: the library checks the range and says which side is wrong.
image image_of(std::uint64_t width, std::uint64_t height) {
    return image{width, height};
}

cli::region region_of(const std::optional<pixel_bounds>& bounds, const image& img) {
    if (!bounds) return {0, 0, img.width, img.height};
    return cli::checked_region({(*bounds)[0], (*bounds)[1], (*bounds)[2], (*bounds)[3]}, img, names);
}

/// The float32 array (rows, columns, spp, dims) of the region: `fill(pixel_of(x, y), s, out)`
/// writes each sample's `dims` floats, `pixel_of` runs once per pixel (a sampler's pixel handle
/// holds what its samples share). Run without the GIL: the samplers are pure functions.
template <class PixelOf, class Fill>
py::array_t<float> sample_array(const cli::region& r, std::uint64_t spp, std::size_t dims, PixelOf&& pixel_of,
                                Fill&& fill) {
    const std::size_t rows = r.y1 - r.y0, columns = r.x1 - r.x0;
    py::array_t<float> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns),
                                                    static_cast<py::ssize_t>(spp), static_cast<py::ssize_t>(dims)});
    float* at = out.mutable_data();
    {
        const py::gil_scoped_release unlocked;
        for (std::uint32_t y = r.y0; y < r.y1; ++y)
            for (std::uint32_t x = r.x0; x < r.x1; ++x) {
                const auto pixel = pixel_of(x, y);
                for (std::uint64_t s = 0; s < spp; ++s, at += dims) fill(pixel, s, at);
            }
    }
    return out;
}

/// The floats of a subspace value, in order.
void copy_value(const any_value& value, float* out) {
    std::visit([out](const auto& v) { std::copy_n(&v.x, sizeof v / sizeof(float), out); }, value);
}

/// A loaded spec and the name its messages use.
class spec_sampler {
public:
    spec_sampler(dynamic_spec spec, std::string file) : spec_{std::move(spec)}, file_{std::move(file)} {}

    std::string name() const { return std::string{spec_.plan().sampler.view()}; }
    std::uint64_t spp() const { return spec_.plan().settings.spp; }
    std::uint64_t seed() const { return spec_.plan().settings.seed; }

    /// The subspaces' labels, in binding order, arrays element by element; "film" is not one.
    std::vector<std::string> subspaces() const {
        std::vector<std::string> labels;
        for (const subspace_entry& entry : list_subspaces(spec_.plan())) labels.push_back(entry.label);
        return labels;
    }

    py::array_t<float> samples(const std::string& name, std::uint64_t width, std::uint64_t height,
                               std::optional<std::uint64_t> spp, std::optional<std::uint64_t> seed,
                               const std::optional<pixel_bounds>& bounds) const {
        const image img = image_of(width, height);
        const cli::region r = region_of(bounds, img);
        if (spp) (void)cli::checked_spp(*spp, names);
        const dynamic_sampler sampler = cli::spec_sampler(spec_, file_, img, spp, seed, names);
        const auto pixel_of = [&](std::uint32_t x, std::uint32_t y) { return sampler.pixel(x, y); };
        using pixel_handle = dynamic_sampler::pixel_handle;
        if (name == "film")
            return sample_array(r, sampler.spp(), 2, pixel_of,
                                [](const pixel_handle& pixel, std::uint64_t s, float* out) {
                                    const value2 film = pixel.sample(s).film();
                                    out[0] = film.x;
                                    out[1] = film.y;
                                });
        const auto entries = list_subspaces(spec_.plan());
        const auto entry =
            std::find_if(entries.begin(), entries.end(), [&](const subspace_entry& e) { return e.label == name; });
        if (entry == entries.end()) {
            std::vector<std::string> labels = subspaces();
            labels.emplace_back("film");
            throw std::invalid_argument("no subspace '" + name + "' (choices: " + cli::subspace_choices(labels) + ")");
        }
        const std::size_t dims = sampler.pixel(r.x0, r.y0).sample(0).get(*entry).index() + 1;
        return sample_array(r, sampler.spp(), dims, pixel_of,
                            [&](const pixel_handle& pixel, std::uint64_t s, float* out) {
                                copy_value(pixel.sample(s).get(*entry), out);
                            });
    }

private:
    dynamic_spec spec_;
    std::string file_;
};

py::array_t<float> baseline_samples(const std::string& name, unsigned dims, std::uint64_t width, std::uint64_t height,
                                    std::uint64_t spp, std::uint64_t seed, const std::optional<pixel_bounds>& bounds) {
    const image img = image_of(width, height);
    const any_baseline sampler = cli::checked_baseline(name, img, spp, seed, dims, names);
    return std::visit(
        [&](const auto& b) {
            const auto pixel_of = [](std::uint32_t x, std::uint32_t y) { return std::array<std::uint32_t, 2>{x, y}; };
            return sample_array(region_of(bounds, img), spp, dims, pixel_of,
                                [&](const std::array<std::uint32_t, 2>& p, std::uint64_t s, float* out) {
                                    for (unsigned d = 0; d < dims; ++d)
                                        out[d] = to_unit_float(b.value(p[0], p[1], s, static_cast<int>(d)));
                                });
        },
        sampler);
}

/// One finding of nile.check.
struct diagnostic {
    std::uint32_t line, column;
    std::string severity; // "error" or "warning"
    std::string kind;     // the error's code name, or "poor_pair" for the lint's warning
    std::string message;
};

/// The spec's error, or the lint's warnings (`nile check --lint`); empty for a good spec.
std::vector<diagnostic> check(const std::string& text, const std::string& file) {
    try {
        const spec::spec_ast ast = runtime::parse_spec_or_throw(text, file);
        std::vector<diagnostic> out;
        for (const runtime::lint_warning& w : runtime::lint_spec(ast))
            out.push_back({w.at.line, w.at.column, "warning", "poor_pair", w.message});
        return out;
    } catch (const spec_error& e) {
        return {{e.line(), e.column(), "error", std::string{spec::code_name(e.code())}, e.message()}};
    }
}

} // namespace

} // namespace nile::python

PYBIND11_MODULE(nile, m) {
    using namespace nile::python;
    m.doc() = "NILE samplers: spec files and baselines, their samples as numpy arrays (docs/PYTHON.md)";

    // SpecError is a ValueError: a bad spec is a bad value handed to load. Its str() is the
    // tool's diagnostic, FILE:LINE:COL: error: MESSAGE with the line and a caret.
    static py::exception<nile::spec_error> spec_error_type(m, "SpecError", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const nile::spec_error& e) {
            // An instance, made by calling the type (py::exception's own call only sets a message).
            py::object error = static_cast<const py::object&>(spec_error_type)(e.what());
            error.attr("file") = e.file();
            error.attr("line") = e.line();
            error.attr("column") = e.column();
            error.attr("kind") = std::string{nile::spec::code_name(e.code())};
            PyErr_SetObject(spec_error_type.ptr(), error.ptr());
        } catch (const std::logic_error& e) {
            // invalid_argument and out_of_range alike: a value the caller passed.
            PyErr_SetString(PyExc_ValueError, std::string{nile::cli::without_tool_prefix(e.what())}.c_str());
        }
    });

    py::class_<spec_sampler>(m, "Sampler", "A spec's sampler; samples() draws any image size, spp and seed")
        .def_property_readonly("name", &spec_sampler::name, "the spec's sampler name")
        .def_property_readonly("spp", &spec_sampler::spp, "the spec's samples per pixel")
        .def_property_readonly("seed", &spec_sampler::seed, "the spec's seed")
        .def_property_readonly("subspaces", &spec_sampler::subspaces, "the subspaces' names, arrays element by element")
        .def("samples", &spec_sampler::samples, py::arg("name"), py::arg("width"), py::arg("height"),
             py::arg("spp") = py::none(), py::arg("seed") = py::none(), py::arg("region") = py::none(),
             "float32 array (H, W, spp, dims) of subspace `name` ('film' for the film positions); region "
             "(x0, y0, x1, y1) limits it to those pixels, H = y1 - y0, W = x1 - x0");

    m.def(
        "load",
        [](const std::string& path) {
            return spec_sampler{nile::load(path), path};
        },
        py::arg("path"), "the sampler of a spec file; raises SpecError");
    m.def(
        "load_text",
        [](const std::string& text, const std::string& file) {
            return spec_sampler{nile::load_text(text, file), file};
        },
        py::arg("text"), py::arg("file") = "<spec>", "the sampler of spec text; `file` names it in messages");
    m.def("baseline", &baseline_samples, py::arg("name"), py::arg("dims"), py::arg("width"), py::arg("height"),
          py::arg("spp"), py::arg("seed") = 0, py::arg("region") = py::none(),
          "float32 array (H, W, spp, dims) of a baseline's dimensions d0..d<dims-1>");

    py::class_<diagnostic>(m, "Diagnostic", "one finding of check()")
        .def_readonly("line", &diagnostic::line)
        .def_readonly("column", &diagnostic::column)
        .def_readonly("severity", &diagnostic::severity)
        .def_readonly("kind", &diagnostic::kind)
        .def_readonly("message", &diagnostic::message)
        .def("__repr__", [](const diagnostic& d) {
            return std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.severity + ": " + d.message;
        });
    m.def("check", &check, py::arg("text"), py::arg("file") = "<spec>",
          "the spec's error, or the warnings of `nile check --lint`; [] for a good spec");
}
