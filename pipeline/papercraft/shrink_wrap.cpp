// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/shrink_wrap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace ae::papercraft {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint32_t kNone = 0xffffffffu;

double angle_at(const Vec3d& p, const Vec3d& q, const Vec3d& r) {
  const Vec3d u = q - p, w = r - p;
  return std::atan2(norm(cross(u, w)), dot(u, w));
}

using Corners = std::array<Vec3d, 3>;

/// Does segment pq cross the interior of triangle abc? (Moller-Trumbore, strict.)
bool segment_crosses(const Vec3d& p, const Vec3d& q, const Corners& t) {
  const Vec3d d = q - p, e1 = t[1] - t[0], e2 = t[2] - t[0], h = cross(d, e2);
  const double det = dot(e1, h);
  if (std::fabs(det) < 1e-14 * dot(e1, e1) * norm(d) * norm(e2) || det == 0) return false;
  const Vec3d s = p - t[0];
  const double u = dot(s, h) / det;
  if (u <= 0 || u >= 1) return false;
  const Vec3d qq = cross(s, e1);
  const double v = dot(d, qq) / det;
  if (v <= 0 || u + v >= 1) return false;
  const double w = dot(e2, qq) / det;
  return w > 0 && w < 1;
}

/// Two triangles with no shared vertex intersect when an edge of one crosses the other (coplanar
/// overlaps are not seen; the fold and flip guards keep neighbours from getting there).
bool triangles_intersect(const Corners& a, const Corners& b) {
  for (int k = 0; k < 3; ++k)
    if (segment_crosses(a[k], a[(k + 1) % 3], b) || segment_crosses(b[k], b[(k + 1) % 3], a)) return true;
  return false;
}

std::uint64_t cell_key(std::int64_t x, std::int64_t y, std::int64_t z) {
  auto u = [](std::int64_t c) { return static_cast<std::uint64_t>(c + (1 << 20)) & 0x1fffffu; };
  return u(x) | (u(y) << 21) | (u(z) << 42);
}

}  // namespace

double triangle_min_angle_deg(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  if (norm(cross(b - a, c - a)) <= 0) return 0;
  const double m = std::min({angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)});
  return m * 180.0 / kPi;
}

double min_angle_deg(const std::vector<Vec3d>& positions, const std::vector<mesh::Triangle>& triangles) {
  double m = 180;
  for (const auto& t : triangles)
    m = std::min(m, triangle_min_angle_deg(positions[t[0]], positions[t[1]], positions[t[2]]));
  return m;
}

GuardedMesh::GuardedMesh(std::vector<Vec3d> positions, std::vector<mesh::Triangle> triangles, double min_angle_deg,
                         double max_fold_deg)
    : positions_{std::move(positions)},
      triangles_{std::move(triangles)},
      vertex_faces_(positions_.size()),
      vertex_neighbours_(positions_.size()),
      face_neighbours_(triangles_.size(), {kNone, kNone, kNone}),
      min_angle_deg_{min_angle_deg},
      min_fold_cos_{std::cos(max_fold_deg * kPi / 180.0)} {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> half_edges;  // directed edge -> face
  for (std::uint32_t f = 0; f < triangles_.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = triangles_[f][k], b = triangles_[f][(k + 1) % 3];
      vertex_faces_[a].push_back(f);
      vertex_neighbours_[a].push_back(b);
      half_edges[{a, b}] = f;
    }
  for (std::uint32_t f = 0; f < triangles_.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto it = half_edges.find({triangles_[f][(k + 1) % 3], triangles_[f][k]});
      if (it != half_edges.end()) face_neighbours_[f][k] = it->second;
    }
}

Vec3d GuardedMesh::face_cross(std::uint32_t f, std::uint32_t moved, const Vec3d& p) const {
  const mesh::Triangle& t = triangles_[f];
  const Vec3d& a = t[0] == moved ? p : positions_[t[0]];
  const Vec3d& b = t[1] == moved ? p : positions_[t[1]];
  const Vec3d& c = t[2] == moved ? p : positions_[t[2]];
  return cross(b - a, c - a);
}

bool GuardedMesh::acceptable(std::uint32_t v, const Vec3d& p) const {
  for (const std::uint32_t f : vertex_faces_[v]) {
    const mesh::Triangle& t = triangles_[f];
    const Vec3d before = face_cross(f, kNone, p);
    const Vec3d after = face_cross(f, v, p);
    if (dot(before, after) <= 0) return false;  // flipped (or no area any more)
    auto corner = [&](int k) { return t[k] == v ? p : positions_[t[k]]; };
    const double angle_after = triangle_min_angle_deg(corner(0), corner(1), corner(2));
    if (angle_after < min_angle_deg_) {
      const double angle_before = triangle_min_angle_deg(positions_[t[0]], positions_[t[1]], positions_[t[2]]);
      if (angle_after < angle_before) return false;  // below the guard and getting worse
    }
    const double la = norm(after), lb = norm(before);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t g = face_neighbours_[f][k];
      if (g == kNone) continue;
      const Vec3d ga = face_cross(g, v, p), gb = face_cross(g, kNone, p);
      const double cos_after = dot(after, ga) / (la * norm(ga));
      if (cos_after < min_fold_cos_) {
        const double cos_before = dot(before, gb) / (lb * norm(gb));
        if (!(cos_after >= cos_before)) return false;  // folding further past the limit
      }
    }
  }
  return true;
}

std::array<std::int64_t, 6> GuardedMesh::face_cells(std::uint32_t f, std::uint32_t moved, const Vec3d& p) const {
  std::array<std::int64_t, 6> r{};
  for (int axis = 0; axis < 3; ++axis) {
    double lo = 1e300, hi = -1e300;
    for (const std::uint32_t i : triangles_[f]) {
      const double c = (i == moved ? p : positions_[i])[axis];
      lo = std::min(lo, c), hi = std::max(hi, c);
    }
    r[axis] = static_cast<std::int64_t>(std::floor(lo / cell_mm_));
    r[3 + axis] = static_cast<std::int64_t>(std::floor(hi / cell_mm_));
  }
  return r;
}

void GuardedMesh::grid_insert(std::uint32_t f, bool insert) {
  const auto c = face_cells(f, kNone, {});
  for (std::int64_t x = c[0]; x <= c[3]; ++x)
    for (std::int64_t y = c[1]; y <= c[4]; ++y)
      for (std::int64_t z = c[2]; z <= c[5]; ++z) {
        auto& cell = grid_[cell_key(x, y, z)];
        if (insert)
          cell.push_back(f);
        else
          cell.erase(std::find(cell.begin(), cell.end(), f));
      }
}

void GuardedMesh::avoid_self_intersection(double cell_mm) {
  grid_.clear();
  cell_mm_ = cell_mm;
  if (!(cell_mm_ > 0)) return;
  for (std::uint32_t f = 0; f < triangles_.size(); ++f) grid_insert(f, true);
}

bool GuardedMesh::creates_intersection(std::uint32_t v, const Vec3d& p) const {
  auto corners = [&](std::uint32_t f, std::uint32_t moved) {
    Corners c;
    for (int k = 0; k < 3; ++k) c[k] = triangles_[f][k] == moved ? p : positions_[triangles_[f][k]];
    return c;
  };
  auto box_of = [](const Corners& c) {
    std::array<double, 6> b{};
    for (int a = 0; a < 3; ++a) {
      b[a] = std::min({c[0][a], c[1][a], c[2][a]});
      b[3 + a] = std::max({c[0][a], c[1][a], c[2][a]});
    }
    return b;
  };
  if (mark_.size() != triangles_.size()) mark_.assign(triangles_.size(), 0);
  for (const std::uint32_t f : vertex_faces_[v]) {
    const Corners after = corners(f, v);
    const auto fb = box_of(after);
    const auto c = face_cells(f, v, p);
    if ((c[3] - c[0] + 1) * (c[4] - c[1] + 1) * (c[5] - c[2] + 1) > 4096) return true;  // a huge jump: refuse
    if (++stamp_ == 0) std::fill(mark_.begin(), mark_.end(), 0), stamp_ = 1;
    const auto& tf = triangles_[f];
    for (std::int64_t x = c[0]; x <= c[3]; ++x)
      for (std::int64_t y = c[1]; y <= c[4]; ++y)
        for (std::int64_t z = c[2]; z <= c[5]; ++z) {
          const auto it = grid_.find(cell_key(x, y, z));
          if (it == grid_.end()) continue;
          for (const std::uint32_t g : it->second) {
            if (mark_[g] == stamp_) continue;
            mark_[g] = stamp_;
            const auto& tg = triangles_[g];
            if (tg[0] == tf[0] || tg[0] == tf[1] || tg[0] == tf[2] || tg[1] == tf[0] || tg[1] == tf[1] ||
                tg[1] == tf[2] || tg[2] == tf[0] || tg[2] == tf[1] || tg[2] == tf[2])
              continue;  // shares a vertex (every other face around v does)
            const Corners other = corners(g, kNone);
            const auto gb = box_of(other);
            if (fb[0] > gb[3] || gb[0] > fb[3] || fb[1] > gb[4] || gb[1] > fb[4] || fb[2] > gb[5] || gb[2] > fb[5])
              continue;
            if (triangles_intersect(after, other) && !triangles_intersect(corners(f, kNone), other)) return true;
          }
        }
  }
  return false;
}

double GuardedMesh::try_move(std::uint32_t v, const Vec3d& to) {
  const Vec3d from = positions_[v];
  const Vec3d step = to - from;
  for (double s = 1.0; s >= 0.125; s *= 0.5) {
    const Vec3d p = from + s * step;
    if (acceptable(v, p) && (cell_mm_ <= 0 || !creates_intersection(v, p))) {
      if (cell_mm_ > 0)
        for (const std::uint32_t f : vertex_faces_[v]) grid_insert(f, false);
      positions_[v] = p;
      if (cell_mm_ > 0)
        for (const std::uint32_t f : vertex_faces_[v]) grid_insert(f, true);
      return s;
    }
  }
  return 0;
}

Vec3d GuardedMesh::vertex_normal(std::uint32_t v) const {
  Vec3d n{0, 0, 0};
  for (const std::uint32_t f : vertex_faces_[v]) n = n + face_cross(f, kNone, {});  // |cross| = 2·area
  const double l = norm(n);
  return l > 0 ? (1.0 / l) * n : Vec3d{0, 0, 0};
}

Vec3d GuardedMesh::neighbour_centroid(std::uint32_t v) const {
  Vec3d c{0, 0, 0};
  for (const std::uint32_t w : vertex_neighbours_[v]) c = c + positions_[w];
  return vertex_neighbours_[v].empty() ? positions_[v] : (1.0 / static_cast<double>(vertex_neighbours_[v].size())) * c;
}

int shrink_wrap(GuardedMesh& mesh, const ClosestFn& closest, const WrapOptions& options) {
  const auto n = static_cast<std::uint32_t>(mesh.positions().size());
  int sweep = 0;
  std::vector<Vec3d> hints(n);
  while (sweep < options.iterations) {
    ++sweep;
    double largest = 0;
    for (std::uint32_t v = 0; v < n; ++v) {
      const Vec3d p = mesh.positions()[v];
      const Vec3d q = closest(p, sweep > 1 ? &hints[v] : nullptr);
      hints[v] = q;
      const Vec3d normal = mesh.vertex_normal(v);
      const Vec3d away = p - q;
      const double d = norm(away);
      // Outside direction: from the surface to the vertex; the vertex normal when on the surface.
      const Vec3d out = d > 1e-9 ? (1.0 / d) * away : normal;
      const Vec3d target = q + options.offset_mm * out;
      // Relaxation: towards the neighbours' centroid, within the tangent plane only, so it evens
      // the triangles out without pulling the vertex off the surface it is settling on.
      const Vec3d lap = mesh.neighbour_centroid(v) - p;
      const Vec3d tangential = lap - dot(lap, normal) * normal;
      const Vec3d to = p + options.attraction * (target - p) + options.relaxation * tangential;
      const double s = mesh.try_move(v, to);
      largest = std::max(largest, s * norm(to - p));
    }
    if (largest < options.tolerance_mm) break;
  }
  return sweep;
}

}  // namespace ae::papercraft
