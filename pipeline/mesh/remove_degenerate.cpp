// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/remove_degenerate.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace ae::mesh {

bool is_degenerate(const TriMesh& mesh, const Triangle& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3f& a = mesh.positions[t[0]];
  const Vec3f& b = mesh.positions[t[1]];
  const Vec3f& c = mesh.positions[t[2]];
  double e1[3], e2[3], e3[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = double{b[i]} - a[i];
    e2[i] = double{c[i]} - a[i];
    e3[i] = double{c[i]} - b[i];
  }
  const double cx = e1[1] * e2[2] - e1[2] * e2[1];
  const double cy = e1[2] * e2[0] - e1[0] * e2[2];
  const double cz = e1[0] * e2[1] - e1[1] * e2[0];
  const double cross2 = cx * cx + cy * cy + cz * cz;
  auto len2 = [](const double* e) { return e[0] * e[0] + e[1] * e[1] + e[2] * e[2]; };
  const double longest2 = std::max({len2(e1), len2(e2), len2(e3)});
  // |cross| <= 1e-12 * longest^2, squared on both sides.
  return cross2 <= 1e-24 * longest2 * longest2;
}

TriMesh remove_degenerate(const TriMesh& mesh, std::size_t* removed_count) {
  TriMesh out;
  out.source = mesh.source;
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> remap(mesh.positions.size(), kNone);
  std::size_t removed = 0;
  out.triangles.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    if (is_degenerate(mesh, t)) {
      ++removed;
      continue;
    }
    out.triangles.push_back(t);
    for (const std::uint32_t v : t) remap[v] = 0;
  }
  if (removed == 0) {
    out.positions = mesh.positions;
    out.triangles = mesh.triangles;
  } else {
    for (std::size_t v = 0; v < remap.size(); ++v) {
      if (remap[v] == kNone) continue;
      remap[v] = static_cast<std::uint32_t>(out.positions.size());
      out.positions.push_back(mesh.positions[v]);
    }
    for (Triangle& t : out.triangles)
      for (std::uint32_t& v : t) v = remap[v];
  }
  if (removed_count != nullptr) *removed_count = removed;
  return out;
}

}  // namespace ae::mesh
