// SPDX-License-Identifier: GPL-2.0-or-later
// pack_pieces: many pieces on few pages, every outline inside the margins, no two pieces' boxes
// overlapping, each piece only turned and moved (congruent, same orientation).
#include "pipeline/papercraft/pack.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/pipeline/papercraft/net_fixtures.h"
#include "tests/support/icosphere.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
using namespace papercraft;

struct Bounds {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};

Bounds piece_bounds(const Net& net, int piece) {
  Bounds b;
  for (const Vec2d& p : piece_points(net, piece)) {
    b.x0 = std::min(b.x0, p[0]), b.x1 = std::max(b.x1, p[0]);
    b.y0 = std::min(b.y0, p[1]), b.y1 = std::max(b.y1, p[1]);
  }
  return b;
}

double side_length(const Net& net, std::uint32_t f, int k) {
  const Vec2d a = net.corners[f][k], b = net.corners[f][(k + 1) % 3];
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

void expect_packed(const Net& before, const Net& net) {
  const Sheet& s = net.sheet;
  ASSERT_GE(net.pages, 1);
  std::vector<Bounds> boxes;
  for (int i = 0; i < static_cast<int>(net.pieces.size()); ++i) {
    const Piece& piece = net.pieces[i];
    EXPECT_GE(piece.page, 1);
    EXPECT_LE(piece.page, net.pages);
    const Bounds b = piece_bounds(net, i);
    EXPECT_GE(b.x0, s.margin_mm - 1e-6) << "piece " << piece.number;
    EXPECT_GE(b.y0, s.margin_mm - 1e-6) << "piece " << piece.number;
    EXPECT_LE(b.x1, s.width_mm - s.margin_mm + 1e-6) << "piece " << piece.number;
    EXPECT_LE(b.y1, s.height_mm - s.margin_mm + 1e-6) << "piece " << piece.number;
    boxes.push_back(b);
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      if (net.pieces[i].page != net.pieces[j].page) continue;
      const Bounds &a = boxes[i], &b = boxes[j];
      const bool apart = a.x1 + kPieceGapMm - 1e-6 <= b.x0 || b.x1 + kPieceGapMm - 1e-6 <= a.x0 ||
                         a.y1 + kPieceGapMm - 1e-6 <= b.y0 || b.y1 + kPieceGapMm - 1e-6 <= a.y0;
      EXPECT_TRUE(apart) << "pieces " << i + 1 << " and " << j + 1 << " on page " << net.pieces[i].page;
    }
  for (std::uint32_t f = 0; f < net.corners.size(); ++f) {
    EXPECT_LT(detail::shoelace(net.corners[f]), 0) << "face " << f << " mirrored";
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(side_length(net, f, k), side_length(before, f, k), 1e-9);
  }
  for (std::size_t t = 0; t < net.tabs.size(); ++t)
    for (std::size_t k = 0; k + 1 < net.tabs[t].polygon.size(); ++k) {
      const auto len = [&](const Net& n) {
        const Vec2d a = n.tabs[t].polygon[k], b = n.tabs[t].polygon[k + 1];
        return std::hypot(b[0] - a[0], b[1] - a[1]);
      };
      EXPECT_NEAR(len(net), len(before), 1e-9);
    }
}

TEST(PackPieces, ManyPiecesGoOnFewPagesInsideTheMargins) {
  // 320 single-face pieces of a 100 mm sphere, each with three tabs.
  const Net before = unfold_along(icosphere(2, 50), join_none, 5);
  ASSERT_EQ(before.pieces.size(), 320u);
  Net net = before;
  ASSERT_TRUE(pack_pieces(net).ok());
  expect_packed(before, net);
  EXPECT_GT(net.pages, 1);
  // Naive is one piece per page; the boxes' own area bounds it from below.
  double box_area = 0;
  for (int i = 0; i < 320; ++i) {
    const Bounds b = piece_bounds(net, i);
    box_area += (b.x1 - b.x0 + kPieceGapMm) * (b.y1 - b.y0 + kPieceGapMm);
  }
  const double page_area = (210 - 20 + kPieceGapMm) * (297 - 20 + kPieceGapMm);
  EXPECT_LE(net.pages, static_cast<int>(std::ceil(1.4 * box_area / page_area)));
  EXPECT_LT(net.pages, 320 / 4);
}

TEST(PackPieces, JoinedPiecesAndSeveralSheets) {
  for (const Sheet& sheet : {Sheet{210, 297, 10, "A4"}, Sheet{297, 420, 5, "A3"}, Sheet{215.9, 279.4, 0, "Letter"}}) {
    SCOPED_TRACE(sheet.name);
    const Net before = unfold_along(cube(40), join_all, 5, sheet);
    Net net = before;
    ASSERT_TRUE(pack_pieces(net).ok());
    expect_packed(before, net);
    EXPECT_EQ(net.pages, 1);
  }
}

TEST(PackPieces, ALongPieceFitsOnTheDiagonal) {
  // A 300 x 4 mm strip fits A4's 190 x 277 mm printable area only at an angle.
  Net net;
  net.corners = {{Vec2d{0, 0}, Vec2d{300, 0}, Vec2d{150, -4}}};
  net.face_piece = {0};
  net.pieces = {{1, {0}, 0}};
  const Net before = net;
  ASSERT_TRUE(pack_pieces(net).ok());
  expect_packed(before, net);
}

TEST(PackPieces, APieceLargerThanThePrintableAreaNamesPieceAndSizes) {
  Net net = unfold_along(tetrahedron(60), join_none, 5);
  Net big = unfold_along(tetrahedron(400), join_all, 5);
  net.pieces.push_back(big.pieces[0]);  // only the sizes matter: replace piece 2's faces by the big ones
  for (std::uint32_t f = 0; f < 4; ++f) {
    net.corners.push_back(big.corners[f]);
    net.face_piece.push_back(4);
  }
  net.pieces[4].number = 5;
  net.pieces[4].faces = {4, 5, 6, 7};
  const Status status = pack_pieces(net);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.error().message(), HasSubstr("piece 5"));
  EXPECT_THAT(status.error().message(), HasSubstr("printable area of A4 with 10 mm margins is 190.0 x 277.0 mm"));
}

TEST(PackPieces, ASheetWithoutPrintableAreaIsRefused) {
  for (const double margin : {105.0, -1.0, std::nan("")}) {
    Net net = unfold_along(tetrahedron(), join_none);
    net.sheet.margin_mm = margin;
    const Status status = pack_pieces(net);
    ASSERT_FALSE(status.ok()) << margin;
    EXPECT_THAT(status.error().message(), HasSubstr("no printable area"));
  }
}

TEST(PackPieces, NonFiniteCornersAreRefused) {
  Net net = unfold_along(tetrahedron(), join_none);
  net.corners[2][1][0] = std::nan("");
  const Status status = pack_pieces(net);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.error().message(), HasSubstr("piece 3 has a non-finite corner"));
}

TEST(PackPieces, SameInputSamePlacement) {
  Net a = unfold_along(icosphere(1, 40), join_none), b = a;
  ASSERT_TRUE(pack_pieces(a).ok());
  ASSERT_TRUE(pack_pieces(b).ok());
  EXPECT_EQ(a.corners, b.corners);
}

}  // namespace
}  // namespace ae::test
