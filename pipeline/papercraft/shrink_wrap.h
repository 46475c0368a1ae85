// SPDX-License-Identifier: GPL-2.0-or-later
// Shrink-wrap a closed triangle mesh onto a surface without changing its connectivity: each vertex
// moves (damped) towards the point at `offset` outside its closest surface point, a tangential
// Laplacian relaxation keeps the triangles well shaped, and every single vertex move is guarded
// (no flipped face, no fold sharper than a limit, no triangle falling below the minimum angle),
// backing off to a shorter move or none. Pure geometry: the surface comes in as a function.
#pragma once

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/vec3.h"

namespace ae::papercraft {

/// A closed mesh whose vertices move only through guarded steps.
class GuardedMesh {
 public:
  /// @param[in] positions      start positions (a closed, oriented, edge-manifold mesh)
  /// @param[in] triangles      faces, counter-clockwise from outside
  /// @param[in] min_angle_deg  no move may leave a triangle below this angle (or below its angle
  ///                           before the move, when it was already smaller: it may only improve)
  /// @param[in] max_fold_deg   no move may fold two neighbouring faces further than this (angle
  ///                           between their normals), unless it makes that fold flatter
  GuardedMesh(std::vector<Vec3d> positions, std::vector<mesh::Triangle> triangles, double min_angle_deg,
              double max_fold_deg);

  /// Also refuse moves that make a face pass through another face sharing no vertex with it (the
  /// paper could not be folded). Faces are binned on a uniform grid of `cell_mm` cubes, kept up to date.
  void avoid_self_intersection(double cell_mm);

  /// Move vertex v towards `to`: the whole way if the guards allow, else 1/2, 1/4, 1/8 of it, else not.
  /// @return the fraction of the move made (0 when rejected)
  double try_move(std::uint32_t v, const Vec3d& to);

  /// Area-weighted vertex normal (unit; zero if the faces around v have no area).
  [[nodiscard]] Vec3d vertex_normal(std::uint32_t v) const;
  /// Mean of the neighbouring vertices.
  [[nodiscard]] Vec3d neighbour_centroid(std::uint32_t v) const;
  [[nodiscard]] const std::vector<Vec3d>& positions() const { return positions_; }
  [[nodiscard]] const std::vector<mesh::Triangle>& triangles() const { return triangles_; }

 private:
  [[nodiscard]] bool acceptable(std::uint32_t v, const Vec3d& p) const;
  [[nodiscard]] Vec3d face_cross(std::uint32_t f, std::uint32_t moved, const Vec3d& p) const;
  [[nodiscard]] bool creates_intersection(std::uint32_t v, const Vec3d& p) const;
  [[nodiscard]] std::array<std::int64_t, 6> face_cells(std::uint32_t f, std::uint32_t moved, const Vec3d& p) const;
  void grid_insert(std::uint32_t f, bool insert);

  std::vector<Vec3d> positions_;
  std::vector<mesh::Triangle> triangles_;
  std::vector<std::vector<std::uint32_t>> vertex_faces_;       // faces around each vertex
  std::vector<std::vector<std::uint32_t>> vertex_neighbours_;  // one-ring vertices
  std::vector<std::array<std::uint32_t, 3>> face_neighbours_;  // face across edge (t[k], t[k+1])
  double min_angle_deg_;
  double min_fold_cos_;
  double cell_mm_ = 0;                                                  // > 0: the self-intersection guard is on
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid_;  // cell key -> faces touching it
  mutable std::vector<std::uint32_t> mark_;  // per face: the stamp of the last check that saw it
  mutable std::uint32_t stamp_ = 0;
};

struct WrapOptions {
  double offset_mm = 0;        // stop this far outside the surface
  double min_angle_deg = 15;   // guard, see GuardedMesh
  double max_fold_deg = 150;   // guard, see GuardedMesh
  int iterations = 80;         // most sweeps over all vertices
  double attraction = 0.5;     // fraction of the way to the target per sweep (damping)
  double relaxation = 0.5;     // weight of the tangential Laplacian per sweep
  double tolerance_mm = 0.02;  // stop when no vertex moved further than this in a sweep
};

/// The surface to wrap onto: its closest point to a query point. `hint`, when not null, is this
/// vertex's answer of the sweep before (a point on the surface near the answer, to speed it up).
using ClosestFn = std::function<Vec3d(const Vec3d& p, const Vec3d* hint)>;

/// Shrink-wrap the mesh in place (vertices in index order each sweep, so the result is deterministic).
/// The target of a vertex p with closest surface point q is q + offset·(p − q)/|p − q|: the wrap
/// settles at distance `offset` from the surface, outside as long as the vertices start outside.
/// @return the number of sweeps made
int shrink_wrap(GuardedMesh& mesh, const ClosestFn& closest, const WrapOptions& options);

/// Smallest interior angle of any triangle, degrees (180 for no triangles).
[[nodiscard]] double min_angle_deg(const std::vector<Vec3d>& positions, const std::vector<mesh::Triangle>& triangles);
/// Smallest interior angle of one triangle, degrees (0 when degenerate).
[[nodiscard]] double triangle_min_angle_deg(const Vec3d& a, const Vec3d& b, const Vec3d& c);

}  // namespace ae::papercraft
