// SPDX-License-Identifier: GPL-2.0-or-later
// report.json of an unfold (or papercraft) run: the net's counts and the checker's figures.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

/// The figures of report.json. Counts come from the net (net_counts); the measured figures from
/// the caller (the net checker); a figure not measured stays nullopt and is written as null.
struct NetReport {
  std::string mesh;  // the input's name, for the reader
  std::string sheet;
  double sheet_width_mm = 0, sheet_height_mm = 0, margin_mm = 0;
  double tab_mm = 0;
  double scale = 1;
  int faces = 0, pieces = 0, pages = 0, cut_edges = 0, tabs = 0;
  int mountain_folds = 0, valley_folds = 0, flat_folds = 0;
  std::optional<int> tab_collisions;
  std::optional<double> overlap_area_mm2;
  std::optional<double> max_edge_length_error;  // relative, net vs paper
  std::vector<std::uint32_t> flattened_triangles;
  double seconds = 0;  // the whole run
};

/// A report with the counts of `net` filled in (faces, pieces, pages, cut edges, tabs, folds by kind, sheet).
[[nodiscard]] NetReport net_counts(const Net& net);

/// The report as JSON: keys faces, pieces, pages, cut_edges, tabs, tab_collisions, overlap_area_mm2,
/// max_edge_length_error, flattened_triangles (face indices), seconds, plus folds and sheet. Callers
/// (the papercraft run) add their own keys to the object.
[[nodiscard]] nlohmann::json net_report_json(const NetReport& report);

}  // namespace ae::papercraft
