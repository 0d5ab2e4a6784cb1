// Scenes for the evaluation (docs/SCENES.md): a small line-based file format that lists geometry,
// materials and effects. Each effect requests named subspaces from the sampler; the simulator
// (eval/simulator.hpp) asks for exactly those and nothing else. Parse errors throw scene_error,
// whose message reads `FILE:LINE:COL: error: MESSAGE` at the offending token. A scene the
// evaluation's generated specs cannot hold (a light named like a keyword, too many subspaces) is
// such an error too, at the scene's own statement.
#pragma once

#include "nile/sequence/sz_matrices.hpp"
#include "nile/spec/ast.hpp"
#include "nile/spec/lexical.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace nile::eval {

struct vec3 {
    double x = 0, y = 0, z = 0;
    friend constexpr vec3 operator+(vec3 a, vec3 b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend constexpr vec3 operator-(vec3 a, vec3 b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend constexpr vec3 operator*(double s, vec3 a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
    friend constexpr vec3 operator-(vec3 a) noexcept { return {-a.x, -a.y, -a.z}; }
};
constexpr double dot(vec3 a, vec3 b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr vec3 cross(vec3 a, vec3 b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(vec3 a) noexcept {
    return std::sqrt(dot(a, a));
}
inline vec3 normalize(vec3 a) noexcept {
    return (1.0 / length(a)) * a;
}

/// `FILE:LINE:COL: error: MESSAGE`, positions 1-based, the column in bytes.
class scene_error : public std::runtime_error {
public:
    scene_error(const std::string& file, int line, int column, const std::string& message)
        : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message),
          file_{file},
          line_{line},
          column_{column} {}
    const std::string& file() const noexcept { return file_; }
    int line() const noexcept { return line_; }
    int column() const noexcept { return column_; }

private:
    std::string file_;
    int line_, column_;
};

enum class material_kind { diffuse, glossy, emit, checker, emit_checker };

struct material {
    std::string name;
    material_kind kind = material_kind::diffuse;
    double albedo = 0.5;  // diffuse, glossy; checker: the first colour
    double albedo2 = 0.5; // checker: the second colour
    double exponent = 1;  // glossy: the Phong exponent
    double radiance = 0;  // emit; emit_checker: the first radiance
    double radiance2 = 0; // emit_checker: the second radiance
    double size = 1;      // checker: the cell size in world units
};

enum class shape_kind { sphere, plane, quad, triangle };

struct shape {
    shape_kind kind = shape_kind::sphere;
    vec3 a, b, c;      // sphere: centre a; plane: point a, normal b; quad: corner a, edges b, c; triangle: a, b, c
    double radius = 0; // sphere
    vec3 velocity;     // sphere with motion: centre(t) = a + (t - 1/2) velocity
    int material = 0;
    int light = -1; // the light this shape is, or -1
};

/// The cross product of a quad's edges or a triangle's two sides from a: the flat shape's normal,
/// as long as the quad's area or twice the triangle's.
constexpr vec3 face_normal(const shape& s) noexcept {
    return s.kind == shape_kind::quad ? cross(s.b, s.c) : cross(s.b - s.a, s.c - s.a);
}

/// What the simulator expects a subspace's value to be; a sampler whose element gives another
/// domain maps a unit-square value onto it (eval/warp.hpp).
enum class domain { unit1, square, disc, triangle };

/// One named subspace the scene requests: a scalar (count 1, no index) or an array `name[k]`.
struct subspace {
    std::string name;
    domain kind = domain::square;
    int count = 1;
    bool array = false;
};

enum class film_filter { none, box, tent };

struct area_light {
    std::string name;
    int shape = 0; // index into scene::shapes (a quad or a triangle)
    double radiance = 1;
    int subspace = 0; // index into scene::subspaces
};

struct scene {
    std::string name;
    std::string text;                      // the file's text (for cache keys)
    std::uint32_t width = 32, height = 32; // the image of a default evaluation run, in pixels
    vec3 eye{0, 0, 0}, target{0, 0, -1};
    double fov_degrees = 40;
    double sky = 0;
    std::vector<material> materials;
    std::vector<shape> shapes;
    std::vector<area_light> lights;

    // Effects.
    film_filter film = film_filter::none;
    bool lens = false;
    double lens_radius = 0, focus_distance = 1;
    bool motion = false;
    int bounces = 0;

    // The subspaces the effects request, and where each effect's lives in `subspaces` (-1: absent).
    std::vector<subspace> subspaces;
    int lens_subspace = -1, time_subspace = -1, bounce_subspace = -1;

    /// The number of path vertices that scatter or gather light: 1 + bounces.
    int vertices() const noexcept { return 1 + bounces; }
    std::vector<std::string> effects() const {
        std::vector<std::string> out;
        if (film != film_filter::none) out.push_back(film == film_filter::box ? "film(box)" : "film(tent)");
        if (lens) out.push_back("lens");
        if (motion) out.push_back("motion");
        for (const auto& l : lights)
            out.push_back(std::string{"light:"} +
                          (shapes[static_cast<std::size_t>(l.shape)].kind == shape_kind::quad ? "quad" : "triangle"));
        if (bounces > 0) out.push_back("bounces " + std::to_string(bounces));
        return out;
    }
};

inline constexpr int max_bounces = 64;

/// The largest side of a scene's `image` (a `--full` run doubles it).
inline constexpr int max_image_side = 1024;

/// The largest magnitude of a scene's numbers. The simulator multiplies radiance by areas (squares
/// of lengths) and divides by squared distances: a bound far below the double range keeps those
/// products finite, where 1.7e308 or an edge of 1e200 gave inf and NaN pixels.
inline constexpr double max_magnitude = 1e9;

/// The longest scene name: it names the scene's output folder, a single file name.
inline constexpr std::size_t max_scene_name_length = 255;

/// What the evaluation's generated specs hold (eval/sources.hpp): one binding and one SZ dimension
/// per element (lens 1, time 1, each light one per path vertex, bounce one per bounce), laid out by
/// path vertex with gaps that keep the total below 3 dimensions per element (so within SZ's 256),
/// and element k of light NAME named `NAME_k` (k < 64: three characters more than the light's name).
inline constexpr int max_elements = static_cast<int>(spec::capacity::bindings);
inline constexpr std::size_t max_light_name_length = spec::capacity::name_length - 3;
static_assert(3 * max_elements <= sz_dimensions, "the vertex layout of a largest scene must fit SZ");

namespace detail {

/// `text` in single quotes for a message: bytes outside printable ASCII as \xHH, and cut after
/// 40 bytes, so a binary file or a long line gives a short one-line message.
inline std::string quoted(std::string_view text) {
    constexpr std::size_t shown = 40;
    constexpr char hex[] = "0123456789abcdef";
    std::string out = "'";
    for (const char c : text.substr(0, shown)) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
            out += c;
        } else {
            out += "\\x";
            out += hex[byte >> 4];
            out += hex[byte & 0xf];
        }
    }
    return out + (text.size() > shown ? "'..." : "'");
}

/// `name` with every byte that cannot be in an identifier replaced by '_' (and '_' before a leading
/// digit): a file stem as a scene name.
inline std::string identifier_from(std::string_view name) {
    std::string out;
    if (name.empty() || spec::is_digit(name.front())) out += '_';
    for (const char c : name) out += spec::is_ident_char(c) ? c : '_';
    return out;
}

struct token {
    std::string_view text;
    int column;
};

class line_parser {
public:
    line_parser(const std::string& file, int line, std::vector<token> tokens)
        : file_{file}, line_{line}, tokens_{std::move(tokens)} {}

    [[noreturn]] void fail(std::size_t i, const std::string& message) const {
        const int column =
            i < tokens_.size()
                ? tokens_[i].column
                : (tokens_.empty() ? 1 : tokens_.back().column + static_cast<int>(tokens_.back().text.size()));
        throw scene_error(file_, line_, column, message);
    }
    std::size_t size() const noexcept { return tokens_.size(); }
    int line() const noexcept { return line_; }
    int column(std::size_t i) const noexcept { return tokens_[i].column; }
    std::string_view at(std::size_t i) const {
        if (i >= tokens_.size()) fail(i, quoted(tokens_[0].text) + " needs more arguments");
        return tokens_[i].text;
    }
    double number(std::size_t i) const {
        const std::string_view t = at(i);
        double v = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc{} || end != t.data() + t.size() || !std::isfinite(v))
            fail(i, "expected a number, found " + quoted(t));
        if (std::abs(v) > max_magnitude)
            fail(i, quoted(t) + " is out of range: a scene's numbers are at most 1e9 in magnitude");
        return v;
    }
    double positive(std::size_t i) const {
        const double v = number(i);
        if (!(v > 0)) fail(i, "expected a positive number, found " + quoted(at(i)));
        return v;
    }
    double radiance(std::size_t i) const {
        const double v = number(i);
        if (v < 0) fail(i, "radiance must not be negative");
        return v;
    }
    double unit(std::size_t i) const {
        const double v = number(i);
        if (v < 0 || v > 1) fail(i, "expected a number in [0, 1], found " + quoted(at(i)));
        return v;
    }
    vec3 point(std::size_t i) const { return {number(i), number(i + 1), number(i + 2)}; }
    void end(std::size_t n) const {
        if (tokens_.size() > n) fail(n, "unexpected " + quoted(tokens_[n].text) + " after " + quoted(tokens_[0].text));
        if (tokens_.size() < n)
            fail(tokens_.size(), quoted(tokens_[0].text) + " needs " + std::to_string(n - 1) + " arguments");
    }

private:
    const std::string& file_;
    int line_;
    std::vector<token> tokens_;
};

/// The tokens of one line (comment removed): runs of bytes between spaces and tabs, with their
/// 1-based columns.
inline std::vector<token> tokens_of(std::string_view line) {
    std::vector<token> out;
    for (std::size_t i = 0; i < line.size();) {
        if (line[i] == ' ' || line[i] == '\t') {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        out.push_back({line.substr(i, j - i), static_cast<int>(i) + 1});
        i = j;
    }
    return out;
}

/// One parse of a scene file: the scene so far, a method per statement, and what the checks after
/// the last line need.
class scene_reader {
public:
    scene_reader(std::string_view text, const std::string& file, const std::string& default_name) : file_{file} {
        sc_.name = identifier_from(default_name);
        sc_.text = std::string{text};
    }

    void statement(const line_parser& p) {
        const std::string_view key = p.at(0);
        if (key == "scene")
            read_scene(p);
        else if (key == "image")
            read_image(p);
        else if (key == "camera")
            read_camera(p);
        else if (key == "sky") {
            p.end(2);
            sc_.sky = p.radiance(1);
        } else if (key == "material")
            read_material(p);
        else if (key == "sphere")
            read_sphere(p);
        else if (key == "plane")
            read_plane(p);
        else if (key == "quad" || key == "triangle") {
            p.end(11);
            shape s = flat_shape(p, key, 1, std::string{key});
            s.material = find_material(p, 10);
            sc_.shapes.push_back(s);
        } else if (key == "film")
            read_film(p);
        else if (key == "lens") {
            first_time(p, lens_line_);
            p.end(3);
            sc_.lens = true;
            sc_.lens_radius = p.positive(1);
            sc_.focus_distance = p.positive(2);
            requests_.push_back({p.line(), "'lens'", request_kind::single});
        } else if (key == "motion") {
            first_time(p, motion_line_);
            p.end(1);
            sc_.motion = true;
            requests_.push_back({p.line(), "'motion'", request_kind::single});
        } else if (key == "bounces")
            read_bounces(p);
        else if (key == "light")
            read_light(p);
        else
            p.fail(0, "unknown keyword " + quoted(key) +
                          " (scene, image, camera, sky, material, sphere, plane, quad, triangle, film, lens, motion, "
                          "light, bounces)");
    }

    /// The checks that need the whole file, then the subspaces in the order the samplers lay them out.
    scene finish() && {
        if (!have_camera_) throw scene_error(file_, 1, 1, "the scene has no 'camera' line");
        if (!sc_.motion && !velocities_.empty())
            throw scene_error(
                file_, velocities_.front().line, velocities_.front().column,
                "a moving sphere needs the 'motion' effect (nothing the scene does not ask for is simulated)");
        // Each element is one binding of the generated specs: the statement (in file order) whose
        // elements pass the limit is the error.
        int elements = 0;
        for (const subspace_request& r : requests_) {
            elements += r.kind == request_kind::single       ? 1
                        : r.kind == request_kind::per_vertex ? sc_.vertices()
                                                             : sc_.bounces;
            if (elements > max_elements)
                throw scene_error(file_, r.line, 1,
                                  r.what + " makes " + std::to_string(elements) + " elements, more than the " +
                                      std::to_string(max_elements) + " bindings of a generated spec");
        }
        if (sc_.lens) {
            sc_.lens_subspace = static_cast<int>(sc_.subspaces.size());
            sc_.subspaces.push_back({"lens", domain::disc, 1, false});
        }
        if (sc_.motion) {
            sc_.time_subspace = static_cast<int>(sc_.subspaces.size());
            sc_.subspaces.push_back({"time", domain::unit1, 1, false});
        }
        for (auto& l : sc_.lights) {
            l.subspace = static_cast<int>(sc_.subspaces.size());
            const bool tri = sc_.shapes[static_cast<std::size_t>(l.shape)].kind == shape_kind::triangle;
            sc_.subspaces.push_back({l.name, tri ? domain::triangle : domain::square, sc_.vertices(), sc_.bounces > 0});
        }
        if (sc_.bounces > 0) {
            sc_.bounce_subspace = static_cast<int>(sc_.subspaces.size());
            sc_.subspaces.push_back({"bounce", domain::square, sc_.bounces, true});
        }
        return std::move(sc_);
    }

private:
    // The statements that request subspaces, in file order, for the limits of the generated specs.
    enum class request_kind { single, per_vertex, per_bounce };
    struct subspace_request {
        int line;
        std::string what;
        request_kind kind;
    };
    struct pending_velocity {
        int line, column;
    };

    int find_material(const line_parser& p, std::size_t i) const {
        const std::string_view name = p.at(i);
        for (std::size_t k = 0; k < sc_.materials.size(); ++k)
            if (sc_.materials[k].name == name) return static_cast<int>(k);
        p.fail(i, "unknown material " + quoted(name) + " (define it with a 'material' line first)");
    }

    // A quad (corner, then two edges) or a triangle (three vertices) from the three points that
    // start at token `first`; `what` names it in the error when it is degenerate.
    static shape flat_shape(const line_parser& p, std::string_view kind, std::size_t first, const std::string& what) {
        shape s;
        s.kind = kind == "quad" ? shape_kind::quad : shape_kind::triangle;
        s.a = p.point(first);
        s.b = p.point(first + 3);
        s.c = p.point(first + 6);
        if (length(face_normal(s)) == 0) p.fail(first, "a degenerate " + what);
        return s;
    }

    // An effect given twice points back at its first line.
    static void first_time(const line_parser& p, int& first_line) {
        if (first_line)
            p.fail(0, "duplicate effect " + quoted(p.at(0)) + " (first on line " + std::to_string(first_line) + ")");
        first_line = p.line();
    }

    void read_scene(const line_parser& p) {
        if (have_scene_) p.fail(0, "duplicate 'scene' line");
        if (!spec::is_identifier(p.at(1))) p.fail(1, "a scene name is an identifier");
        if (p.at(1).size() > max_scene_name_length)
            p.fail(1, "a scene's name has at most " + std::to_string(max_scene_name_length) +
                          " characters (it names the scene's output folder)");
        p.end(2);
        sc_.name = std::string{p.at(1)};
        have_scene_ = true;
    }

    void read_image(const line_parser& p) {
        if (have_image_) p.fail(0, "duplicate 'image' line");
        p.end(3);
        for (std::size_t i : {1u, 2u}) {
            const double n = p.number(i);
            if (n < 1 || n > max_image_side || n != std::floor(n))
                p.fail(i, "an image side must be an integer in [1, " + std::to_string(max_image_side) + "]");
        }
        sc_.width = static_cast<std::uint32_t>(p.number(1));
        sc_.height = static_cast<std::uint32_t>(p.number(2));
        have_image_ = true;
    }

    void read_camera(const line_parser& p) {
        if (have_camera_) p.fail(0, "duplicate 'camera' line");
        p.end(8);
        sc_.eye = p.point(1);
        sc_.target = p.point(4);
        sc_.fov_degrees = p.positive(7);
        if (sc_.fov_degrees >= 180) p.fail(7, "the field of view must be below 180 degrees");
        if (length(sc_.target - sc_.eye) == 0) p.fail(4, "the camera looks at its own position");
        have_camera_ = true;
    }

    void read_material(const line_parser& p) {
        const std::string_view name = p.at(1);
        if (!spec::is_identifier(name)) p.fail(1, "a material name is an identifier");
        for (const auto& m : sc_.materials)
            if (m.name == name) p.fail(1, "duplicate material " + quoted(name));
        material m;
        m.name = std::string{name};
        const std::string_view kind = p.at(2);
        if (kind == "diffuse") {
            p.end(4);
            m.kind = material_kind::diffuse;
            m.albedo = p.unit(3);
        } else if (kind == "glossy") {
            p.end(5);
            m.kind = material_kind::glossy;
            m.albedo = p.unit(3);
            m.exponent = p.positive(4);
        } else if (kind == "emit") {
            p.end(4);
            m.kind = material_kind::emit;
            m.radiance = p.radiance(3);
        } else if (kind == "emitchecker") {
            p.end(6);
            m.kind = material_kind::emit_checker;
            m.radiance = p.radiance(3);
            m.radiance2 = p.radiance(4);
            m.size = p.positive(5);
        } else if (kind == "checker") {
            p.end(6);
            m.kind = material_kind::checker;
            m.albedo = p.unit(3);
            m.albedo2 = p.unit(4);
            m.size = p.positive(5);
        } else {
            p.fail(2, "unknown material kind " + quoted(kind) + " (diffuse, glossy, emit, checker, emitchecker)");
        }
        sc_.materials.push_back(m);
    }

    void read_sphere(const line_parser& p) {
        shape s;
        s.kind = shape_kind::sphere;
        s.a = p.point(1);
        s.radius = p.positive(4);
        s.material = find_material(p, 5);
        if (p.size() > 6) {
            if (p.at(6) != "velocity") p.fail(6, "unexpected " + quoted(p.at(6)) + " (did you mean 'velocity'?)");
            p.end(10);
            s.velocity = p.point(7);
            velocities_.push_back({p.line(), p.column(6)});
        }
        sc_.shapes.push_back(s);
    }

    void read_plane(const line_parser& p) {
        p.end(8);
        shape s;
        s.kind = shape_kind::plane;
        s.a = p.point(1);
        s.b = p.point(4);
        if (length(s.b) == 0) p.fail(4, "a plane's normal must not be zero");
        s.b = normalize(s.b);
        s.material = find_material(p, 7);
        sc_.shapes.push_back(s);
    }

    void read_film(const line_parser& p) {
        first_time(p, film_line_);
        p.end(2);
        if (p.at(1) == "box")
            sc_.film = film_filter::box;
        else if (p.at(1) == "tent")
            sc_.film = film_filter::tent;
        else
            p.fail(1, "unknown pixel filter " + quoted(p.at(1)) + " (box, tent)");
    }

    void read_bounces(const line_parser& p) {
        if (have_bounces_) p.fail(0, "duplicate effect 'bounces'");
        p.end(2);
        const double n = p.number(1);
        if (n < 1 || n > max_bounces || n != std::floor(n))
            p.fail(1, "bounces must be an integer in [1, " + std::to_string(max_bounces) + "]");
        sc_.bounces = static_cast<int>(n);
        have_bounces_ = true;
        requests_.push_back({p.line(), "'bounces'", request_kind::per_bounce});
    }

    void read_light(const line_parser& p) {
        const std::string_view name = p.at(1);
        if (!spec::is_identifier(name)) p.fail(1, "a light's subspace name is an identifier");
        if (spec::is_keyword(name))
            p.fail(1, "a light's name cannot be " + quoted(name) + ", a keyword of the spec language");
        if (name.size() > max_light_name_length)
            p.fail(1, "a light's name has at most " + std::to_string(max_light_name_length) + " characters");
        if (name == "film" || name == "lens" || name == "time" || name == "bounce")
            p.fail(1, quoted(name) + " is the subspace of another effect");
        for (const auto& l : sc_.lights)
            if (l.name == name) p.fail(1, "duplicate light " + quoted(name));
        const std::string_view kind = p.at(2);
        if (kind != "quad" && kind != "triangle") p.fail(2, "a light is a quad or a triangle, not " + quoted(kind));
        p.end(13);
        shape s = flat_shape(p, kind, 3, "light " + std::string{kind});
        area_light l;
        l.name = std::string{name};
        l.radiance = p.radiance(12);
        material m;
        m.name = "<light " + l.name + ">";
        m.kind = material_kind::emit;
        m.radiance = l.radiance;
        sc_.materials.push_back(m);
        s.material = static_cast<int>(sc_.materials.size() - 1);
        s.light = static_cast<int>(sc_.lights.size());
        l.shape = static_cast<int>(sc_.shapes.size());
        sc_.shapes.push_back(s);
        sc_.lights.push_back(l);
        requests_.push_back({p.line(), "light " + quoted(name), request_kind::per_vertex});
    }

    const std::string& file_;
    scene sc_;
    bool have_camera_ = false, have_scene_ = false, have_bounces_ = false, have_image_ = false;
    int film_line_ = 0, lens_line_ = 0, motion_line_ = 0;
    std::vector<pending_velocity> velocities_;
    std::vector<subspace_request> requests_;
};

} // namespace detail

/// Parses a scene file's text; `file` names it in messages and `default_name` (made an identifier)
/// is the scene's name unless a `scene NAME` line gives one. A UTF-8 byte order mark before the
/// first line is skipped, as in spec files, so positions are the ones an editor shows.
inline scene parse_scene(std::string_view text, const std::string& file, const std::string& default_name) {
    if (constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF"; text.starts_with(byte_order_mark))
        text.remove_prefix(byte_order_mark.size());
    detail::scene_reader reader{text, file, default_name};
    int line_number = 0;
    for (std::size_t pos = 0; pos <= text.size();) {
        std::size_t eol = text.find('\n', pos);
        if (eol == std::string_view::npos) eol = text.size();
        std::string_view line = text.substr(pos, eol - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++line_number;
        pos = eol + 1;
        if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        std::vector<detail::token> tokens = detail::tokens_of(line);
        if (!tokens.empty()) reader.statement(detail::line_parser{file, line_number, std::move(tokens)});
    }
    return std::move(reader).finish();
}

} // namespace nile::eval
