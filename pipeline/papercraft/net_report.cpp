// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/net_report.h"

namespace ae::papercraft {

NetReport net_counts(const Net& net) {
  NetReport r;
  r.sheet = net.sheet.name;
  r.sheet_width_mm = net.sheet.width_mm;
  r.sheet_height_mm = net.sheet.height_mm;
  r.margin_mm = net.sheet.margin_mm;
  r.faces = static_cast<int>(net.corners.size());
  r.pieces = static_cast<int>(net.pieces.size());
  r.pages = net.pages;
  r.tabs = static_cast<int>(net.tabs.size());
  for (const NetEdge& e : net.edges) {
    switch (e.kind) {
      case EdgeKind::cut: ++r.cut_edges; break;
      case EdgeKind::mountain: ++r.mountain_folds; break;
      case EdgeKind::valley: ++r.valley_folds; break;
      case EdgeKind::flat: ++r.flat_folds; break;
    }
  }
  return r;
}

nlohmann::json net_report_json(const NetReport& r) {
  const auto or_null = [](const auto& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  return {
      {"mesh", r.mesh},
      {"sheet",
       {{"name", r.sheet},
        {"width_mm", r.sheet_width_mm},
        {"height_mm", r.sheet_height_mm},
        {"margin_mm", r.margin_mm}}},
      {"tab_mm", r.tab_mm},
      {"scale", r.scale},
      {"faces", r.faces},
      {"pieces", r.pieces},
      {"pages", r.pages},
      {"cut_edges", r.cut_edges},
      {"tabs", r.tabs},
      {"folds", {{"mountain", r.mountain_folds}, {"valley", r.valley_folds}, {"flat", r.flat_folds}}},
      {"tab_collisions", or_null(r.tab_collisions)},
      {"overlap_area_mm2", or_null(r.overlap_area_mm2)},
      {"max_edge_length_error", or_null(r.max_edge_length_error)},
      {"flattened_triangles", r.flattened_triangles},
      {"seconds", r.seconds},
  };
}

}  // namespace ae::papercraft
