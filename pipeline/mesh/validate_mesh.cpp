// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/validate_mesh.h"

#include <fmt/format.h>

#include <cmath>

namespace ae::mesh {

Status validate_mesh(const TriMesh& mesh) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3f& p = mesh.positions[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return fail(fmt::format("vertex {} has a non-finite coordinate ({}, {}, {})", i, p[0], p[1], p[2]));
  }
  if (mesh.triangles.empty()) return fail("no triangles");
  const std::size_t n = mesh.positions.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const std::uint32_t v : mesh.triangles[t]) {
      if (v >= n)
        return fail(fmt::format("triangle {} references vertex {} but there are {} vertices", t, v, n));
    }
  }
  return ok();
}

}  // namespace ae::mesh
