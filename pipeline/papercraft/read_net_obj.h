// SPDX-License-Identifier: GPL-2.0-or-later
// Reads an unfolded net back from its files (paper.obj, net.obj, net-N.svg) into a Net the checker
// can judge, written apart from the writers (net_obj, net_svg) so that it trusts only what the
// files say: pieces are the faces joined on the page (same two points, same 3D edge), cut edges the
// rest, tabs the `tabs` layer's polygons matched to the face edge they stand on, labels the `labels`
// layer's integer texts matched to the nearest cut face edge. Errors name the file and line.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"
#include "pipeline/papercraft/net_check.h"

namespace ae::papercraft {

/// A label farther than this from every cut edge of its page names none (a piece number, a hint).
inline constexpr double kLabelReachMm = 15;

/// net.obj: per face (in the paper's order) its corners in page mm and its page (`g page-N`).
struct NetObj {
  std::vector<std::array<Vec2d, 3>> corners;
  std::vector<int> face_page;
  int pages = 0;  // the largest N
};

/// One net-N.svg as the checker reads it.
struct SvgLabel {
  Vec2d at{};  // the text's anchor in page mm, after its transforms
  int value = 0;
  int line = 0;
};
struct SvgPage {
  double width_mm = 0, height_mm = 0;
  std::vector<std::vector<Vec2d>> tabs;  // `tabs` layer polygons, page mm
  std::vector<int> tab_lines;
  std::vector<SvgLabel> labels;  // `labels` layer texts that are a positive integer
};

/// paper.obj: `v x y z` and triangular `f` lines (i, i/t, i/t/n, i//n, negative = relative); `o`,
/// `g`, `s`, `vn`, `vt`, `usemtl`, `mtllib` and comments ignored. Errors: "FILE:LINE: why".
[[nodiscard]] Result<mesh::TriMesh> parse_paper_obj(std::string_view text, const std::string& file);
/// net.obj: as paper.obj, every vertex `v x y 0`, every face after a `g page-N` (N >= 1).
[[nodiscard]] Result<NetObj> parse_net_obj(std::string_view text, const std::string& file);
/// net-N.svg: width and height in mm (viewBox the same), layers `tabs` and `labels` (<g> by id or
/// inkscape:label). A tab polygon with a transform (on it or on a group inside the layer) is an error.
[[nodiscard]] Result<SvgPage> parse_net_svg(std::string_view text, const std::string& file);

/// The Net the files describe, with the marks (labels per face side, tab pages) the checker needs.
struct ReadNet {
  mesh::TriMesh paper;
  Net net;
  NetMarks marks;
  std::vector<std::string> problems;  // what the files disagree on before any check (page sizes, stray labels)
};

/// Puts the pieces together. `pages[i]` is net-(i+1).svg. sheet.width/height come from the SVGs
/// (all pages must agree), the margin from `margin_mm`. Errors: face count mismatch, no pages.
[[nodiscard]] Result<ReadNet> assemble_net(mesh::TriMesh paper, const NetObj& obj, const std::vector<SvgPage>& pages,
                                           double margin_mm);

/// Reads DIR/paper.obj, DIR/net.obj and DIR/net-1.svg .. net-P.svg (P = net.obj's pages), then assemble_net.
[[nodiscard]] Result<ReadNet> read_net_files(const std::filesystem::path& dir, double margin_mm);

}  // namespace ae::papercraft
