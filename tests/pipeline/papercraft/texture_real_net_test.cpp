// SPDX-License-Identifier: GPL-2.0-or-later
// texture_net on a real net: the icosphere unfolded (unfold) and packed (pack_pieces), with tabs
// and folds, not a hand-made one. Built only when the unfolder and the packer are in the tree.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/papercraft/pack.h"
#include "pipeline/papercraft/texture.h"
#include "pipeline/papercraft/unfold.h"
#include "tests/pipeline/papercraft/texture_fixtures.h"

namespace ae::papercraft {
namespace {

TEST(TextureRealNet, IcosphereShowsTheCentredSphereOnEveryFaceAndBleedsOntoTabs) {
  const mesh::TriMesh paper = testing::icosphere_mesh(50, 1);  // 80 faces
  const mesh::TriMesh sphere = testing::sphere_mesh({0, 0, 0}, 30);
  auto net = unfold(paper, UnfoldOptions{});
  ASSERT_TRUE(net.ok()) << net.error().message();
  ASSERT_TRUE(pack_pieces(*net).ok());
  TextureOptions o;
  o.dpi = 50;
  auto t = texture_net(*net, paper, {paper}, {{&sphere}}, {optics::Ink::cyan}, o);
  ASSERT_TRUE(t.ok()) << t.error().message();
  ASSERT_EQ(t->print.pages.size(), std::size_t(net->pages));
  const double px_per_mm = o.dpi / 25.4;
  auto at = [&](const cv::Mat& m, Vec2d p) {
    return m.at<std::uint8_t>(int(std::floor(p[1] * px_per_mm)), int(std::floor(p[0] * px_per_mm)));
  };
  // Every face's centre lies over the sphere (radius 30 inside radius 50): inked, cyan only.
  for (std::size_t f = 0; f < net->corners.size(); ++f) {
    const auto& c = net->corners[f];
    const Vec2d centre{(c[0][0] + c[1][0] + c[2][0]) / 3, (c[0][1] + c[1][1] + c[2][1]) / 3};
    const int page = net->pieces[std::size_t(net->face_piece[f])].page;
    EXPECT_EQ(at(t->layer_masks[0][std::size_t(page - 1)], centre), 255) << "face " << f;
  }
  for (const cv::Mat& p : t->print.pages) {
    std::vector<cv::Mat> ch;
    cv::split(p, ch);
    EXPECT_EQ(cv::countNonZero(ch[1]), 0);
    EXPECT_EQ(cv::countNonZero(ch[2]), 0);
  }
  // A smooth sphere seen through a sphere-like paper: no seam needs flattening.
  EXPECT_TRUE(t->flattened_faces.empty());
  // The bleed reaches 1 mm onto each tab from its base where the face is inked at the edge.
  int tabs_checked = 0;
  for (const Tab& tab : net->tabs) {
    const NetEdge& e = net->edges[tab.edge];
    const auto& tri = paper.triangles[tab.face];
    int a = 0, b = 0;
    for (int i = 0; i < 3; ++i) {
      if (tri[std::size_t(i)] == e.vertices[0]) a = i;
      if (tri[std::size_t(i)] == e.vertices[1]) b = i;
    }
    const auto& c = net->corners[tab.face];
    const Vec2d pa = c[std::size_t(a)], pb = c[std::size_t(b)], third = c[std::size_t(3 - a - b)];
    const Vec2d mid{(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2};
    double nx = -(pb[1] - pa[1]), ny = pb[0] - pa[0];
    const double l = std::hypot(nx, ny);
    nx /= l, ny /= l;
    if (nx * (mid[0] - third[0]) + ny * (mid[1] - third[1]) < 0) nx = -nx, ny = -ny;
    const int page = net->pieces[std::size_t(net->face_piece[tab.face])].page;
    const cv::Mat& mask = t->layer_masks[0][std::size_t(page - 1)];
    if (at(mask, {mid[0] - 1.0 * nx, mid[1] - 1.0 * ny}) == 0) continue;  // not inked at the edge
    EXPECT_EQ(at(mask, {mid[0] + 1.0 * nx, mid[1] + 1.0 * ny}), 255) << "no bleed onto the tab of face " << tab.face;
    ++tabs_checked;
  }
  EXPECT_GT(tabs_checked, 0);
}

}  // namespace
}  // namespace ae::papercraft
