// SPDX-License-Identifier: GPL-2.0-or-later
// The plain triangle mesh value type that the whole pipeline passes around. Readers produce it,
// weld/check/decimate transform it, the renderer and the papercraft stages consume it.
// Positions are in millimetres, in the patient frame (+x right, +y anterior, +z superior).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ae::mesh {

using Vec3f = std::array<float, 3>;
using Triangle = std::array<std::uint32_t, 3>;  // counter-clockwise seen from outside

struct TriMesh {
  std::vector<Vec3f> positions;       // #V, mm
  std::vector<Triangle> triangles;    // #F, indices into positions
  std::string source;                 // file it came from (for error messages and reports)
};

/// Axis-aligned bounds; empty() when no point was added.
struct Box3 {
  Vec3f min{1e30f, 1e30f, 1e30f};
  Vec3f max{-1e30f, -1e30f, -1e30f};
  [[nodiscard]] bool empty() const { return min[0] > max[0]; }
  void add(const Vec3f& p) {
    for (int i = 0; i < 3; ++i) {
      if (p[i] < min[i]) min[i] = p[i];
      if (p[i] > max[i]) max[i] = p[i];
    }
  }
  void add(const Box3& b) {
    if (!b.empty()) { add(b.min); add(b.max); }
  }
};

[[nodiscard]] inline Box3 bounds(const TriMesh& mesh) {
  Box3 box;
  for (const Vec3f& p : mesh.positions) box.add(p);
  return box;
}

}  // namespace ae::mesh
