// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/camera/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace ae::camera {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d scale(const Vec3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double length(const Vec3d& a) { return std::sqrt(dot(a, a)); }
Vec3d normalised(const Vec3d& a) {
  const double l = length(a);
  return l > 0 ? scale(a, 1.0 / l) : a;
}

/// Rodrigues rotation of v about the unit axis k by angle (radians, right-handed).
Vec3d rotate(const Vec3d& v, const Vec3d& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return add(add(scale(v, c), scale(cross(k, v), s)), scale(k, dot(k, v) * (1 - c)));
}

struct Basis {
  Vec3d forward, up;
};

Basis named_basis(NamedView view) {
  switch (view) {
    case NamedView::anterior: return {{0, -1, 0}, {0, 0, 1}};
    case NamedView::posterior: return {{0, 1, 0}, {0, 0, 1}};
    case NamedView::left: return {{1, 0, 0}, {0, 0, 1}};
    case NamedView::right: return {{-1, 0, 0}, {0, 0, 1}};
    case NamedView::superior: return {{0, 0, -1}, {0, 1, 0}};
    case NamedView::inferior: return {{0, 0, 1}, {0, 1, 0}};
  }
  return {{0, -1, 0}, {0, 0, 1}};
}

bool finite(const Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

/// The base basis of a spec (named or explicit), orthonormalised, then rotated.
Result<Basis> view_basis(const ViewSpec& spec) {
  Basis b = named_basis(spec.named);
  if (spec.view_direction) {
    const Vec3d f = *spec.view_direction;
    if (!finite(f) || length(f) < 1e-12) return fail("failed to set up the view: the view direction is zero");
    b.forward = normalised(f);
    if (!spec.up) b.up = std::abs(b.forward[2]) > 0.999 ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1};
  }
  if (spec.up) b.up = *spec.up;
  if (!finite(b.up) || length(b.up) < 1e-12) return fail("failed to set up the view: the up vector is zero");
  const Vec3d up_unit = normalised(b.up);
  const Vec3d ortho = sub(up_unit, scale(b.forward, dot(up_unit, b.forward)));
  if (length(ortho) < 1e-6) return fail("failed to set up the view: the up vector is parallel to the view direction");
  b.up = normalised(ortho);

  // 1. azimuth about the base up axis (the eye offset -forward rotates with it).
  const Vec3d base_up = b.up;
  b.forward = rotate(b.forward, base_up, spec.azimuth_deg * kDegToRad);
  // 2. elevation: the eye offset o = -forward turns toward up, i.e. about o × up.
  const Vec3d elev_axis = normalised(cross(scale(b.forward, -1), b.up));
  b.forward = normalised(rotate(b.forward, elev_axis, spec.elevation_deg * kDegToRad));
  b.up = normalised(rotate(b.up, elev_axis, spec.elevation_deg * kDegToRad));
  // 3. roll: up turns counter-clockwise as seen by the camera (looking along forward) = about -forward.
  b.up = normalised(rotate(b.up, scale(b.forward, -1), spec.roll_deg * kDegToRad));
  return b;
}

using Mat4 = std::array<double, 16>;  // column-major

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + r] * b[c * 4 + k];
      m[c * 4 + r] = s;
    }
  return m;
}

}  // namespace

std::optional<NamedView> parse_named_view(std::string_view text) {
  for (NamedView v : {NamedView::anterior, NamedView::posterior, NamedView::left, NamedView::right,
                      NamedView::superior, NamedView::inferior})
    if (text == name(v)) return v;
  return std::nullopt;
}

std::string_view name(NamedView view) {
  switch (view) {
    case NamedView::anterior: return "anterior";
    case NamedView::posterior: return "posterior";
    case NamedView::left: return "left";
    case NamedView::right: return "right";
    case NamedView::superior: return "superior";
    case NamedView::inferior: return "inferior";
  }
  return "?";
}

Vec3d Camera::forward() const { return normalised(sub(target, eye)); }

Vec3d Camera::right() const { return normalised(cross(forward(), up)); }

std::array<double, 16> Camera::view_projection_d() const {
  const Vec3d f = forward();
  const Vec3d r = right();
  const Vec3d u = cross(r, f);
  Mat4 view{};  // rows r, u, -f; translation -R·eye
  view[0] = r[0], view[4] = r[1], view[8] = r[2], view[12] = -dot(r, eye);
  view[1] = u[0], view[5] = u[1], view[9] = u[2], view[13] = -dot(u, eye);
  view[2] = -f[0], view[6] = -f[1], view[10] = -f[2], view[14] = dot(f, eye);
  view[15] = 1;

  Mat4 proj{};
  const double fn = far - near;
  if (projection == Projection::orthographic) {
    const double h = ortho_half_height;
    proj[0] = 1.0 / (h * aspect);
    proj[5] = 1.0 / h;
    proj[10] = -2.0 / fn;
    proj[14] = -(far + near) / fn;
    proj[15] = 1;
  } else {
    const double t = 1.0 / std::tan(0.5 * fov_deg * kDegToRad);
    proj[0] = t / aspect;
    proj[5] = t;
    proj[10] = -(far + near) / fn;
    proj[11] = -1;
    proj[14] = -2.0 * far * near / fn;
  }
  return multiply(proj, view);
}

std::array<float, 16> Camera::view_projection() const {
  const Mat4 m = view_projection_d();
  std::array<float, 16> out{};
  for (int i = 0; i < 16; ++i) out[static_cast<std::size_t>(i)] = static_cast<float>(m[static_cast<std::size_t>(i)]);
  return out;
}

double Camera::mm_per_pixel(int image_height) const {
  if (image_height <= 0) return 0;
  if (projection == Projection::orthographic) return 2.0 * ortho_half_height / image_height;
  const double d = length(sub(target, eye));
  return 2.0 * d * std::tan(0.5 * fov_deg * kDegToRad) / image_height;
}

Result<Camera> fit_camera(const ViewSpec& spec, const mesh::Box3& bounds, double aspect) {
  if (bounds.empty()) return fail("failed to fit the camera: the scene bounds are empty");
  if (!(aspect > 0) || !std::isfinite(aspect))
    return fail("failed to fit the camera: bad aspect ratio " + std::to_string(aspect));
  if (!(spec.fit_margin >= 0 && spec.fit_margin < 0.5))
    return fail("failed to fit the camera: the margin must be in [0, 0.5), got " + std::to_string(spec.fit_margin));
  if (spec.projection == Projection::perspective && !(spec.fov_deg > 0 && spec.fov_deg < 179))
    return fail("failed to fit the camera: the field of view must be in (0, 179) degrees, got " +
                std::to_string(spec.fov_deg));
  Result<Basis> basis = view_basis(spec);
  if (!basis) return basis.error().context("failed to fit the camera");

  const Vec3d lo{bounds.min[0], bounds.min[1], bounds.min[2]};
  const Vec3d hi{bounds.max[0], bounds.max[1], bounds.max[2]};
  const Vec3d centre = scale(add(lo, hi), 0.5);
  const double radius = std::max(0.5 * length(sub(hi, lo)), 1e-3);

  Camera cam;
  cam.projection = spec.projection;
  cam.aspect = aspect;
  cam.fov_deg = spec.fov_deg;
  cam.target = centre;
  cam.up = basis->up;
  const Vec3d f = basis->forward;
  const Vec3d r = normalised(cross(f, cam.up));
  const double usable = 1.0 - 2.0 * spec.fit_margin;

  if (spec.projection == Projection::orthographic) {
    // The box is centrally symmetric about its centre, so its projection is symmetric about the target.
    double hx = 0, hy = 0;
    for (int i = 0; i < 8; ++i) {
      const Vec3d corner{(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]};
      const Vec3d d = sub(corner, centre);
      hx = std::max(hx, std::abs(dot(d, r)));
      hy = std::max(hy, std::abs(dot(d, cam.up)));
    }
    double h = std::max(hy, hx / aspect) / usable;
    if (h < 1e-6) h = radius;
    cam.ortho_half_height = h;
    const double distance = 2.0 * radius + 10.0;  // mm; any distance works, keep near well above 0
    cam.eye = sub(centre, scale(f, distance));
    cam.near = distance - radius - 1.0;
    cam.far = distance + radius + 1.0;
  } else {
    // A sphere of radius R at distance d subtends a half-angle asin(R/d); its image is a disc of
    // radius tan(asin(R/d)) (in units of the focal length), which must fit the usable half-size.
    const double tan_half = usable * std::tan(0.5 * spec.fov_deg * kDegToRad) * std::min(1.0, aspect);
    const double distance = radius / std::sin(std::atan(tan_half));
    cam.eye = sub(centre, scale(f, distance));
    cam.near = std::max((distance - radius) * 0.99, 1e-3);
    cam.far = (distance + radius) * 1.01;
    cam.ortho_half_height = distance * std::tan(0.5 * spec.fov_deg * kDegToRad);
  }
  return cam;
}

}  // namespace ae::camera
