// SPDX-License-Identifier: GPL-2.0-or-later
// What one page of a packed net shows, as plain geometry in page mm: cut lines, mountain and valley
// folds, tabs, edge labels and piece numbers. The SVG and PDF writers both draw this, so the two
// files always agree. Pure function, no I/O.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

struct Segment {
  Vec2d a{}, b{};
};

/// A label centred on `at` (page mm), `size_mm` tall.
struct TextMark {
  Vec2d at{};
  std::string text;
  double size_mm = 3;
  std::uint32_t edge = 0;  // edge labels: the NetEdge index; piece numbers: the piece index
};

struct TabOutline {
  std::uint32_t tab = 0;  // index into Net::tabs
  std::vector<Vec2d> polygon;
};

struct PageDrawing {
  std::vector<Segment> cut;       // the outline of every piece: open sides of faces, tab outlines without their base
  std::vector<Segment> mountain;  // mountain folds, and every tab's base (a tab folds away from the reader)
  std::vector<Segment> valley;    // valley folds; flat folds are not drawn
  std::vector<TabOutline> tabs;
  std::vector<TextMark> edge_labels;    // per cut edge: one on its tab, one inside the mate face by its edge
  std::vector<TextMark> piece_numbers;  // "P1", "P2", ... in each piece's largest face (not a bare integer: that is an edge label)
};

/// The radius of the circle drawn around a piece number, wide enough for its text.
[[nodiscard]] inline double piece_circle_radius(const TextMark& m) {
  return m.size_mm * std::max(0.75, 0.33 * static_cast<double>(m.text.size()));
}

/// The drawing of page `page` (1-based) of a packed net. Errors: page out of range, an inconsistent
/// net (an edge naming a missing face, a fold between faces of different pieces, a tab on a fold).
[[nodiscard]] Result<PageDrawing> draw_page(const Net& net, int page);

}  // namespace ae::papercraft
