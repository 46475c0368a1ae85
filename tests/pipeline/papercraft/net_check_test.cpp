// SPDX-License-Identifier: GPL-2.0-or-later
// The net checker on hand-made nets: good ones pass, and every check fails on a net broken its way.
#include "pipeline/papercraft/net_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "pipeline/papercraft/read_net_obj.h"
#include "tests/pipeline/papercraft/hand_nets.h"
#include "tests/support/shared_data.h"

namespace ae::papercraft {
namespace {

using test::cube;
using test::cube_net;
using test::tetrahedron;
using test::tetrahedron_net;

bool mentions(const NetCheck& c, const std::string& what) {
  return std::any_of(c.problems.begin(), c.problems.end(),
                     [&](const std::string& p) { return p.find(what) != p.npos; });
}

std::string all(const NetCheck& c) {
  std::string s;
  for (const auto& p : c.problems) s += p + "\n";
  return s;
}

// An edge index and one of its faces.
std::size_t cut_edge(const Net& net, int nth = 0) {
  for (std::size_t i = 0; i < net.edges.size(); ++i)
    if (net.edges[i].kind == EdgeKind::cut && nth-- == 0) return i;
  return 0;
}

TEST(NetCheck, HandMadeNetsPass) {
  for (const auto& paper : {tetrahedron(), cube()}) {
    const Net net = paper.triangles.size() == 4 ? tetrahedron_net(paper) : cube_net(paper);
    const NetCheck c = check_net(paper, net);
    EXPECT_TRUE(passes(c)) << paper.source << ":\n" << all(c);
    EXPECT_TRUE(c.topology_restored) << paper.source;
    EXPECT_LT(c.max_edge_length_error, 1e-6);
    EXPECT_LT(c.overlap_area_mm2, 1e-9) << paper.source;  // shared edges give exactly nothing
    EXPECT_EQ(c.tab_collisions + c.outside_page + c.missing_tabs + c.double_tabs + c.label_mismatches, 0);
    EXPECT_EQ(c.cut_edges, static_cast<int>(net.tabs.size()));
  }
}

TEST(NetCheck, MovedVertexBreaksCongruence) {
  const auto paper = tetrahedron();
  Net net = tetrahedron_net(paper);
  net.corners[2][0][0] += 0.5;
  const NetCheck c = check_net(paper, net);
  EXPECT_FALSE(passes(c));
  EXPECT_GT(c.max_edge_length_error, kMaxEdgeLengthError);
  EXPECT_TRUE(mentions(c, "face 2 on page 1: edge")) << all(c);
}

TEST(NetCheck, MirroredFaceFails) {
  const auto paper = cube();
  Net net = cube_net(paper);
  for (auto& p : net.corners[0]) p[1] = 200 - p[1];  // same edge lengths, flipped
  const NetCheck c = check_net(paper, net);
  EXPECT_TRUE(mentions(c, "face 0 on page 1 is mirrored")) << all(c);
}

TEST(NetCheck, OverlappingPiecesAreMeasuredAndNamed) {
  const auto paper = cube();
  Net net = cube_net(paper);
  // Square 1 (faces 2, 3) onto square 0, shifted by a quarter: overlap 30 x 40 mm of faces at least.
  for (std::uint32_t f : {2U, 3U})
    for (auto& p : net.corners[f]) p = {p[0] + 10, p[1] - 70};
  for (auto& tab : net.tabs)
    if (tab.face == 2 || tab.face == 3)
      for (auto& p : tab.polygon) p = {p[0] + 10, p[1] - 70};
  const NetCheck c = check_net(paper, net);
  EXPECT_GT(c.overlap_area_mm2, 1200 - 1);
  EXPECT_GT(c.tab_collisions, 0);
  EXPECT_TRUE(mentions(c, "page 1: face")) << all(c);
}

TEST(NetCheck, TouchingPiecesDoNotOverlap) {
  const auto paper = cube();
  Net net = cube_net(paper);
  net.tabs.clear();  // only the faces: square 1 moved to touch square 0 along a whole side
  for (std::uint32_t f : {2U, 3U})
    for (auto& p : net.corners[f]) p = {p[0], p[1] - 30};
  const NetCheck c = check_net(paper, net);
  EXPECT_LT(c.overlap_area_mm2, c.overlap_tolerance_mm2);
  EXPECT_FALSE(mentions(c, "overlap")) << all(c);
}

TEST(NetCheck, MissingTabFails) {
  const auto paper = cube();
  Net net = cube_net(paper);
  net.tabs.erase(net.tabs.begin() + 3);
  const NetCheck c = check_net(paper, net);
  EXPECT_EQ(c.missing_tabs, 1);
  EXPECT_TRUE(mentions(c, "has no tab")) << all(c);
}

TEST(NetCheck, DuplicatedTabFails) {
  const auto paper = cube();
  Net net = cube_net(paper);
  net.tabs.push_back(net.tabs[0]);
  const NetCheck c = check_net(paper, net);
  EXPECT_EQ(c.double_tabs, 1);
  EXPECT_TRUE(mentions(c, "has 2 tabs")) << all(c);
  EXPECT_GT(c.overlap_area_mm2, 1);  // and the copy lies on the original
}

TEST(NetCheck, TabOverItsOwnFaceOrOffItsEdgeFails) {
  const auto paper = cube();
  Net moved = cube_net(paper);
  for (auto& p : moved.tabs[0].polygon) p[0] += 1;
  EXPECT_FALSE(passes(check_net(paper, moved)));
  EXPECT_TRUE(mentions(check_net(paper, moved), "does not stand on its edge")) << all(check_net(paper, moved));
  Net flipped = cube_net(paper);
  {
    auto& poly = flipped.tabs[0].polygon;
    const Vec2d a = poly[0], b = poly[1];
    for (std::size_t i = 2; i < poly.size(); ++i) {  // reflect the tab's top across its base
      const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
      const double s = ((poly[i][0] - a[0]) * dx + (poly[i][1] - a[1]) * dy) / l2;
      const Vec2d foot{a[0] + s * dx, a[1] + s * dy};
      poly[i] = {2 * foot[0] - poly[i][0], 2 * foot[1] - poly[i][1]};
    }
  }
  const NetCheck c = check_net(paper, flipped);
  EXPECT_TRUE(mentions(c, "lies over its own face")) << all(c);
  EXPECT_GT(c.overlap_area_mm2, 1);
}

TEST(NetCheck, LabelMismatchAndSwappedLabelsBreakGluing) {
  const auto paper = cube();
  Net net = cube_net(paper);
  net.edges[cut_edge(net)].label = 0;
  NetCheck c = check_net(paper, net);
  EXPECT_EQ(c.label_mismatches, 1);
  EXPECT_FALSE(c.topology_restored);

  // One side of edge A shows B's label and one side of B shows A's: each label still on two
  // sides, but gluing them joins the wrong faces.
  net = cube_net(paper);
  NetMarks marks = marks_of(paper, net);
  const NetEdge& a = net.edges[cut_edge(net, 0)];
  const NetEdge& b = net.edges[cut_edge(net, 3)];
  for (auto& side : marks.side_labels[a.faces[0]])
    if (side == a.label) side = b.label;
  for (auto& side : marks.side_labels[b.faces[0]])
    if (side == b.label) side = a.label;
  c = check_net(paper, net, marks);
  EXPECT_GE(c.label_mismatches, 2);
  EXPECT_FALSE(c.topology_restored);
  EXPECT_TRUE(mentions(c, "gluing:")) << all(c);
}

TEST(NetCheck, OneLabelOnTwoEdgesFails) {
  const auto paper = tetrahedron();
  Net net = tetrahedron_net(paper);
  net.edges[cut_edge(net, 1)].label = net.edges[cut_edge(net, 0)].label;
  const NetCheck c = check_net(paper, net);
  EXPECT_TRUE(mentions(c, "beside 4 edges")) << all(c);
  EXPECT_FALSE(c.topology_restored);
}

TEST(NetCheck, OutsideTheMarginsFails) {
  const auto paper = cube();
  Net net = cube_net(paper);
  net.sheet.margin_mm = 29;  // the pieces start at 30 mm, their tabs at 26
  NetCheck c = check_net(paper, net);
  EXPECT_GT(c.outside_page, 0);
  EXPECT_TRUE(mentions(c, "outside the printable")) << all(c);
  net.sheet.margin_mm = 10;
  net.sheet.height_mm = 150;
  c = check_net(paper, net);
  EXPECT_TRUE(mentions(c, "face 5 on page 1 reaches")) << all(c);
}

TEST(NetCheck, FoldThatIsNotJoinedAndJoinThatIsNotAnEdgeFail) {
  const auto paper = cube();
  Net net = cube_net(paper);
  net.edges[cut_edge(net)].kind = EdgeKind::valley;
  EXPECT_TRUE(mentions(check_net(paper, net), "is a fold, but")) << all(check_net(paper, net));

  // The tetrahedron's corner faces swapped in place: congruent (all sides equal), joined on the
  // page, but across edges that are not theirs in 3D.
  const auto tet = tetrahedron();
  Net swapped = tetrahedron_net(tet);
  std::swap(swapped.corners[1], swapped.corners[2]);
  const NetCheck c = check_net(tet, swapped);
  EXPECT_TRUE(mentions(c, "which are not one edge of the paper mesh")) << all(c);
  EXPECT_FALSE(c.topology_restored);
}

TEST(NetCheck, MalformedNetValuesAreProblemsNotCrashes) {
  const auto paper = cube();
  Net net = cube_net(paper);
  net.corners[4][1][0] = std::nan("");
  NetCheck c = check_net(paper, net);
  EXPECT_TRUE(mentions(c, "face 4 on page 1 has a corner that is not a finite number")) << all(c);
  EXPECT_FALSE(c.topology_restored);

  net = cube_net(paper);
  net.corners.pop_back();
  EXPECT_TRUE(mentions(check_net(paper, net), "the net has 11 faces"));

  net = cube_net(paper);
  net.pieces[1].page = 7;
  EXPECT_TRUE(mentions(check_net(paper, net), "piece 2 is on page 7"));

  net = cube_net(paper);
  net.tabs[0].edge = 999;
  EXPECT_TRUE(mentions(check_net(paper, net), "lies on no cut edge"));
  net.tabs[0].polygon.resize(2);
  EXPECT_TRUE(mentions(check_net(paper, net), "is not a polygon"));

  net = cube_net(paper);
  net.edges.pop_back();
  EXPECT_TRUE(mentions(check_net(paper, net), "the net does not list edge"));
  EXPECT_FALSE(passes(check_net(mesh::TriMesh{}, net)));
}

// ---- The same nets through their files.

Result<ReadNet> round_trip(const test::TempDir& dir, const mesh::TriMesh& paper, const Net& net) {
  test::write_net_files(dir.path(), paper, net);
  return read_net_files(dir.path(), net.sheet.margin_mm);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::filesystem::path& p, const std::string& s) { std::ofstream(p) << s; }

void replace_once(const std::filesystem::path& p, const std::string& from, const std::string& to) {
  std::string s = read_text(p);
  const auto at = s.find(from);
  ASSERT_NE(at, s.npos) << from;
  s.replace(at, from.size(), to);
  write_text(p, s);
}

TEST(ReadNetFiles, HandMadeFilesPass) {
  test::TempDir dir;
  for (const auto& paper : {tetrahedron(), cube()}) {
    const Net net = paper.triangles.size() == 4 ? tetrahedron_net(paper) : cube_net(paper);
    auto read = round_trip(dir, paper, net);
    ASSERT_TRUE(read) << read.error().message();
    EXPECT_TRUE(read->problems.empty());
    EXPECT_EQ(read->net.pieces.size(), net.pieces.size());
    EXPECT_EQ(read->net.pages, net.pages);
    EXPECT_EQ(read->net.tabs.size(), net.tabs.size());
    const NetCheck c = check_net(read->paper, read->net, read->marks);
    EXPECT_TRUE(passes(c)) << paper.source << ":\n" << all(c);
    EXPECT_TRUE(c.topology_restored);
    std::filesystem::remove_all(dir.path());
  }
}

TEST(ReadNetFiles, BrokenFilesFailWithFileAndLine) {
  const auto paper = cube();
  const Net net = cube_net(paper);
  test::TempDir dir;
  const auto expect_error = [&](const std::string& what) {
    auto read = read_net_files(dir.path(), 10);
    ASSERT_FALSE(read) << what;
    EXPECT_NE(read.error().message().find(what), std::string::npos) << read.error().message();
    test::write_net_files(dir.path(), paper, net);  // fresh for the next case
  };
  test::write_net_files(dir.path(), paper, net);
  // Truncated: the last face line gone (and the file cut in the middle of a line).
  std::string obj = read_text(dir / "net.obj");
  write_text(dir / "net.obj", obj.substr(0, obj.rfind("\nf ") + 4));
  expect_error("net.obj:");
  write_text(dir / "net.obj", obj.substr(0, obj.rfind("\nf ") + 1));
  expect_error("net.obj has 11 faces but paper.obj has 12");
  replace_once(dir / "net.obj", "v ", "v nan ");
  expect_error("net.obj:1: vertex coordinate \"nan\" is not a finite number");
  replace_once(dir / "paper.obj", "f 1 ", "f 99 ");
  expect_error("paper.obj:9: face refers to vertex 99, but only 8 vertices come before it");
  replace_once(dir / "paper.obj", "\nv ", "\nv 1 2\nv ");
  expect_error("paper.obj:2: a vertex needs 3 coordinates");
  replace_once(dir / "net.obj", " 0\n", " 1\n");
  expect_error("has z = 1");
  replace_once(dir / "net.obj", "g page-1", "g page-one");
  expect_error("not in a `g page-N`");
  replace_once(dir / "net.obj", "g page-1", "g page-0");
  expect_error("not in a `g page-N`");
  replace_once(dir / "net-2.svg", "id=\"tabs\" inkscape:groupmode=\"layer\" inkscape:label=\"tabs\"", "id=\"t\"");
  expect_error("net-2.svg: no `tabs` layer");
  replace_once(dir / "net-1.svg", "<polygon ", "<polygon transform=\"rotate(3)\" ");
  expect_error("net-1.svg:5: a tab polygon under a transform");
  replace_once(dir / "net-1.svg", "mm\" height", "px\" height");
  expect_error("net-1.svg:2: width and height must be positive lengths in mm");
  replace_once(dir / "net-1.svg", "</svg>", "");
  expect_error("net-1.svg:");
  std::filesystem::remove(dir / "net-2.svg");
  expect_error("net-2.svg");
  std::filesystem::remove(dir / "paper.obj");
  std::filesystem::create_directory(dir / "paper.obj");
  expect_error("paper.obj");
  std::filesystem::remove(dir / "paper.obj");
}

TEST(ReadNetFiles, BrokenNetsInTheFilesFailTheCheck) {
  const auto paper = cube();
  const Net net = cube_net(paper);
  test::TempDir dir;
  const auto check_files = [&] {
    auto read = read_net_files(dir.path(), 10);
    EXPECT_TRUE(read) << read.error().message();
    NetCheck c = read ? check_net(read->paper, read->net, read->marks) : NetCheck{};
    if (read)
      for (const auto& p : read->problems) c.problems.push_back(p);
    test::write_net_files(dir.path(), paper, net);
    return c;
  };
  test::write_net_files(dir.path(), paper, net);
  // A moved vertex (the first face's first corner).
  std::string obj = read_text(dir / "net.obj");
  replace_once(dir / "net.obj", "v 30.", "v 31.");
  NetCheck c = check_files();
  EXPECT_GT(c.max_edge_length_error, kMaxEdgeLengthError) << all(c);
  // Two overlapping faces: piece 2's faces onto piece 1's.
  {
    std::string s = read_text(dir / "net.obj");
    std::string out;
    std::size_t pos = 0;
    for (int line = 1; pos < s.size(); ++line) {
      std::size_t nl = s.find('\n', pos);
      std::string l = s.substr(pos, nl - pos + 1);
      if (line >= 7 && line <= 12) {  // the 6 corners of faces 2 and 3
        double x = 0, y = 0;
        std::sscanf(l.c_str(), "v %lf %lf", &x, &y);
        l = fmt::format("v {:.6f} {:.6f} 0\n", x + 5, y - 65);
      }
      out += l;
      pos = nl + 1;
    }
    write_text(dir / "net.obj", out);
  }
  c = check_files();
  EXPECT_GT(c.overlap_area_mm2, 1000) << all(c);
  EXPECT_TRUE(mentions(c, "overlap")) << all(c);
  // A missing tab, a duplicated tab.
  {
    std::string s = read_text(dir / "net-1.svg");
    const auto a = s.find("    <polygon"), b = s.find('\n', a);
    write_text(dir / "net-1.svg", s.substr(0, a) + s.substr(b + 1));
    c = check_files();
    EXPECT_EQ(c.missing_tabs, 1) << all(c);
    s = read_text(dir / "net-1.svg");
    write_text(dir / "net-1.svg", s.substr(0, b + 1) + s.substr(a, b + 1 - a) + s.substr(b + 1));
    c = check_files();
    EXPECT_EQ(c.double_tabs, 1) << all(c);
  }
  // A label changed on one side only.
  replace_once(dir / "net-2.svg", ">7<", ">70<");
  c = check_files();
  EXPECT_GE(c.label_mismatches, 1) << all(c);
  EXPECT_FALSE(c.topology_restored);
  // A label missing on one side.
  replace_once(dir / "net-2.svg", ">7<", ">P<");
  c = check_files();
  EXPECT_TRUE(mentions(c, "label none beside") || mentions(c, "but none beside")) << all(c);
  // A page too many.
  std::filesystem::copy_file(dir / "net-2.svg", dir / "net-3.svg");
  c = check_files();
  EXPECT_TRUE(mentions(c, "net-3.svg exists")) << all(c);
  std::filesystem::remove(dir / "net-3.svg");
}

TEST(ReadNetFiles, LabelsUnderTransformsAndInTspans) {
  auto page = parse_net_svg(
      "<svg width=\"100mm\" height=\"50mm\"><g id=\"tabs\"/><g id=\"labels\"><g transform=\"translate(10,5)\">"
      "<text x=\"1\" y=\"2\" transform=\"rotate(90)\">12</text></g><text><tspan x=\"3\" y=\"4\">5</tspan></text>"
      "<text x=\"1\" y=\"1\">-3</text><text x=\"1\" y=\"1\">piece 2</text></g></svg>",
      "t.svg");
  ASSERT_TRUE(page) << page.error().message();
  ASSERT_EQ(page->labels.size(), 2U);
  EXPECT_EQ(page->labels[0].value, 12);
  EXPECT_NEAR(page->labels[0].at[0], 10 - 2, 1e-9);
  EXPECT_NEAR(page->labels[0].at[1], 5 + 1, 1e-9);
  EXPECT_EQ(page->labels[1].value, 5);
  EXPECT_FALSE(
      parse_net_svg("<svg width=\"100mm\" height=\"50mm\" viewBox=\"0 0 1000 500\"><g id=\"tabs\"/>"
                    "<g id=\"labels\"/></svg>",
                    "t.svg"));
  EXPECT_FALSE(parse_net_svg("<svg width=\"nanmm\" height=\"50mm\"><g id=\"tabs\"/><g id=\"labels\"/></svg>", "t.svg"));
  EXPECT_FALSE(
      parse_net_svg("<svg width=\"10mm\" height=\"5mm\"><g id=\"tabs\"><polygon points=\"1,2 3,nan 4,5\"/>"
                    "</g><g id=\"labels\"/></svg>",
                    "t.svg"));
}

}  // namespace
}  // namespace ae::papercraft
