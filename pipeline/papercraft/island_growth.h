// SPDX-License-Identifier: GPL-2.0-or-later
// Island growing (internal to the unfolder): every face starts as its own island; edges are visited in
// the given order and each joins its two islands by moving the smaller rigidly onto the larger, kept
// only when the merged island overlaps nowhere (faces and tabs, exact predicates over a uniform-grid
// broad phase), still fits the printable area, and every cut edge it closes inside the island gets a
// tab. Then every remaining cut edge gets its tab; edges whose tab fits nowhere are returned, so the
// caller grows again with those edges cut and their tabs reserved from the start.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "pipeline/papercraft/net.h"
#include "pipeline/papercraft/tabs.h"
#include "pipeline/papercraft/topology.h"

namespace ae::papercraft {

struct GrowthInput {
  const MeshTopology* topology = nullptr;
  const std::vector<std::array<std::uint32_t, 3>>* triangles = nullptr;  // the paper mesh's triangles
  std::vector<std::array<Vec2d, 3>> canonical;  // per face: its triangle from the 3D edge lengths
  double fit_width = 0, fit_height = 0;         // printable area less the tab height on each side
  double tab_mm = 5;
  double cell_mm = 1;  // broad-phase grid cell
};

struct PlacedTab {
  std::uint32_t edge = 0, face = 0;
  std::uint8_t side = 0;  // the face's side carrying it
  TabShape shape;
  std::array<Vec2d, 4> polygon{};
};

struct Growth {
  std::vector<std::array<Vec2d, 3>> corners;  // per face, in its island's frame
  std::vector<std::uint32_t> island;          // per face: island id
  std::vector<std::uint8_t> joined;           // per edge: 1 = fold (both faces in one island, glued)
  std::vector<PlacedTab> tabs;
  std::vector<std::uint32_t> failed_edges;  // cut edges left without a tab
  std::size_t islands = 0;
  std::size_t largest = 0;  // faces in the largest island
};

/// One growth pass. `forced`: (edge, face) pairs that stay cut, with their tab reserved on that face.
Growth grow_islands(const GrowthInput& input, const std::vector<std::uint32_t>& edge_order,
                    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& forced);

/// grow_islands() until every cut edge has its tab (each round forces the failed edges).
Growth grow_with_tabs(const GrowthInput& input, const std::vector<std::uint32_t>& edge_order);

}  // namespace ae::papercraft
