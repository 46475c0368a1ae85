// SPDX-License-Identifier: GPL-2.0-or-later
// The unfolder's invariants on closed meshes, convex and not, checked independently of its own
// predicates: congruent faces, no overlap (Clipper intersection areas), one tab per cut edge,
// pieces that fit the page, joins across true 3D neighbours, determinism.
#include <gtest/gtest.h>
#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "pipeline/papercraft/unfold.h"
#include "tests/pipeline/papercraft/papercraft_meshes.h"
#include "tests/support/icosphere.h"

namespace ae::papercraft {
namespace {

constexpr double kClipperScale = 1e5;  // 10 nm grid for the independent overlap check
constexpr double kOverlapMm2 = 1e-4;   // rounding slivers stay far below this

double len3(const mesh::Vec3f& a, const mesh::Vec3f& b) {
  return std::sqrt(std::pow(double{a[0]} - b[0], 2) + std::pow(double{a[1]} - b[1], 2) +
                   std::pow(double{a[2]} - b[2], 2));
}
double len2(const Vec2d& a, const Vec2d& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

ClipperLib::Path to_path(const std::vector<Vec2d>& pts) {
  ClipperLib::Path p;
  for (const Vec2d& q : pts)
    p.push_back({static_cast<ClipperLib::cInt>(std::llround(q[0] * kClipperScale)),
                 static_cast<ClipperLib::cInt>(std::llround(q[1] * kClipperScale))});
  return p;
}

double intersection_mm2(const ClipperLib::Path& a, const ClipperLib::Path& b) {
  ClipperLib::Clipper c;
  c.AddPath(a, ClipperLib::ptSubject, true);
  c.AddPath(b, ClipperLib::ptClip, true);
  ClipperLib::Paths out;
  c.Execute(ClipperLib::ctIntersection, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  double area = 0;
  for (const auto& p : out) area += std::abs(ClipperLib::Area(p));
  return area / (kClipperScale * kClipperScale);
}

/// Monotone chain, written again here so the fit check does not reuse the unfolder's.
std::vector<Vec2d> hull_of(std::vector<Vec2d> p) {
  std::sort(p.begin(), p.end());
  std::vector<Vec2d> h(2 * p.size());
  std::size_t k = 0;
  auto cross = [](const Vec2d& o, const Vec2d& a, const Vec2d& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

bool fits_some_rotation(const std::vector<Vec2d>& points, double w, double h) {
  const std::vector<Vec2d> hull = hull_of(points);
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const double angle =
        std::atan2(hull[(i + 1) % hull.size()][1] - hull[i][1], hull[(i + 1) % hull.size()][0] - hull[i][0]);
    double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
    for (const Vec2d& q : hull) {
      const double x = q[0] * std::cos(angle) + q[1] * std::sin(angle),
                   y = -q[0] * std::sin(angle) + q[1] * std::cos(angle);
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
    const double bw = hi_x - lo_x - 1e-9, bh = hi_y - lo_y - 1e-9;
    if ((bw <= w && bh <= h) || (bw <= h && bh <= w)) return true;
  }
  return false;
}

Vec2d corner_of(const mesh::TriMesh& m, const Net& net, std::uint32_t f, std::uint32_t v) {
  const auto& t = m.triangles[f];
  return net.corners[f][static_cast<std::size_t>(std::find(t.begin(), t.end(), v) - t.begin())];
}

void expect_congruent(const mesh::TriMesh& m, const Net& net) {
  const std::size_t faces = m.triangles.size();
  // Congruent and printed side up (negative shoelace in y-down page coordinates).
  for (std::size_t f = 0; f < faces; ++f) {
    const auto& t = m.triangles[f];
    const auto& c = net.corners[f];
    for (int k = 0; k < 3; ++k) {
      const double l3 = len3(m.positions[t[k]], m.positions[t[(k + 1) % 3]]);
      ASSERT_NEAR(len2(c[k], c[(k + 1) % 3]), l3, 1e-9 * l3) << "face " << f << " side " << k;
    }
    const double shoelace = (c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[1][1] - c[0][1]) * (c[2][0] - c[0][0]);
    ASSERT_LT(shoelace, 0) << "face " << f << " is mirrored";
  }
}

void expect_pieces(const mesh::TriMesh& m, const Net& net) {
  const std::size_t faces = m.triangles.size();
  // Pieces: numbered 1..N, largest first, each face in exactly one.
  std::vector<int> seen(faces, 0);
  for (std::size_t p = 0; p < net.pieces.size(); ++p) {
    EXPECT_EQ(net.pieces[p].number, static_cast<int>(p + 1));
    EXPECT_EQ(net.pieces[p].page, 0);
    if (p > 0) {
      EXPECT_LE(net.pieces[p].faces.size(), net.pieces[p - 1].faces.size());
    }
    for (std::uint32_t f : net.pieces[p].faces) {
      ++seen[f];
      EXPECT_EQ(net.face_piece[f], static_cast<int>(p));
    }
  }
  for (std::size_t f = 0; f < faces; ++f) ASSERT_EQ(seen[f], 1) << "face " << f;
}

void expect_edges(const mesh::TriMesh& m, const Net& net, const UnfoldOptions& o) {
  // Edges: each 3D edge once; folds join true neighbours edge to edge; cut edges labelled 1..K.
  std::set<std::pair<std::uint32_t, std::uint32_t>> distinct;
  std::set<int> labels;
  std::size_t cuts = 0;
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    const NetEdge& edge = net.edges[e];
    ASSERT_LT(edge.vertices[0], edge.vertices[1]);
    distinct.insert({edge.vertices[0], edge.vertices[1]});
    for (std::uint32_t f : edge.faces)
      for (std::uint32_t v : edge.vertices) {
        const auto& t = m.triangles[f];
        ASSERT_NE(std::find(t.begin(), t.end(), v), t.end()) << "edge " << e << " is not a side of face " << f;
      }
    if (edge.kind == EdgeKind::cut) {
      ++cuts;
      EXPECT_GT(edge.label, 0);
      EXPECT_TRUE(labels.insert(edge.label).second) << "label " << edge.label << " twice";
    } else {
      EXPECT_EQ(edge.label, 0);
      ASSERT_EQ(net.face_piece[edge.faces[0]], net.face_piece[edge.faces[1]]) << "fold " << e << " between pieces";
      for (std::uint32_t v : edge.vertices)
        EXPECT_LT(len2(corner_of(m, net, edge.faces[0], v), corner_of(m, net, edge.faces[1], v)), 1e-6)
            << "fold " << e << " gapes";
      const double d = std::abs(edge.dihedral_deg);
      EXPECT_EQ(edge.kind == EdgeKind::flat, d < o.flat_fold_deg) << "edge " << e;
      if (edge.kind == EdgeKind::mountain) {
        EXPECT_GT(edge.dihedral_deg, 0);
      }
      if (edge.kind == EdgeKind::valley) {
        EXPECT_LT(edge.dihedral_deg, 0);
      }
    }
  }
  EXPECT_EQ(distinct.size(), net.edges.size());
  if (!labels.empty()) {
    EXPECT_EQ(*labels.rbegin(), static_cast<int>(cuts));
  }
}

void expect_tabs(const mesh::TriMesh& m, const Net& net) {
  // Tabs: exactly one per cut edge, based on its face's copy of the edge.
  std::vector<int> tabs_of(net.edges.size(), 0);
  for (const Tab& tab : net.tabs) {
    ASSERT_LT(tab.edge, net.edges.size());
    const NetEdge& edge = net.edges[tab.edge];
    ASSERT_EQ(edge.kind, EdgeKind::cut) << "tab on fold " << tab.edge;
    ASSERT_TRUE(tab.face == edge.faces[0] || tab.face == edge.faces[1]);
    ++tabs_of[tab.edge];
    ASSERT_EQ(tab.polygon.size(), 4U);
    // Its base lies on its face's copy of the edge (the whole edge or a part of it).
    const Vec2d p = corner_of(m, net, tab.face, edge.vertices[0]), q = corner_of(m, net, tab.face, edge.vertices[1]);
    for (int k = 0; k < 2; ++k) {
      const Vec2d& b = tab.polygon[static_cast<std::size_t>(k)];
      EXPECT_NEAR(len2(p, b) + len2(b, q), len2(p, q), 1e-9) << "tab " << tab.edge << " base off its edge";
    }
    EXPECT_GT(len2(tab.polygon[0], tab.polygon[1]), 0.49 * len2(p, q)) << "tab " << tab.edge;
  }
  for (std::size_t e = 0; e < net.edges.size(); ++e)
    EXPECT_EQ(tabs_of[e], net.edges[e].kind == EdgeKind::cut ? 1 : 0) << "edge " << e;
}

void expect_no_overlap_and_fit(const Net& net, const UnfoldOptions& o) {
  // No overlap inside a piece (faces and tabs), and each piece fits the printable area.
  const double w = o.sheet.width_mm - 2 * o.sheet.margin_mm, h = o.sheet.height_mm - 2 * o.sheet.margin_mm;
  for (std::size_t p = 0; p < net.pieces.size(); ++p) {
    std::vector<std::vector<Vec2d>> shapes;
    std::vector<std::string> names;
    for (std::uint32_t f : net.pieces[p].faces) {
      shapes.push_back({net.corners[f].begin(), net.corners[f].end()});
      names.push_back("face " + std::to_string(f));
    }
    for (const Tab& tab : net.tabs)
      if (net.face_piece[tab.face] == static_cast<int>(p)) {
        shapes.push_back(tab.polygon);
        names.push_back("tab of edge " + std::to_string(tab.edge));
      }
    std::vector<Vec2d> all;
    std::vector<std::array<double, 4>> box;
    std::vector<ClipperLib::Path> paths;
    for (const auto& s : shapes) {
      all.insert(all.end(), s.begin(), s.end());
      std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
      for (const Vec2d& q : s)
        b = {std::min(b[0], q[0]), std::min(b[1], q[1]), std::max(b[2], q[0]), std::max(b[3], q[1])};
      box.push_back(b);
      paths.push_back(to_path(s));
    }
    for (std::size_t i = 0; i < shapes.size(); ++i)
      for (std::size_t j = i + 1; j < shapes.size(); ++j) {
        if (box[i][0] >= box[j][2] || box[j][0] >= box[i][2] || box[i][1] >= box[j][3] || box[j][1] >= box[i][3])
          continue;
        const double a = intersection_mm2(paths[i], paths[j]);
        ASSERT_LT(a, kOverlapMm2) << "piece " << p + 1 << ": " << names[i] << " overlaps " << names[j] << " by " << a
                                  << " mm^2";
      }
    EXPECT_TRUE(fits_some_rotation(all, w, h)) << "piece " << p + 1 << " does not fit " << w << " x " << h;
    // And it comes upright: its box starts at (0, 0) inside the printable area as it is.
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    for (const Vec2d& q : all)
      lo_x = std::min(lo_x, q[0]), lo_y = std::min(lo_y, q[1]), hi_x = std::max(hi_x, q[0]),
      hi_y = std::max(hi_y, q[1]);
    EXPECT_NEAR(lo_x, 0, 1e-9);
    EXPECT_NEAR(lo_y, 0, 1e-9);
    EXPECT_LE(hi_x, w + 1e-9) << "piece " << p + 1;
    EXPECT_LE(hi_y, h + 1e-9) << "piece " << p + 1;
  }
}

/// Every invariant of a Net against its mesh; failures name the face, edge or piece.
void expect_valid_net(const mesh::TriMesh& m, const Net& net, const UnfoldOptions& o) {
  ASSERT_EQ(net.corners.size(), m.triangles.size());
  ASSERT_EQ(net.face_piece.size(), m.triangles.size());
  ASSERT_EQ(net.edges.size(), 3 * m.triangles.size() / 2);
  expect_congruent(m, net);
  expect_pieces(m, net);
  expect_edges(m, net, o);
  expect_tabs(m, net);
  expect_no_overlap_and_fit(net, o);
}

bool same_net(const Net& a, const Net& b) {
  if (a.corners != b.corners || a.face_piece != b.face_piece || a.tabs.size() != b.tabs.size()) return false;
  for (std::size_t i = 0; i < a.tabs.size(); ++i)
    if (a.tabs[i].edge != b.tabs[i].edge || a.tabs[i].face != b.tabs[i].face || a.tabs[i].polygon != b.tabs[i].polygon)
      return false;
  for (std::size_t e = 0; e < a.edges.size(); ++e)
    if (a.edges[e].kind != b.edges[e].kind || a.edges[e].label != b.edges[e].label) return false;
  return true;
}

Net unfold_ok(const mesh::TriMesh& m, const UnfoldOptions& o = {}) {
  auto net = unfold(m, o);
  EXPECT_TRUE(net.ok()) << (net.ok() ? "" : net.error().message());
  if (!net.ok()) return {};
  expect_valid_net(m, *net, o);
  std::printf("%s, %zu faces: %zu pieces, %zu tabs\n", m.source.c_str(), m.triangles.size(), net->pieces.size(),
              net->tabs.size());
  return std::move(net).value();
}

TEST(Unfold, TetrahedronIsOnePiece) {
  const Net net = unfold_ok(test::tetrahedron());
  EXPECT_EQ(net.pieces.size(), 1U);
  EXPECT_EQ(net.tabs.size(), 3U);  // a tree of 3 folds leaves 3 cut edges
}

TEST(Unfold, CubeIsOnePieceWithSevenTabs) {
  const Net net = unfold_ok(test::cube());
  EXPECT_EQ(net.pieces.size(), 1U);
  // 18 edges, 11 joins in a tree of 12 faces, at least 6 of them flat diagonals
  EXPECT_EQ(net.tabs.size(), 7U);
  int flat = 0;
  for (const NetEdge& e : net.edges) flat += e.kind == EdgeKind::flat;
  EXPECT_EQ(flat, 6);
}

TEST(Unfold, FoldKindsFollowTheDihedral) {
  const Net net = unfold_ok(test::l_box());
  int mountains = 0, valleys = 0;
  for (const NetEdge& e : net.edges) {
    // The L's inner corner edge is the only concave one, and it is a fold or a cut.
    if (e.dihedral_deg < -1) ++valleys;
    if (e.dihedral_deg > 1) ++mountains;
    if (e.kind != EdgeKind::cut) {
      EXPECT_NEAR(std::abs(e.dihedral_deg), e.kind == EdgeKind::flat ? 0.0 : 90.0, 1e-4);
    }
  }
  EXPECT_EQ(valleys, 1);
  EXPECT_EQ(mountains, 17);
}

TEST(Unfold, PaperMeshLikeBoxes) {
  unfold_ok(test::subdivided(test::cube(), 1));
  unfold_ok(test::wrapped_box(1));
  unfold_ok(test::wrapped_box(2));
  unfold_ok(test::wrapped_box(3));
}

TEST(Unfold, TwoSeparateShellsUnfoldTogether) {
  mesh::TriMesh m = test::cube();
  const mesh::TriMesh t = test::tetrahedron();
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const auto& p : t.positions) m.positions.push_back({p[0] + 100, p[1], p[2]});
  for (const auto& tri : t.triangles) m.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
  const Net net = unfold_ok(m);
  EXPECT_EQ(net.pieces.size(), 2U);
}

TEST(Unfold, UnusedVerticesAreIgnored) {
  mesh::TriMesh m = test::cube();
  m.positions.push_back({1e4F, 1e4F, 1e4F});
  EXPECT_EQ(unfold_ok(m).pieces.size(), 1U);
}

TEST(Unfold, Icosphere80) { unfold_ok(test::icosphere(1, 50)); }
TEST(Unfold, Icosphere320) { unfold_ok(test::icosphere(2, 50)); }
TEST(Unfold, Icosphere1280) { unfold_ok(test::icosphere(3, 50)); }
TEST(Unfold, Icosphere5120) { unfold_ok(test::icosphere(4, 50)); }
TEST(Unfold, StarSphere320NonConvex) { unfold_ok(test::star_sphere(2)); }
TEST(Unfold, StarSphere1280NonConvex) { unfold_ok(test::star_sphere(3)); }

TEST(Unfold, SmallPageGivesMoreSmallerPiecesThatFit) {
  UnfoldOptions o;
  o.sheet = {100, 80, 5, "small card"};
  o.tab_mm = 3;
  const Net small = unfold_ok(test::icosphere(2, 50), o);
  const Net a4 = unfold_ok(test::icosphere(2, 50));
  EXPECT_GT(small.pieces.size(), a4.pieces.size());  // 7.5 x more paper area per A4 page
}

TEST(Unfold, ShortTabsAndLargeTabsBothHold) {
  UnfoldOptions o;
  o.tab_mm = 0.5;
  unfold_ok(test::star_sphere(2), o);
  o.tab_mm = 40;  // limited to 40 % of each edge
  unfold_ok(test::star_sphere(2), o);
}

TEST(Unfold, SameInputSameNet) {
  const mesh::TriMesh m = test::star_sphere(3);
  auto a = unfold(m, {});
  auto b = unfold(m, {});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(same_net(*a, *b));
}

TEST(Unfold, SinglePieceSearchNeverWorsensAndIsDeterministic) {
  const mesh::TriMesh m = test::icosphere(2, 50);
  UnfoldOptions o;
  const Net greedy = unfold_ok(m, o);
  o.single_piece = true;
  o.time_budget_s = 0.5;
  o.seed = 7;
  const Net searched = unfold_ok(m, o);
  EXPECT_LE(searched.pieces.size(), greedy.pieces.size());
  o.time_budget_s = 0;  // the budget stops the search before its first move
  const Net none = unfold_ok(m, o);
  EXPECT_EQ(none.pieces.size(), greedy.pieces.size());
}

}  // namespace
}  // namespace ae::papercraft
