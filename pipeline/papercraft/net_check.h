// SPDX-License-Identifier: GPL-2.0-or-later
// The independent checker of a net (issue 9 §6): does what the files say fold into the paper mesh?
// It trusts nothing in the Net but the geometry and the labels: congruence of every face with its
// paper face, overlap of faces and tabs per page (exact, Clipper on an integer grid), the page
// margins, joins on the page against the 3D neighbours, one tab per cut edge, matching labels, and
// gluing the pieces along their labels gives the paper mesh's topology back. Pure; no I/O.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

/// Largest relative edge-length error of a face against its paper face (issue 9: 0.1 %).
inline constexpr double kMaxEdgeLengthError = 1e-3;
/// Overlap grid: 1 unit = 1 nm. Snapping moves a vertex by at most half a unit each way, so the
/// overlap measured on a page may be off by at most one unit times the outlines' total length;
/// below that it is reported but is not a problem.
inline constexpr double kGridMm = 1e-6;
/// Two 2D points closer than this are the same point on the page (joins, tab bases).
inline constexpr double kSamePointMm = 1e-3;
/// How far outside its margins a point may be before it is outside (writers round coordinates).
inline constexpr double kMarginSlackMm = 1e-3;

struct NetCheck {
  double max_edge_length_error = 0;  // relative, over all faces (net vs paper)
  double overlap_area_mm2 = 0;       // faces + tabs, per page, exact (Clipper union on an integer grid)
  int tab_collisions = 0, outside_page = 0, missing_tabs = 0, double_tabs = 0, label_mismatches = 0;
  bool topology_restored = false;     // gluing the pieces along their cut edges gives the paper mesh back
  std::vector<std::string> problems;  // human-readable, each naming face/edge/page
  // Beyond the contract (appended): what the check counted, for comparing with a report.
  double overlap_tolerance_mm2 = 0;  // the snapping bound above which overlap_area_mm2 is a problem
  int faces = 0, pieces = 0, pages = 0, cut_edges = 0, tabs = 0;
};

/// What a reader saw beside the Net: the label printed beside each face side and the page of each
/// tab. check_net(paper, net) makes them from the Net itself (each cut edge's label on both of its
/// sides); read_net_files() from the SVG, where a side may carry no label or a wrong one.
struct NetMarks {
  std::vector<std::array<int, 3>> side_labels;  // per face, side k = corner k to corner k+1; 0 = none
  std::vector<int> tab_pages;                   // per tab, 1-based
};

/// Marks as the Net states them: labels of cut edges on both sides, tabs on their face's page.
[[nodiscard]] NetMarks marks_of(const mesh::TriMesh& paper, const Net& net);

/// Checks `net` against `paper` with the Net's own labels (marks_of).
[[nodiscard]] NetCheck check_net(const mesh::TriMesh& paper, const Net& net);

/// Checks `net` against `paper` with the labels and tab pages a reader saw. A tab whose edge or face
/// is out of range (a reader found no cut edge under it) still counts for overlap and margins.
[[nodiscard]] NetCheck check_net(const mesh::TriMesh& paper, const Net& net, const NetMarks& marks);

/// True when the check found nothing wrong.
[[nodiscard]] inline bool passes(const NetCheck& check) { return check.problems.empty(); }

}  // namespace ae::papercraft
