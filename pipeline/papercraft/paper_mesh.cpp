// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/paper_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "common/parallel/parallel_for.h"
#include "pipeline/mesh/decimate.h"
#include "pipeline/papercraft/closest_point.h"
#include "pipeline/papercraft/enclosure.h"
#include "pipeline/papercraft/shrink_wrap.h"

namespace ae::papercraft {
namespace {

constexpr double kMaxFoldDeg = 150;        // sharpest fold between two paper faces a move may create
constexpr int kEncloseRounds = 16;         // rounds of local pushes before a wrap with a larger offset
constexpr std::size_t kPushSample = 1024;  // outside points used per push round, at most
constexpr int kWrapAttempts = 6;           // wraps with a growing offset before giving up on enclosure

Status check_options(const PaperMeshOptions& o) {
  if (o.target_triangles < 12 || o.target_triangles > kMaxPaperTriangles)
    return fail(ErrorKind::invalid_input, fmt::format("target of {} triangles is out of range (12 to {})",
                                                      o.target_triangles, kMaxPaperTriangles));
  if (!std::isfinite(o.offset_mm) || o.offset_mm < 0 || o.offset_mm > kMaxPaperOffsetMm)
    return fail(ErrorKind::invalid_input,
                fmt::format("offset of {} mm is out of range (0 to {} mm)", o.offset_mm, kMaxPaperOffsetMm));
  if (!std::isfinite(o.min_angle_deg) || o.min_angle_deg < 0 || o.min_angle_deg > kMaxPaperMinAngleDeg)
    return fail(ErrorKind::invalid_input, fmt::format("minimum angle of {} degrees is out of range (0 to {})",
                                                      o.min_angle_deg, kMaxPaperMinAngleDeg));
  return ok();
}

/// The box as 8 corners and 12 triangles, counter-clockwise seen from outside.
mesh::TriMesh box_mesh(const Vec3d& lo, const Vec3d& hi) {
  mesh::TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back(to_vec3f({(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]}));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},   // z = lo, z = hi
                 {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},   // y = lo, y = hi
                 {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};  // x = lo, x = hi
  m.source = "paper";
  return m;
}

/// Midpoint subdivision: every triangle into four, 4× the triangles.
void subdivide(std::vector<Vec3d>& p, std::vector<mesh::Triangle>& tris) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    if (const auto it = mid.find(key); it != mid.end()) return it->second;
    p.push_back(0.5 * (p[a] + p[b]));
    const auto idx = static_cast<std::uint32_t>(p.size() - 1);
    mid.emplace(key, idx);
    return idx;
  };
  std::vector<mesh::Triangle> next;
  next.reserve(tris.size() * 4);
  for (const auto& t : tris) {
    const std::uint32_t a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
    next.push_back({t[0], a, c});
    next.push_back({t[1], b, a});
    next.push_back({t[2], c, b});
    next.push_back({a, b, c});
  }
  tris.swap(next);
}

/// The point of the ellipsoid through the box's corners (centre c, half extents h·√3) on the ray
/// from c through p, in the box-normalised frame; the ellipsoid contains the box.
Vec3d onto_ellipsoid(const Vec3d& p, const Vec3d& c, const Vec3d& h) {
  const Vec3d u{(p[0] - c[0]) / h[0], (p[1] - c[1]) / h[1], (p[2] - c[2]) / h[2]};
  const double l = norm(u);
  const double s = std::sqrt(3.0) / (l > 0 ? l : 1.0);
  return {c[0] + s * u[0] * h[0], c[1] + s * u[1] * h[1], c[2] + s * u[2] * h[2]};
}

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3d closest_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3d bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3d cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

mesh::TriMesh to_tri_mesh(const GuardedMesh& g, std::string source) {
  mesh::TriMesh m;
  m.positions.reserve(g.positions().size());
  for (const Vec3d& p : g.positions()) m.positions.push_back(to_vec3f(p));
  m.triangles = g.triangles();
  m.source = std::move(source);
  return m;
}

/// Make the wrapped mesh enclose every point: the wrap's target lies `offset` outside the closest
/// surface point, but a triangle can still cut through a structure between its vertices (a thin
/// ridge, a concave region the paper bridges). Where a point is outside, the vertices of the paper
/// face nearest to it are pushed further out along their normals (guarded like every move) until
/// the point lies `margin` inside; repeated until the winding-number test finds every point inside.
Status enclose(GuardedMesh& g, const std::vector<mesh::Vec3f>& points, double margin, const std::string& what) {
  const auto& tris = g.triangles();
  // Pushing vertices out rarely uncovers a point that was inside, so the rounds re-test only the
  // points outside so far; a full test of every point closes each batch of rounds.
  std::vector<mesh::Vec3f> candidates = points;
  bool full = true;
  for (int round = 0;; ++round) {
    const mesh::TriMesh current = to_tri_mesh(g, what);
    std::vector<mesh::Vec3f> outside;
    for (const std::size_t i : points_outside(current, candidates)) outside.push_back(candidates[i]);
    if (outside.empty()) {
      if (full) return ok();
      candidates = points;  // verify everything before saying so
      full = true;
      continue;
    }
    if (round >= kEncloseRounds) {
      const auto& p = outside.front();
      return fail(
          fmt::format("failed to make the {} enclose the structures: {} structure vertices stay outside "
                      "after {} rounds of pushing it out, e.g. ({:.2f}, {:.2f}, {:.2f}) mm",
                      what, outside.size(), kEncloseRounds, p[0], p[1], p[2]));
    }
    std::vector<double> push(g.positions().size(), 0.0);
    std::vector<Vec3d> normals(g.positions().size());
    for (std::uint32_t v = 0; v < normals.size(); ++v) normals[v] = g.vertex_normal(v);
    // Thousands of outside points mostly ask for the same pushes: a regular sample of them is
    // enough per round (the next round sees whichever are still outside).
    const std::size_t stride = 1 + outside.size() / kPushSample;
    for (std::size_t i = 0; i < outside.size(); i += stride) {
      const Vec3d s = to_vec3d(outside[i]);
      std::size_t best = 0;
      double best_d2 = 1e300;
      for (std::size_t f = 0; f < tris.size(); ++f) {
        const auto& t = tris[f];
        const Vec3d q = closest_on_triangle(s, g.positions()[t[0]], g.positions()[t[1]], g.positions()[t[2]]);
        const double d2 = dot(s - q, s - q);
        if (d2 < best_d2) best_d2 = d2, best = f;
      }
      for (const std::uint32_t v : tris[best])
        push[v] = std::max(push[v], std::max(0.0, dot(s - g.positions()[v], normals[v])) + margin);
    }
    bool moved = false;
    for (std::uint32_t v = 0; v < push.size(); ++v)
      if (push[v] > 0) moved = g.try_move(v, g.positions()[v] + push[v] * normals[v]) > 0 || moved;
    if (!moved)
      return fail(
          fmt::format("failed to make the {} enclose the structures: {} structure vertices are outside and "
                      "no vertex can move out without folding the paper",
                      what, outside.size()));
    candidates = std::move(outside);
    full = false;
  }
}

/// One wrap onto a surface, then enclosure of its points. When the local pushes cannot enclose every
/// point (a sharp corner under a large face: pushing one more vertex out would break the angle or
/// fold guard), the wrap is redone from the same start with a larger offset: the further out the
/// paper, the rounder the surface it settles on and the less its faces cut corners.
Status wrap_onto(GuardedMesh& g, const ClosestFn& closest, const std::vector<mesh::Vec3f>& points,
                 const PaperMeshOptions& options, const std::string& what) {
  const GuardedMesh start = g;
  Status last = ok();
  double offset = options.offset_mm;
  // Grid cells about as large as the faces will be on the structures (finer than at the start).
  double edges = 0;
  for (const auto& t : start.triangles()) edges += norm(start.positions()[t[0]] - start.positions()[t[1]]);
  const double cell = std::max(0.5 * edges / static_cast<double>(start.triangles().size()), 1e-3);
  for (int attempt = 0; attempt < kWrapAttempts; ++attempt) {
    g = start;
    g.avoid_self_intersection(cell);
    WrapOptions w;
    w.offset_mm = offset;
    w.min_angle_deg = options.min_angle_deg;
    w.max_fold_deg = kMaxFoldDeg;
    shrink_wrap(g, closest, w);
    last = enclose(g, points, std::max(0.5 * offset, 0.1), what);
    if (last) return ok();
    offset = 1.5 * offset + 1.0;
  }
  return last.error().context("failed to wrap the " + what);
}

std::vector<mesh::Vec3f> vertices_of(const std::vector<const mesh::TriMesh*>& meshes) {
  std::vector<mesh::Vec3f> out;
  for (const auto* m : meshes) out.insert(out.end(), m->positions.begin(), m->positions.end());
  return out;
}

}  // namespace

int paper_triangle_count(int target_triangles) { return target_triangles + (target_triangles % 2); }

Result<PaperMeshes> make_paper_meshes(const std::vector<std::vector<const mesh::TriMesh*>>& layers,
                                      const PaperMeshOptions& options) {
  AE_TRY(check_options(options), "failed to make the paper mesh");
  if (layers.empty()) return fail(ErrorKind::invalid_input, "failed to make the paper mesh: the scene has no layer");

  // One closest-point index per layer: the wrapped meshes use one each, the paper the nearest of all.
  mesh::Box3 box;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    if (layers[l].empty())
      return fail(ErrorKind::invalid_input, fmt::format("failed to make the paper mesh: layer {} has no mesh", l + 1));
    for (const auto* m : layers[l])
      if (m != nullptr) box.add(mesh::bounds(*m));
  }
  // One closest-point index per layer (built in parallel): the wrapped meshes use one each, the
  // paper the nearest of all.
  std::vector<std::optional<SurfaceIndex>> built(layers.size());
  AE_TRY(parallel::parallel_for_status(layers.size(),
                                       [&](std::size_t l) -> Status {
                                         auto index = SurfaceIndex::build(layers[l], fmt::format("layer {}", l + 1));
                                         if (!index) return index.error();
                                         built[l] = std::move(index).value();
                                         return ok();
                                       }),
         "failed to make the paper mesh");
  std::vector<SurfaceIndex> indices;
  for (auto& b : built) indices.push_back(std::move(*b));

  // The box, grown so the wrap starts clear of everything; then subdivided to the first level with
  // at least the target count.
  const Vec3d lo0 = to_vec3d(box.min), hi0 = to_vec3d(box.max);
  const double grow = 0.05 * norm(hi0 - lo0) + options.offset_mm + 1.0;
  const Vec3d lo = lo0 - grow * Vec3d{1, 1, 1}, hi = hi0 + grow * Vec3d{1, 1, 1};
  const mesh::TriMesh cube = box_mesh(lo, hi);
  std::vector<Vec3d> positions;
  for (const auto& p : cube.positions) positions.push_back(to_vec3d(p));
  std::vector<mesh::Triangle> triangles = cube.triangles;
  const int want = paper_triangle_count(options.target_triangles);
  while (static_cast<int>(triangles.size()) < want) subdivide(positions, triangles);

  // Round the box onto the ellipsoid through its corners (it contains the box): a smooth start where
  // the decimater's quadrics mean something (on a flat box face every collapse costs nothing) and the
  // relaxation can even the triangles out.
  const Vec3d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  for (Vec3d& p : positions) p = onto_ellipsoid(p, centre, half);
  if (static_cast<int>(triangles.size()) > want) {
    mesh::TriMesh start;
    for (const Vec3d& p : positions) start.positions.push_back(to_vec3f(p));
    start.triangles = triangles;
    start.source = "paper";
    auto reduced = mesh::decimate(start, {static_cast<std::size_t>(want), std::nullopt});
    if (!reduced) return reduced.error().context("failed to make the paper mesh");
    if (static_cast<int>(reduced->triangles.size()) != want)
      return fail(fmt::format("failed to make the paper mesh: decimation reached {} triangles, not {}",
                              reduced->triangles.size(), want));
    positions.clear();
    for (const auto& p : reduced->positions) positions.push_back(to_vec3d(p));
    triangles = reduced->triangles;
  }

  // Even the triangles out on the ellipsoid before wrapping (decimation leaves uneven ones).
  GuardedMesh paper{positions, triangles, options.min_angle_deg, kMaxFoldDeg};
  {
    WrapOptions w;
    w.attraction = 1.0;
    w.iterations = 30;
    w.min_angle_deg = options.min_angle_deg;
    w.max_fold_deg = kMaxFoldDeg;
    shrink_wrap(
        paper, [&](const Vec3d& p, const Vec3d*) { return onto_ellipsoid(p, centre, half); }, w);
  }

  // The paper: onto the union of the structures (the nearest of the layers' closest points).
  // Each index searches only nearer than the best answer so far (the previous sweep's, then the
  // previous layer's), so most of the trees are left after a few boxes.
  const ClosestFn union_closest = [&](const Vec3d& p, const Vec3d* hint) {
    ClosestHit best = hint != nullptr ? indices.front().closest(p, *hint) : indices.front().closest(p);
    for (std::size_t l = 1; l < indices.size(); ++l) best = indices[l].closest(p, best.point);
    return best.point;
  };
  std::vector<mesh::Vec3f> all_points;
  for (const auto& layer : layers) {
    const auto v = vertices_of(layer);
    all_points.insert(all_points.end(), v.begin(), v.end());
  }
  AE_TRY(wrap_onto(paper, union_closest, all_points, options, "paper mesh"), "failed to make the paper mesh");

  PaperMeshes out;
  out.paper = to_tri_mesh(paper, "paper");
  out.min_angle_deg = min_angle_deg(paper.positions(), paper.triangles());
  if (out.min_angle_deg < options.min_angle_deg)
    return fail(
        fmt::format("failed to make the paper mesh: its smallest angle is {:.1f} degrees, below the guard of "
                    "{:.1f} (try another triangle count or a smaller guard)",
                    out.min_angle_deg, options.min_angle_deg));

  // Each layer alone, from the paper's positions (so triangle f of a wrapped mesh lies under paper
  // triangle f) with the same connectivity.
  out.wrapped.resize(layers.size());
  AE_TRY(parallel::parallel_for_status(
             layers.size(),
             [&](std::size_t l) -> Status {
               const std::string name = fmt::format("wrapped mesh of layer {}", l + 1);
               GuardedMesh g{paper.positions(), paper.triangles(), options.min_angle_deg, kMaxFoldDeg};
               const SurfaceIndex& index = indices[l];
               Status st = wrap_onto(
                   g,
                   [&](const Vec3d& p, const Vec3d* hint) {
                     return (hint != nullptr ? index.closest(p, *hint) : index.closest(p)).point;
                   },
                   vertices_of(layers[l]), options, name);
               if (!st) return st;
               out.wrapped[l] = to_tri_mesh(g, name);
               return ok();
             }),
         "failed to make the paper mesh");
  return out;
}

}  // namespace ae::papercraft
