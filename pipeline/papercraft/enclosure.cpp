// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/enclosure.h"

#include <algorithm>
#include <cmath>

namespace ae::papercraft {
namespace {

/// Sign of the 2D orientation of (a, b, p), with p perturbed by (ε, ε²) when it is exactly on the
/// line: then the sign of the first non-zero perturbation term decides, the same for every
/// triangle sharing the edge, so a ray through an edge counts exactly once. With float inputs the
/// differences and products are exact in double, so the sign of the unperturbed term is exact too.
int orient_perturbed(double ax, double ay, double bx, double by, double px, double py) {
  const double det = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
  if (det > 0) return 1;
  if (det < 0) return -1;
  if (by != ay) return by < ay ? 1 : -1;  // ε term: −(by − ay)
  if (bx != ax) return bx > ax ? 1 : -1;  // ε² term: (bx − ax)
  return 0;
}

}  // namespace

InsideTest::InsideTest(const mesh::TriMesh& closed) : mesh_{closed}, box_{mesh::bounds(closed)} {
  cells_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(closed.triangles.size()))));
  grid_.resize(static_cast<std::size_t>(cells_) * static_cast<std::size_t>(cells_));
  for (std::size_t f = 0; f < closed.triangles.size(); ++f) {
    const auto& t = closed.triangles[f];
    mesh::Box3 b;
    for (const auto i : t) b.add(closed.positions[i]);
    for (int y = cell(b.min[1], 1); y <= cell(b.max[1], 1); ++y)
      for (int x = cell(b.min[0], 0); x <= cell(b.max[0], 0); ++x)
        grid_[static_cast<std::size_t>(y * cells_ + x)].push_back(f);
  }
}

int InsideTest::cell(float v, int axis) const {
  const double extent = static_cast<double>(box_.max[axis]) - box_.min[axis];
  if (!(extent > 0)) return 0;
  const int c = static_cast<int>((v - box_.min[axis]) / extent * cells_);
  return std::clamp(c, 0, cells_ - 1);
}

int InsideTest::winding_number(const mesh::Vec3f& p) const {
  if (box_.empty() || p[0] < box_.min[0] || p[0] > box_.max[0] || p[1] < box_.min[1] || p[1] > box_.max[1] ||
      p[2] > box_.max[2])
    return 0;
  const double px = p[0], py = p[1], pz = p[2];
  int winding = 0;
  for (const std::size_t f : grid_[static_cast<std::size_t>(cell(p[1], 1) * cells_ + cell(p[0], 0))]) {
    const auto& t = mesh_.triangles[f];
    const auto& a = mesh_.positions[t[0]];
    const auto& b = mesh_.positions[t[1]];
    const auto& c = mesh_.positions[t[2]];
    const int s0 = orient_perturbed(a[0], a[1], b[0], b[1], px, py);
    const int s1 = orient_perturbed(b[0], b[1], c[0], c[1], px, py);
    const int s2 = orient_perturbed(c[0], c[1], a[0], a[1], px, py);
    if (s0 == 0 || s0 != s1 || s1 != s2) continue;  // the (perturbed) ray misses this triangle
    // Above p? The sign of det[a−p, b−p, c−p] is the projected orientation when the plane is above.
    const double ax = a[0] - px, ay = a[1] - py, az = a[2] - pz;
    const double bx = b[0] - px, by = b[1] - py, bz = b[2] - pz;
    const double cx = c[0] - px, cy = c[1] - py, cz = c[2] - pz;
    const double det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    if (det * s0 > 0) winding += s0;  // leaving through an upward face counts +1, entering −1
  }
  return winding;
}

std::vector<std::size_t> points_outside(const mesh::TriMesh& closed, const std::vector<mesh::Vec3f>& points) {
  const InsideTest test{closed};
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (test.winding_number(points[i]) == 0) out.push_back(i);
  return out;
}

}  // namespace ae::papercraft
