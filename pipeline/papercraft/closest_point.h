// SPDX-License-Identifier: GPL-2.0-or-later
// Exact closest points on a set of triangle meshes (one structure), through CGAL's AABB tree.
// This is the only papercraft file that includes CGAL (closest_point.cpp), so its long compile
// stays in one translation unit.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/vec3.h"

namespace ae::papercraft {

/// The closest point and its squared distance.
struct ClosestHit {
  Vec3d point{};
  double squared_distance = 0;
};

/// A spatial index over the triangles of some meshes, answering "which point of their surface is
/// closest to p" exactly (point-triangle distance, not nearest vertex).
class SurfaceIndex {
 public:
  /// Build over every triangle of `meshes` (zero-area triangles are skipped: they add no surface).
  /// @param[in] meshes  the meshes (not kept: the index copies the triangles)
  /// @param[in] name    what they are, for messages ("layer 2")
  /// @return the index, or an error when a mesh is null, an index is out of range, a coordinate is
  ///         not finite, or no triangle with area is left
  [[nodiscard]] static Result<SurfaceIndex> build(const std::vector<const mesh::TriMesh*>& meshes,
                                                  const std::string& name);

  SurfaceIndex(SurfaceIndex&&) noexcept;
  SurfaceIndex& operator=(SurfaceIndex&&) noexcept;
  ~SurfaceIndex();

  /// The closest surface point to p (p finite).
  [[nodiscard]] ClosestHit closest(const Vec3d& p) const;
  /// The same, searching only nearer than `hint` (any point, e.g. last sweep's answer or another
  /// index's): much faster when the hint is close; returns the hint when nothing here is nearer.
  [[nodiscard]] ClosestHit closest(const Vec3d& p, const Vec3d& hint) const;
  /// Triangles indexed.
  [[nodiscard]] std::size_t size() const;

 private:
  struct Impl;
  explicit SurfaceIndex(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ae::papercraft
