// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "common/parallel/parallel_for.h"
#include "pipeline/camera/camera.h"
#include "pipeline/render/composite.h"

namespace ae::papercraft {
namespace {

using Vec3d = std::array<double, 3>;

constexpr double kMmPerInch = 25.4;
constexpr int kMaxTilePx = 4096;  // a face's camera image, each way (the renderer's buffers stay small)
constexpr int kShift = 8;         // sub-pixel bits for cv::fillConvexPoly

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3d scale(const Vec3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }
Vec3d position(const mesh::TriMesh& m, std::uint32_t v) {
  const mesh::Vec3f& p = m.positions[v];
  return {p[0], p[1], p[2]};
}
std::array<Vec3d, 3> corners3(const mesh::TriMesh& m, std::uint32_t f) {
  const mesh::Triangle& t = m.triangles[f];
  return {position(m, t[0]), position(m, t[1]), position(m, t[2])};
}
/// Unit outward normal (counter-clockwise seen from outside); nullopt for a degenerate triangle.
std::optional<Vec3d> unit_normal(const std::array<Vec3d, 3>& c) {
  const Vec3d n = cross(sub(c[1], c[0]), sub(c[2], c[0]));
  const double l = norm(n);
  const double scale2 = dot(sub(c[1], c[0]), sub(c[1], c[0])) + dot(sub(c[2], c[0]), sub(c[2], c[0]));
  if (!(l > 1e-9 * scale2) || !std::isfinite(l)) return std::nullopt;
  return scale(n, 1.0 / l);
}

/// Distance from `origin` along unit `dir` to the first triangle of `m` other than `self` (Möller–
/// Trumbore); nullopt when the ray leaves without a hit.
std::optional<double> first_hit(const mesh::TriMesh& m, const Vec3d& origin, const Vec3d& dir, std::uint32_t self) {
  std::optional<double> best;
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f) {
    if (f == self) continue;
    const auto c = corners3(m, f);
    const Vec3d e1 = sub(c[1], c[0]), e2 = sub(c[2], c[0]);
    const Vec3d p = cross(dir, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-12) continue;
    const Vec3d s = sub(origin, c[0]);
    const double u = dot(s, p) / det;
    if (u < 0 || u > 1) continue;
    const Vec3d q = cross(s, e1);
    const double v = dot(dir, q) / det;
    if (v < 0 || u + v > 1) continue;
    const double t = dot(e2, q) / det;
    if (t > 1e-6 && (!best || t < *best)) best = t;
  }
  return best;
}

/// The face grown by `bleed` mm: each edge pushed outward, corners bevelled (a convex hexagon that
/// keeps every point within `bleed` of the face, so no long spikes at sharp corners).
std::array<Vec2d, 6> grown_face(const std::array<Vec2d, 3>& c, double bleed) {
  const Vec2d centroid{(c[0][0] + c[1][0] + c[2][0]) / 3, (c[0][1] + c[1][1] + c[2][1]) / 3};
  auto outward = [&](int a, int b) -> Vec2d {
    const Vec2d& pa = c[std::size_t(a)];
    const Vec2d& pb = c[std::size_t(b)];
    Vec2d n{pb[1] - pa[1], pa[0] - pb[0]};
    const double l = std::hypot(n[0], n[1]);
    if (l == 0) return {0, 0};
    n = {n[0] / l, n[1] / l};
    const Vec2d mid{(pa[0] + pb[0]) / 2 - centroid[0], (pa[1] + pb[1]) / 2 - centroid[1]};
    if (n[0] * mid[0] + n[1] * mid[1] < 0) n = {-n[0], -n[1]};
    return n;
  };
  std::array<Vec2d, 6> out{};
  for (int i = 0; i < 3; ++i) {
    const Vec2d before = outward((i + 2) % 3, i), after = outward(i, (i + 1) % 3);
    const Vec2d& p = c[std::size_t(i)];
    out[std::size_t(2 * i)] = {p[0] + bleed * before[0], p[1] + bleed * before[1]};
    out[std::size_t(2 * i + 1)] = {p[0] + bleed * after[0], p[1] + bleed * after[1]};
  }
  return out;
}

template <std::size_t N>
std::vector<cv::Point> fixed_points(const std::array<Vec2d, N>& mm, double px_per_mm, cv::Point offset) {
  std::vector<cv::Point> pts;
  for (const Vec2d& p : mm)  // OpenCV's integer coordinates are pixel centres: continuous − 0.5
    pts.emplace_back(int(std::lround((p[0] * px_per_mm - 0.5 - offset.x) * (1 << kShift))),
                     int(std::lround((p[1] * px_per_mm - 0.5 - offset.y) * (1 << kShift))));
  return pts;
}

/// Pixel bounds of a polygon on a page, clamped to the page; empty when off the page.
template <std::size_t N>
cv::Rect pixel_bounds(const std::array<Vec2d, N>& mm, double px_per_mm, cv::Size page) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec2d& p : mm) {
    x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]);
    y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
  }
  const cv::Rect r(cv::Point(int(std::floor(x0 * px_per_mm)) - 1, int(std::floor(y0 * px_per_mm)) - 1),
                   cv::Point(int(std::ceil(x1 * px_per_mm)) + 2, int(std::ceil(y1 * px_per_mm)) + 2));
  return r & cv::Rect(0, 0, page.width, page.height);
}

/// One face's view of one layer: the camera, its image size, and the affine map from camera pixels
/// to page pixels (both in OpenCV's pixel-centre coordinates).
struct FaceView {
  camera::Camera camera;
  int width = 0, height = 0;
  cv::Matx23d to_page;
};

/// The view looking along −n at triangle `w` (3D), whose corners map onto the page corners `page`.
/// @return nullopt when the triangle seen along n is degenerate or mirrored (seen from behind)
std::optional<FaceView> make_view(const std::array<Vec3d, 3>& w, const Vec3d& n, const std::array<Vec2d, 3>& page,
                                  double bleed_mm, double px_per_mm, double depth_mm, double front_mm) {
  Vec3d up = sub(w[1], w[0]);
  up = sub(up, scale(n, dot(up, n)));
  if (!(norm(up) > 0)) return std::nullopt;
  up = scale(up, 1.0 / norm(up));
  const Vec3d forward = scale(n, -1.0);
  const Vec3d right = cross(forward, up);
  const Vec3d centre = scale(add(add(w[0], w[1]), w[2]), 1.0 / 3);
  std::array<Vec2d, 3> q{};  // the corners in the image plane (mm, x right, y up)
  for (std::size_t i = 0; i < 3; ++i) q[i] = {dot(sub(w[i], centre), right), dot(sub(w[i], centre), up)};
  // L maps plane offsets from q0 to page offsets from page0: L · Q = P.
  const cv::Matx22d Q(q[1][0] - q[0][0], q[2][0] - q[0][0], q[1][1] - q[0][1], q[2][1] - q[0][1]);
  const cv::Matx22d P(page[1][0] - page[0][0], page[2][0] - page[0][0], page[1][1] - page[0][1],
                      page[2][1] - page[0][1]);
  const double detQ = cv::determinant(Q), detP = cv::determinant(P);
  const double sizeQ = Q(0, 0) * Q(0, 0) + Q(1, 0) * Q(1, 0) + Q(0, 1) * Q(0, 1) + Q(1, 1) * Q(1, 1);
  // Seen from outside the corners run counter-clockwise in (right, up); on the page (y down) their
  // determinant is negative. Anything else is a triangle seen edge-on or from behind.
  if (!(detQ > 1e-6 * sizeQ) || !(detP < 0)) return std::nullopt;
  const cv::Matx22d L = P * Q.inv();
  const cv::Matx22d Linv = L.inv();
  // The bleed region's preimage bounds the camera image.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec2d& p : grown_face(page, bleed_mm)) {
    const cv::Vec2d d = Linv * cv::Vec2d(p[0] - page[0][0], p[1] - page[0][1]);
    const double x = q[0][0] + d[0], y = q[0][1] + d[1];
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  // Camera pixels as fine as the page's where the map stretches most.
  const cv::Matx22d LtL = L.t() * L;
  const double tr = LtL(0, 0) + LtL(1, 1), dt = cv::determinant(LtL);
  const double sigma_max = std::sqrt(std::max(0.0, tr / 2 + std::sqrt(std::max(0.0, tr * tr / 4 - dt))));
  double s = px_per_mm * sigma_max;  // camera pixels per plane mm
  if (!(s > 0) || !std::isfinite(s)) return std::nullopt;
  x0 -= 1.5 / s, y0 -= 1.5 / s, x1 += 1.5 / s, y1 += 1.5 / s;
  s = std::min(s, (kMaxTilePx - 1) / std::max(x1 - x0, y1 - y0));
  FaceView view;
  view.width = std::max(1, int(std::ceil((x1 - x0) * s)));
  view.height = std::max(1, int(std::ceil((y1 - y0) * s)));
  x1 = x0 + view.width / s;  // the image's exact extent: top-left corner kept
  y0 = y1 - view.height / s;
  const Vec3d target = add(centre, add(scale(right, (x0 + x1) / 2), scale(up, (y0 + y1) / 2)));
  view.camera.projection = camera::Projection::orthographic;
  view.camera.target = target;
  view.camera.eye = add(target, scale(n, front_mm));
  view.camera.up = up;
  view.camera.ortho_half_height = view.height / s / 2;
  view.camera.aspect = double(view.width) / view.height;
  view.camera.near = 0;
  view.camera.far = front_mm + depth_mm;
  // camera pixel (u, v) -> plane (x0 + (u + 0.5)/s, y1 − (v + 0.5)/s) -> page mm -> page pixel.
  const cv::Matx22d A = L * cv::Matx22d(1 / s, 0, 0, -1 / s);
  const cv::Vec2d plane_origin(x0 + 0.5 / s - q[0][0], y1 - 0.5 / s - q[0][1]);
  const cv::Vec2d t = L * plane_origin + cv::Vec2d(page[0][0], page[0][1]);
  view.to_page = cv::Matx23d(A(0, 0) * px_per_mm, A(0, 1) * px_per_mm, t[0] * px_per_mm - 0.5,  //
                             A(1, 0) * px_per_mm, A(1, 1) * px_per_mm, t[1] * px_per_mm - 0.5);
  return view;
}

/// One layer's raster over all pages, stacked top to bottom (so brighten sees the whole net at
/// once); page p is rows [p·height, (p+1)·height).
struct LayerRaster {
  cv::Mat density;  // CV_32FC1
  cv::Mat mask;     // CV_8UC1
};

/// A layer's meshes merged into one (indices offset, order kept, so vertex normals come out as the
/// renderer computes them for the separate meshes), and its longest edge: the cull margin.
struct MergedLayer {
  mesh::TriMesh mesh;
  double max_edge_mm = 0;
};

MergedLayer merge_layer(const std::vector<const mesh::TriMesh*>& meshes) {
  MergedLayer out;
  for (const mesh::TriMesh* m : meshes) {
    if (!m || m->triangles.empty()) continue;
    const auto base = std::uint32_t(out.mesh.positions.size());
    out.mesh.positions.insert(out.mesh.positions.end(), m->positions.begin(), m->positions.end());
    for (const mesh::Triangle& t : m->triangles) {
      out.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
      for (int i = 0; i < 3; ++i)
        out.max_edge_mm = std::max(
            out.max_edge_mm, norm(sub(position(*m, t[std::size_t(i)]), position(*m, t[std::size_t((i + 1) % 3)]))));
    }
  }
  return out;
}

/// The triangles of `layer` that can reach the view (their bounds overlap its box grown by the
/// layer's longest edge, so every vertex of a visible triangle keeps all its faces and its normal
/// is the one the whole mesh gives). The renderer then only transforms what one face can see.
mesh::TriMesh cull_to_view(const MergedLayer& layer, const FaceView& view) {
  const camera::Camera& c = view.camera;
  const Vec3d r = c.right(), u = cross(r, c.forward()), f = c.forward();
  const double m = layer.max_edge_mm, hh = c.ortho_half_height, hw = hh * c.aspect;
  const std::vector<mesh::Vec3f>& pos = layer.mesh.positions;
  std::vector<std::array<float, 3>> at(pos.size());
  for (std::size_t v = 0; v < pos.size(); ++v) {
    const Vec3d p{pos[v][0], pos[v][1], pos[v][2]};
    const Vec3d d = sub(p, c.target);
    at[v] = {float(dot(d, r)), float(dot(d, u)), float(dot(sub(p, c.eye), f))};
  }
  const float lo[3] = {float(-hw - m), float(-hh - m), float(c.near - m)};
  const float hi[3] = {float(hw + m), float(hh + m), float(c.far + m)};
  mesh::TriMesh out;
  std::vector<std::uint32_t> remap(pos.size(), UINT32_MAX);
  for (const mesh::Triangle& t : layer.mesh.triangles) {
    bool overlaps = true;
    for (int k = 0; k < 3 && overlaps; ++k) {
      const float a = at[t[0]][std::size_t(k)], b = at[t[1]][std::size_t(k)], e = at[t[2]][std::size_t(k)];
      overlaps = std::max({a, b, e}) >= lo[k] && std::min({a, b, e}) <= hi[k];
    }
    if (!overlaps) continue;
    mesh::Triangle n{};
    for (int i = 0; i < 3; ++i) {
      std::uint32_t& id = remap[t[std::size_t(i)]];
      if (id == UINT32_MAX) {
        id = std::uint32_t(out.positions.size());
        out.positions.push_back(pos[t[std::size_t(i)]]);
      }
      n[std::size_t(i)] = id;
    }
    out.triangles.push_back(n);
  }
  return out;
}

struct Job {
  const Net& net;
  const mesh::TriMesh& paper;
  const std::vector<mesh::TriMesh>& wrapped;
  const std::vector<std::vector<const mesh::TriMesh*>>& layers;
  const TextureOptions& options;
  double px_per_mm;
  cv::Size page;
  std::vector<cv::Mat> owner;  // per page CV_32SC1: face + 1 that may paint the pixel, 0 = nobody
  std::vector<LayerRaster> rasters;
  std::vector<MergedLayer> merged;  // per layer

  int page_of(std::uint32_t f) const { return net.pieces[std::size_t(net.face_piece[f])].page; }
  cv::Mat page_rows(const cv::Mat& stacked, int p) const {
    return stacked.rowRange((p - 1) * page.height, p * page.height);
  }
};

/// Which pixels each face paints: its own triangle (later faces win on shared edges), then its
/// bleed where no face lies (earlier faces win where bleeds meet).
void claim_pixels(Job& job) {
  for (int p = 0; p < job.net.pages; ++p) job.owner.emplace_back(job.page, CV_32SC1, cv::Scalar(0));
  const std::size_t faces = job.net.corners.size();
  for (std::size_t f = 0; f < faces; ++f) {
    const auto pts = fixed_points(job.net.corners[f], job.px_per_mm, {0, 0});
    cv::fillConvexPoly(job.owner[std::size_t(job.page_of(std::uint32_t(f)) - 1)], pts, cv::Scalar(int(f) + 1),
                       cv::LINE_8, kShift);
  }
  if (job.options.bleed_mm <= 0) return;
  for (std::size_t f = 0; f < faces; ++f) {
    const auto grown = grown_face(job.net.corners[f], job.options.bleed_mm);
    cv::Mat& owner = job.owner[std::size_t(job.page_of(std::uint32_t(f)) - 1)];
    const cv::Rect roi = pixel_bounds(grown, job.px_per_mm, job.page);
    if (roi.empty()) continue;
    cv::Mat inside(roi.size(), CV_8UC1, cv::Scalar(0));
    cv::fillConvexPoly(inside, fixed_points(grown, job.px_per_mm, roi.tl()), cv::Scalar(255), cv::LINE_8, kShift);
    cv::Mat o = owner(roi);
    for (int y = 0; y < roi.height; ++y)
      for (int x = 0; x < roi.width; ++x)
        if (inside.at<std::uint8_t>(y, x) && o.at<int>(y, x) == 0) o.at<int>(y, x) = int(f) + 1;
  }
}

/// How deep a face looks along −n from the centre of its triangle `w` in mesh `m` (face f of m).
double view_depth(const mesh::TriMesh& m, std::uint32_t f, const std::array<Vec3d, 3>& w, const Vec3d& n,
                  const TextureOptions& options) {
  const Vec3d centre = scale(add(add(w[0], w[1]), w[2]), 1.0 / 3);
  double thickness;
  if (auto hit = first_hit(m, centre, scale(n, -1.0), f)) {
    thickness = *hit;
  } else {  // the ray found no way out (a degenerate wrap): the mesh's diagonal
    const mesh::Box3 b = mesh::bounds(m);
    thickness = std::hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]);
  }
  double depth = options.depth_fraction * thickness;
  if (options.max_depth_mm > 0) depth = std::min(depth, options.max_depth_mm);
  return std::max(depth, 1e-3);
}

/// Render layer L through face f's view and paint it into the face's pixels on its page.
Status paint_face(Job& job, std::size_t layer, std::uint32_t f, const FaceView& view) {
  render::RenderOptions ro;
  ro.width = view.width;
  ro.height = view.height;
  ro.supersample = job.options.supersample;
  ro.shading = job.options.shading;
  ro.backend = job.options.backend;
  const mesh::TriMesh visible = cull_to_view(job.merged[layer], view);
  auto images = render::render_layers({{&visible}}, view.camera, ro);
  if (!images) return images.error().context(fmt::format("failed to render face {} of layer {}", f, layer));
  const render::LayerImage& image = images->front();
  const auto grown = grown_face(job.net.corners[f], job.options.bleed_mm);
  const cv::Rect roi = pixel_bounds(grown, job.px_per_mm, job.page);
  if (roi.empty()) return {};
  const int p = job.page_of(f);
  cv::Matx23d m = view.to_page;
  m(0, 2) -= roi.x, m(1, 2) -= roi.y;
  cv::Mat density, mask;
  cv::warpAffine(image.density, density, cv::Mat(m), roi.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::warpAffine(image.mask, mask, cv::Mat(m), roi.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  const cv::Mat owner = job.owner[std::size_t(p - 1)](roi);
  cv::Mat out_density = job.page_rows(job.rasters[layer].density, p)(roi);
  cv::Mat out_mask = job.page_rows(job.rasters[layer].mask, p)(roi);
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x) {
      if (owner.at<int>(y, x) != int(f) + 1) continue;
      out_density.at<float>(y, x) = std::clamp(density.at<float>(y, x), 0.0f, 1.0f);
      out_mask.at<std::uint8_t>(y, x) = mask.at<std::uint8_t>(y, x) >= 128 ? 255 : 0;
    }
  return {};
}

/// Face f of layer L seen along `n` through its wrapped triangle; when that triangle is degenerate
/// or seen from behind, through the paper face itself along its own normal (flagged in `fallback`).
Result<FaceView> face_view(const Job& job, std::size_t layer, std::uint32_t f, const std::optional<Vec3d>& n,
                           bool* fallback) {
  const mesh::TriMesh& wrapped = job.wrapped[layer];
  const auto w = corners3(wrapped, f);
  auto view_of = [&](const mesh::TriMesh& m, const std::array<Vec3d, 3>& tri, const Vec3d& dir) {
    return make_view(tri, dir, job.net.corners[f], job.options.bleed_mm, job.px_per_mm,
                     view_depth(m, f, tri, dir, job.options), job.options.front_mm);
  };
  if (n)
    if (auto v = view_of(wrapped, w, *n)) return *v;
  *fallback = true;
  const auto pc = corners3(job.paper, f);
  if (const auto pn = unit_normal(pc)) {
    if (auto v = view_of(wrapped, w, *pn)) return *v;     // the wrapped triangle, seen along the paper's normal
    if (auto v = view_of(job.paper, pc, *pn)) return *v;  // the paper's own triangle
  }
  return fail(ErrorKind::invalid_input,
              fmt::format("face {} cannot be textured: its triangle is degenerate in the paper mesh and in the "
                          "wrapped mesh of layer {}",
                          f, layer));
}

Status check_mesh(const mesh::TriMesh& m, const std::string& what) {
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    for (float c : m.positions[v])
      if (!std::isfinite(c)) return fail(ErrorKind::invalid_input, fmt::format("{}: vertex {} is not finite", what, v));
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (std::uint32_t v : m.triangles[f])
      if (v >= m.positions.size())
        return fail(ErrorKind::invalid_input,
                    fmt::format("{}: triangle {} uses vertex {} of {}", what, f, v, m.positions.size()));
  return {};
}

Status check_inputs(const Net& net, const mesh::TriMesh& paper, const std::vector<mesh::TriMesh>& wrapped,
                    const std::vector<std::vector<const mesh::TriMesh*>>& layers, const std::vector<optics::Ink>& inks,
                    const TextureOptions& o) {
  auto bad = [](const std::string& m) { return fail(ErrorKind::invalid_input, m); };
  if (o.dpi < 10 || o.dpi > 600) return bad(fmt::format("dpi {} is outside 10..600", o.dpi));
  if (!(o.bleed_mm >= 0 && o.bleed_mm <= 5)) return bad(fmt::format("bleed {} mm is outside 0..5", o.bleed_mm));
  if (o.supersample < 1 || o.supersample > 8) return bad(fmt::format("supersample {} is outside 1..8", o.supersample));
  if (!(o.depth_fraction > 0 && o.depth_fraction <= 1))
    return bad(fmt::format("depth fraction {} is outside (0, 1]", o.depth_fraction));
  if (!(o.max_depth_mm >= 0) || !std::isfinite(o.max_depth_mm))
    return bad(fmt::format("max depth {} mm must be >= 0 (0 = no cap)", o.max_depth_mm));
  if (!(o.front_mm >= 0) || !std::isfinite(o.front_mm))
    return bad(fmt::format("front {} mm must be finite and >= 0", o.front_mm));
  if (!(o.flatten.max_disagreement >= 0 && o.flatten.max_disagreement <= 1))
    return bad(fmt::format("flatten threshold {} is outside 0..1", o.flatten.max_disagreement));
  if (!(o.flatten.inset_mm >= 0) || !std::isfinite(o.flatten.inset_mm))
    return bad(fmt::format("flatten inset {} mm must be finite and >= 0", o.flatten.inset_mm));
  if (o.flatten.samples_per_edge < 2 || o.flatten.samples_per_edge > 1000)
    return bad(fmt::format("flatten samples per edge {} is outside 2..1000", o.flatten.samples_per_edge));

  if (layers.empty()) return bad("no layers to texture");
  if (wrapped.size() != layers.size() || inks.size() != layers.size())
    return bad(fmt::format("{} layers, {} wrapped meshes and {} inks: one of each per layer", layers.size(),
                           wrapped.size(), inks.size()));
  AE_TRY(check_mesh(paper, "paper mesh"), "bad paper mesh");
  if (paper.triangles.empty()) return bad("the paper mesh has no faces");
  for (std::size_t l = 0; l < wrapped.size(); ++l) {
    const mesh::TriMesh& w = wrapped[l];
    if (w.positions.size() != paper.positions.size() || w.triangles != paper.triangles)
      return bad(
          fmt::format("the wrapped mesh of layer {} ({} vertices, {} faces) does not have the paper mesh's "
                      "connectivity ({} vertices, {} faces, the same triangles)",
                      l, w.positions.size(), w.triangles.size(), paper.positions.size(), paper.triangles.size()));
    AE_TRY(check_mesh(w, fmt::format("wrapped mesh of layer {}", l)), "bad wrapped mesh");
    for (std::size_t i = 0; i < layers[l].size(); ++i)
      if (layers[l][i]) AE_TRY(check_mesh(*layers[l][i], fmt::format("mesh {} of layer {}", i, l)), "bad layer mesh");
  }

  const Sheet& s = net.sheet;
  if (!(s.width_mm > 0 && s.height_mm > 0) || !std::isfinite(s.width_mm) || !std::isfinite(s.height_mm))
    return bad(fmt::format("the net's sheet {} x {} mm is not a page", s.width_mm, s.height_mm));
  if (net.corners.size() != paper.triangles.size())
    return bad(fmt::format("the net has {} faces, the paper mesh {}", net.corners.size(), paper.triangles.size()));
  if (net.face_piece.size() != net.corners.size())
    return bad(
        fmt::format("the net has {} faces but {} face-to-piece entries", net.corners.size(), net.face_piece.size()));
  if (net.pages < 1) return bad("the net is not packed (0 pages): run pack_pieces first");
  for (std::size_t i = 0; i < net.pieces.size(); ++i)
    if (net.pieces[i].page < 1 || net.pieces[i].page > net.pages)
      return bad(fmt::format("piece {} is on page {}, not 1..{}: is the net packed?", net.pieces[i].number,
                             net.pieces[i].page, net.pages));
  const double tol = 1e-6 * std::max(s.width_mm, s.height_mm);
  for (std::size_t f = 0; f < net.corners.size(); ++f) {
    const int piece = net.face_piece[f];
    if (piece < 0 || std::size_t(piece) >= net.pieces.size())
      return bad(fmt::format("face {} belongs to piece index {}, the net has {} pieces", f, piece, net.pieces.size()));
    for (const Vec2d& c : net.corners[f])
      if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || c[0] < -tol || c[1] < -tol || c[0] > s.width_mm + tol ||
          c[1] > s.height_mm + tol)
        return bad(fmt::format("face {} has a corner at ({}, {}) mm, off its {} x {} mm page", f, c[0], c[1],
                               s.width_mm, s.height_mm));
  }
  for (const NetEdge& e : net.edges)
    if (e.faces[0] >= net.corners.size() || e.faces[1] >= net.corners.size())
      return bad(fmt::format("net edge {}-{} names face {} or {}, the net has {} faces", e.vertices[0], e.vertices[1],
                             e.faces[0], e.faces[1], net.corners.size()));
  return {};
}

/// Unit outward normals of the faces across f's edges, averaged (nullopt when they cancel).
std::optional<Vec3d> neighbour_normal(const Job& job, std::size_t layer, std::uint32_t f) {
  Vec3d sum{0, 0, 0};
  int count = 0;
  for (const NetEdge& e : job.net.edges) {
    if (e.faces[0] != f && e.faces[1] != f) continue;
    const std::uint32_t g = e.faces[0] == f ? e.faces[1] : e.faces[0];
    auto n = unit_normal(corners3(job.wrapped[layer], g));
    if (!n) n = unit_normal(corners3(job.paper, g));
    if (n) sum = add(sum, *n), ++count;
  }
  if (count == 0 || !(norm(sum) > 1e-6)) return std::nullopt;
  return scale(sum, 1.0 / norm(sum));
}

/// Re-render the faces whose seams disagree along their neighbours' mean normal; keep the new
/// texture only where it agrees better. Adds the corrected faces to `flattened`.
Status flatten_layer(Job& job, std::size_t layer, std::vector<std::uint32_t>& flattened) {
  LayerRaster& raster = job.rasters[layer];
  auto masks = [&] {
    std::vector<cv::Mat> pages;
    for (int p = 1; p <= job.net.pages; ++p) pages.push_back(job.page_rows(raster.mask, p));
    return pages;
  };
  const std::vector<double> before = seam_disagreement(job.net, job.paper, masks(), job.px_per_mm, job.options.flatten);
  for (std::uint32_t f : faces_to_flatten(before, job.options.flatten)) {
    const auto n = neighbour_normal(job, layer, f);
    if (!n) continue;
    bool fallback = false;
    auto view = face_view(job, layer, f, n, &fallback);
    if (!view || fallback) continue;  // the mean direction sees no proper triangle: leave the face
    const int p = job.page_of(f);
    const cv::Rect roi = pixel_bounds(grown_face(job.net.corners[f], job.options.bleed_mm), job.px_per_mm, job.page);
    if (roi.empty()) continue;
    cv::Mat density_roi = job.page_rows(raster.density, p)(roi), mask_roi = job.page_rows(raster.mask, p)(roi);
    const cv::Mat old_density = density_roi.clone(), old_mask = mask_roi.clone();
    AE_TRY(paint_face(job, layer, f, *view), "failed to flatten");
    const double after = seam_disagreement(job.net, job.paper, masks(), job.px_per_mm, job.options.flatten)[f];
    if (after < before[f]) {
      flattened.push_back(f);
    } else {
      old_density.copyTo(density_roi);
      old_mask.copyTo(mask_roi);
    }
  }
  return {};
}

}  // namespace

Result<NetTexture> texture_net(const Net& net, const mesh::TriMesh& paper, const std::vector<mesh::TriMesh>& wrapped,
                               const std::vector<std::vector<const mesh::TriMesh*>>& layers,
                               const std::vector<optics::Ink>& inks, const TextureOptions& options) {
  AE_TRY(check_inputs(net, paper, wrapped, layers, inks, options), "failed to texture the net");
  Job job{net,
          paper,
          wrapped,
          layers,
          options,
          options.dpi / kMmPerInch,
          {int(std::lround(net.sheet.width_mm / kMmPerInch * options.dpi)),
           int(std::lround(net.sheet.height_mm / kMmPerInch * options.dpi))},
          {},
          {},
          {}};
  claim_pixels(job);
  for (std::size_t l = 0; l < layers.size(); ++l)
    job.rasters.push_back({cv::Mat(job.page.height * net.pages, job.page.width, CV_32FC1, cv::Scalar(0)),
                           cv::Mat(job.page.height * net.pages, job.page.width, CV_8UC1, cv::Scalar(0))});

  for (const auto& meshes : layers) job.merged.push_back(merge_layer(meshes));

  // Faces in parallel (each renders serially inside): a face paints only the pixels it owns, so
  // the workers never write the same pixel.
  const std::size_t faces = net.corners.size();
  std::vector<std::uint8_t> fell_back(faces, 0);
  for (std::size_t l = 0; l < layers.size(); ++l)
    AE_TRY(parallel::parallel_for_status(faces,
                                         [&](std::size_t i) -> Status {
                                           const auto f = std::uint32_t(i);
                                           bool fallback = false;
                                           auto view = face_view(job, l, f, unit_normal(corners3(wrapped[l], f)),
                                                                 &fallback);
                                           if (!view) return view.error();
                                           if (fallback) fell_back[i] = 1;
                                           return paint_face(job, l, f, *view);
                                         }),
           "failed to texture the net");
  std::vector<std::uint32_t> flattened;
  for (std::size_t f = 0; f < faces; ++f)
    if (fell_back[f]) flattened.push_back(std::uint32_t(f));
  if (options.flatten.enabled)
    for (std::size_t l = 0; l < layers.size(); ++l)
      AE_TRY(flatten_layer(job, l, flattened), "failed to texture the net");
  std::sort(flattened.begin(), flattened.end());
  flattened.erase(std::unique(flattened.begin(), flattened.end()), flattened.end());

  job.owner.clear();  // page-sized: gone before the composited pages are made

  NetTexture out;
  out.print.dpi = options.dpi;
  out.flattened_faces = std::move(flattened);
  std::vector<render::InkedCoverage> inked;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    render::LayerImage all{job.rasters[l].density, job.rasters[l].mask};
    // Once over every page: one structure keeps one tone scale across the whole net.
    AE_TRY(render::brighten_in_place(all, options.brighten),
           fmt::format("failed to texture the net: failed to ink layer {}", l));
    out.layer_masks.emplace_back();
    for (int p = 1; p <= net.pages; ++p) out.layer_masks.back().push_back(job.page_rows(job.rasters[l].mask, p));
  }
  for (int p = 1; p <= net.pages; ++p) {
    std::vector<cv::Mat> coverages;
    for (std::size_t l = 0; l < layers.size(); ++l) coverages.push_back(job.page_rows(job.rasters[l].density, p));
    inked.clear();
    for (std::size_t l = 0; l < layers.size(); ++l) inked.push_back({&coverages[l], inks[l]});
    auto cmy = render::composite_cmy(inked);
    if (!cmy) return cmy.error().context(fmt::format("failed to texture the net: page {}", p));
    out.print.pages.push_back(std::move(cmy).value());
  }
  return out;
}

}  // namespace ae::papercraft
