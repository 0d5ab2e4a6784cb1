// The evaluation's simulator: a small deterministic path tracer of analytic shapes (spheres,
// planes, quads, triangles) that renders a scene (eval/scene.hpp) with any sample source. A source
// answers film() and get(subspace, k) with values already in the subspace's domain (unit interval,
// square, disc, triangle barycentrics); the tracer asks only for the subspaces the scene's effects
// declare, and only when a path reaches them. Monochrome radiance, no Russian roulette: a path
// scatters exactly `bounces` times unless it escapes, hits an emitter or is absorbed.
#pragma once

#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <numbers>

namespace nile::eval {

struct point2 {
    double x = 0, y = 0;
};

/// What the simulator needs from a sampler, per (pixel, sample).
template <class S>
concept sample_source = requires(const S& s, int subspace, int k) {
    { s.film() } -> std::convertible_to<point2>;
    { s.get(subspace, k) } -> std::convertible_to<point2>;
};

// ---- warps from the unit square (used by sources whose element does not give the domain) ----

/// Shirley–Chiu concentric map of [0,1)² onto the unit disc (area-preserving).
inline point2 square_to_disc(point2 u) noexcept {
    const double a = 2 * u.x - 1, b = 2 * u.y - 1;
    if (a == 0 && b == 0) return {0, 0};
    constexpr double quarter = std::numbers::pi / 4;
    if (std::abs(a) > std::abs(b)) return {a * std::cos(quarter * (b / a)), a * std::sin(quarter * (b / a))};
    return {b * std::cos(2 * quarter - quarter * (a / b)), b * std::sin(2 * quarter - quarter * (a / b))};
}

/// Barycentrics (b0, b1) of A, B of a uniform point on a triangle (the square-root warp).
inline point2 square_to_triangle(point2 u) noexcept {
    const double su = std::sqrt(u.x);
    return {1 - su, u.y * su};
}

/// The tent filter of radius one pixel, importance-sampled: [0,1) → [-1, 1).
inline double tent(double u) noexcept {
    return u < 0.5 ? std::sqrt(2 * u) - 1 : 1 - std::sqrt(2 - 2 * u);
}

struct ray {
    vec3 origin, direction;
};

struct hit {
    double t = std::numeric_limits<double>::infinity();
    int shape = -1;
    vec3 point, normal; // the normal faces the incoming ray
    vec3 geometric;     // the shape's own normal (emitters emit on its side)
};

/// The camera of a scene rendered at W × H.
struct camera {
    vec3 eye, forward, right, up;
    double scale_x = 1, scale_y = 1;
    std::uint32_t width = 1, height = 1;

    camera() = default;
    camera(const scene& sc, std::uint32_t w, std::uint32_t h) : eye{sc.eye}, width{w}, height{h} {
        forward = normalize(sc.target - sc.eye);
        vec3 world_up{0, 1, 0};
        if (std::abs(dot(world_up, forward)) > 0.999) world_up = {0, 0, 1};
        right = normalize(cross(forward, world_up));
        up = cross(right, forward);
        scale_y = std::tan(sc.fov_degrees * std::numbers::pi / 360);
        scale_x = scale_y * static_cast<double>(w) / static_cast<double>(h);
    }

    /// The primary ray through film position (fx, fy) in pixels (y down), through lens point
    /// (lx, ly) of the unit disc.
    ray primary(double fx, double fy, const scene& sc, point2 lens) const noexcept {
        const double sx = (2 * fx / width - 1) * scale_x, sy = (1 - 2 * fy / height) * scale_y;
        const vec3 d = normalize(forward + sx * right + sy * up);
        if (!sc.lens) return {eye, d};
        const vec3 focus = eye + (sc.focus_distance / dot(d, forward)) * d;
        const vec3 origin = eye + sc.lens_radius * (lens.x * right + lens.y * up);
        return {origin, normalize(focus - origin)};
    }
};

inline vec3 sphere_centre(const shape& s, double time) noexcept {
    return s.a + (time - 0.5) * s.velocity;
}

/// Intersects one shape; updates `h` when closer than h.t and farther than t_min.
inline bool intersect(const shape& s, int index, const ray& r, double time, double t_min, hit& h) noexcept {
    double t = 0;
    vec3 n;
    switch (s.kind) {
    case shape_kind::sphere: {
        const vec3 oc = r.origin - sphere_centre(s, time);
        const double b = dot(oc, r.direction), c = dot(oc, oc) - s.radius * s.radius;
        const double disc = b * b - c;
        if (disc < 0) return false;
        const double sq = std::sqrt(disc);
        t = -b - sq;
        if (t <= t_min) t = -b + sq;
        if (t <= t_min || t >= h.t) return false;
        n = (1.0 / s.radius) * (r.origin + t * r.direction - sphere_centre(s, time));
        break;
    }
    case shape_kind::plane: {
        const double denom = dot(s.b, r.direction);
        if (denom == 0) return false;
        t = dot(s.b, s.a - r.origin) / denom;
        if (t <= t_min || t >= h.t) return false;
        n = s.b;
        break;
    }
    case shape_kind::quad:
    case shape_kind::triangle: {
        const vec3 e1 = s.kind == shape_kind::quad ? s.b : s.b - s.a;
        const vec3 e2 = s.kind == shape_kind::quad ? s.c : s.c - s.a;
        const vec3 p = cross(r.direction, e2);
        const double det = dot(e1, p);
        if (det == 0) return false;
        const double inv = 1 / det;
        const vec3 q = r.origin - s.a;
        const double u = dot(q, p) * inv;
        if (u < 0 || u > 1) return false;
        const vec3 qe = cross(q, e1);
        const double v = dot(r.direction, qe) * inv;
        if (v < 0 || (s.kind == shape_kind::quad ? v > 1 : u + v > 1)) return false;
        t = dot(e2, qe) * inv;
        if (t <= t_min || t >= h.t) return false;
        n = normalize(cross(e1, e2));
        break;
    }
    }
    h.t = t;
    h.shape = index;
    h.point = r.origin + t * r.direction;
    h.geometric = n;
    h.normal = dot(n, r.direction) > 0 ? -n : n;
    return true;
}

inline hit closest(const scene& sc, const ray& r, double time, double t_min = 1e-9) noexcept {
    hit h;
    for (std::size_t i = 0; i < sc.shapes.size(); ++i) intersect(sc.shapes[i], static_cast<int>(i), r, time, t_min, h);
    return h;
}

/// An orthonormal basis around unit vector n (Duff et al.).
inline void basis(vec3 n, vec3& t, vec3& b) noexcept {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1 / (sign + n.z), c = n.x * n.y * a;
    t = {1 + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
}

/// Whether p lies in an odd cell of the checkerboard: the sum of its cell indices is odd. The
/// parities are taken in floating point, since a tiny cell size numbers cells past every integer
/// type (a cast would be undefined); past 2^53 every double is even, and an infinite index counts
/// as even too.
inline bool checker_odd(const material& m, vec3 p) noexcept {
    const auto odd = [&](double v) {
        const double cell = std::floor(v / m.size);
        return std::isfinite(cell) && std::fmod(cell, 2.0) != 0;
    };
    return odd(p.x) != (odd(p.y) != odd(p.z));
}
inline double albedo_at(const material& m, vec3 p) noexcept {
    if (m.kind != material_kind::checker) return m.albedo;
    return checker_odd(m, p) ? m.albedo2 : m.albedo;
}
inline bool emits(const material& m) noexcept {
    return m.kind == material_kind::emit || m.kind == material_kind::emit_checker;
}
inline double emitted(const material& m, vec3 p) noexcept {
    if (m.kind == material_kind::emit_checker) return checker_odd(m, p) ? m.radiance2 : m.radiance;
    return m.radiance;
}

/// The reflectance f(wo, wi) of a non-emitting material (Lambert, or normalised Phong).
inline double brdf(const material& m, vec3 p, vec3 n, vec3 wo, vec3 wi) noexcept {
    if (m.kind != material_kind::glossy) return albedo_at(m, p) / std::numbers::pi;
    const vec3 mirror = 2 * dot(wo, n) * n - wo;
    const double c = dot(mirror, wi);
    if (c <= 0) return 0;
    return m.albedo * (m.exponent + 2) / (2 * std::numbers::pi) * std::pow(c, m.exponent);
}

/// A point on light l from a value in its subspace's domain, with the light's normal and area.
inline vec3 light_point(const shape& s, point2 u) noexcept {
    if (s.kind == shape_kind::quad) return s.a + u.x * s.b + u.y * s.c;
    return u.x * s.a + u.y * s.b + (1 - u.x - u.y) * s.c;
}
inline double light_area(const shape& s) noexcept {
    return (s.kind == shape_kind::quad ? 1.0 : 0.5) * length(face_normal(s));
}
inline vec3 light_normal(const shape& s) noexcept {
    return normalize(face_normal(s));
}

/// Whether nothing blocks the segment from p to q except shape `except`.
inline bool visible(const scene& sc, vec3 p, vec3 q, double time, int except) noexcept {
    const vec3 d = q - p;
    const double dist = length(d);
    hit h;
    h.t = dist * (1 - 1e-7);
    const ray r{p, (1 / dist) * d};
    for (std::size_t i = 0; i < sc.shapes.size(); ++i) {
        if (static_cast<int>(i) == except) continue;
        if (intersect(sc.shapes[i], static_cast<int>(i), r, time, 1e-7, h)) return false;
    }
    return true;
}

/// The radiance estimate of one sample of pixel (px, py): a pure function of the source's values.
template <sample_source S>
double radiance(const scene& sc, const camera& cam, std::uint32_t px, std::uint32_t py, const S& src) {
    double fx = px + 0.5, fy = py + 0.5;
    if (sc.film != film_filter::none) {
        const point2 f = src.film();
        if (sc.film == film_filter::box) {
            fx = px + f.x;
            fy = py + f.y;
        } else {
            fx += tent(f.x);
            fy += tent(f.y);
        }
    }
    const point2 lens = sc.lens ? src.get(sc.lens_subspace, 0) : point2{};
    const double time = sc.motion ? src.get(sc.time_subspace, 0).x : 0.5;
    ray r = cam.primary(fx, fy, sc, lens);

    double result = 0, throughput = 1;
    for (int k = 0; k < sc.vertices(); ++k) {
        const hit h = closest(sc, r, time);
        if (h.shape < 0) {
            result += throughput * sc.sky;
            break;
        }
        const shape& s = sc.shapes[static_cast<std::size_t>(h.shape)];
        const material& m = sc.materials[static_cast<std::size_t>(s.material)];
        const vec3 wo = -r.direction;
        if (emits(m)) {
            // Lights reached after a scattering are counted by next-event estimation instead; a
            // light emits on its normal's side only, other emitters on both.
            if ((k == 0 || s.light < 0) && (s.light < 0 || dot(h.geometric, wo) > 0))
                result += throughput * emitted(m, h.point);
            break;
        }
        const vec3 x = h.point + 1e-6 * h.normal;
        for (const area_light& l : sc.lights) {
            const shape& ls = sc.shapes[static_cast<std::size_t>(l.shape)];
            const point2 u = src.get(l.subspace, k);
            const vec3 q = light_point(ls, u);
            const vec3 d = q - x;
            const double dist2 = dot(d, d);
            const vec3 wi = (1 / std::sqrt(dist2)) * d;
            const double cos_x = dot(h.normal, wi), cos_l = -dot(light_normal(ls), wi);
            if (cos_x <= 0 || cos_l <= 0) continue;
            if (!visible(sc, x, q, time, l.shape)) continue;
            result +=
                throughput * brdf(m, h.point, h.normal, wo, wi) * l.radiance * cos_x * cos_l / dist2 * light_area(ls);
        }
        if (k == sc.bounces) break;

        const point2 u = src.get(sc.bounce_subspace, k);
        vec3 t, b;
        vec3 wi;
        if (m.kind == material_kind::glossy) {
            const vec3 mirror = 2 * dot(wo, h.normal) * h.normal - wo;
            basis(mirror, t, b);
            const double cos_a = std::pow(u.x, 1 / (m.exponent + 1)),
                         sin_a = std::sqrt(std::max(0.0, 1 - cos_a * cos_a));
            const double phi = 2 * std::numbers::pi * u.y;
            wi = sin_a * std::cos(phi) * t + sin_a * std::sin(phi) * b + cos_a * mirror;
            const double cos_i = dot(wi, h.normal);
            if (cos_i <= 0) break; // below the surface: absorbed
            throughput *= m.albedo * (m.exponent + 2) / (m.exponent + 1) * cos_i;
        } else {
            basis(h.normal, t, b);
            const point2 d = square_to_disc(u);
            const double z = std::sqrt(std::max(0.0, 1 - d.x * d.x - d.y * d.y));
            wi = d.x * t + d.y * b + z * h.normal;
            throughput *= albedo_at(m, h.point);
        }
        r = {x, normalize(wi)};
    }
    return result;
}

} // namespace nile::eval
