// SPDX-License-Identifier: GPL-2.0-or-later
// Topology and geometry report of a triangle mesh: is it closed, manifold and outward-oriented?
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::mesh {

struct MeshReport {
  std::size_t vertices = 0;              // positions used by at least one triangle
  std::size_t triangles = 0;
  std::size_t boundary_edges = 0;        // edges with one triangle
  std::size_t nonmanifold_edges = 0;     // edges with three or more triangles
  std::size_t degenerate_triangles = 0;  // see is_degenerate (remove_degenerate.h)
  std::size_t inconsistent_edges = 0;    // two-triangle edges traversed in the same direction twice
  std::size_t components = 0;            // connected through shared vertices
  bool closed = false;                   // at least one triangle and no boundary edge
  bool manifold = false;                 // no edge with more than two triangles
  bool oriented = false;                 // consistent winding, and volume > 0 when closed
  double area_mm2 = 0.0;
  double volume_mm3 = 0.0;               // signed (divergence theorem); meaningful when closed
};

/// Measure a mesh. Indices must be in range (readers guarantee it).
/// @param[in] mesh  #V positions in mm, #F triangles (CCW seen from outside)
/// @return the report; edges are counted once per unordered vertex pair
[[nodiscard]] MeshReport check(const TriMesh& mesh);

/// The connected pieces of a mesh (triangles joined through shared vertices).
/// @param[in] mesh  #V positions, #F triangles (indices in range)
/// @return #V labels: two vertices have the same label when a chain of triangles joins them; the
///         label is the index of one vertex of the piece (a vertex no triangle uses is its own)
[[nodiscard]] std::vector<std::uint32_t> piece_labels(const TriMesh& mesh);

/// One line for logs, e.g. "1200 vertices, 2396 triangles, closed, manifold, oriented,
/// 1 component, area 5432.1 mm², volume 12345.6 mm³".
[[nodiscard]] std::string describe(const MeshReport& report);

}  // namespace ae::mesh
