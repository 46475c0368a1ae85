// SPDX-License-Identifier: GPL-2.0-or-later
// net-N.svg read back with pugixml: sizes in mm, the six Inkscape layers, tabs as plain polygons
// in page mm, one cut outline per piece, folds by kind, flat folds hidden, labels on both mates.
#include "pipeline/papercraft/net_svg.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <map>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "pipeline/papercraft/pack.h"
#include "pipeline/print/page.h"
#include "tests/pipeline/papercraft/net_fixtures.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
using namespace papercraft;

Net packed(const mesh::TriMesh& m, const JoinRule& join) {
  Net net = unfold_along(m, join);
  EXPECT_TRUE(pack_pieces(net).ok());
  return net;
}

pugi::xml_node layer(const pugi::xml_document& doc, const char* id) {
  return doc.child("svg").find_child_by_attribute("g", "id", id);
}

std::vector<Vec2d> parse_points(const std::string& text) {
  std::vector<Vec2d> out;
  std::istringstream in(text);
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    out.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return out;
}

std::string decode_base64(const std::string& s) {
  std::string out;
  int bits = 0, value = 0;
  for (const char c : s) {
    const auto pos = std::string("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/").find(c);
    if (pos == std::string::npos) break;
    value = (value << 6) | static_cast<int>(pos), bits += 6;
    if (bits >= 8) out += static_cast<char>((value >> (bits -= 8)) & 0xFF);
  }
  return out;
}

TEST(NetSvg, LayersSizesTabsAndLabels) {
  const Net net =
      packed(tetrahedron(), [](std::uint32_t a, std::uint32_t b) { return a == 0 || b == 0 ? false : true; });
  ASSERT_EQ(net.pages, 1);
  auto svg = net_svg_text(net, 1, nullptr);
  ASSERT_TRUE(svg.ok()) << svg.error().message();
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg->c_str()));
  const pugi::xml_node root = doc.child("svg");
  EXPECT_STREQ(root.attribute("width").value(), "210mm");
  EXPECT_STREQ(root.attribute("height").value(), "297mm");
  EXPECT_STREQ(root.attribute("viewBox").value(), "0 0 210 297");
  for (const char* id : {"print", "cut", "mountain", "valley", "tabs", "labels"}) {
    const pugi::xml_node g = layer(doc, id);
    ASSERT_TRUE(g) << id;
    EXPECT_STREQ(g.attribute("inkscape:groupmode").value(), "layer") << id;
    EXPECT_STREQ(g.attribute("inkscape:label").value(), id);
  }
  EXPECT_FALSE(doc.select_node("//*[@transform]")) << "no transforms anywhere";

  int cuts = 0;
  for (const NetEdge& e : net.edges) cuts += e.kind == EdgeKind::cut;
  ASSERT_GT(cuts, 0);
  // Tabs: one polygon per cut edge, exactly the net's polygon.
  int tabs = 0;
  for (const pugi::xml_node p : layer(doc, "tabs").children("polygon")) {
    const Tab& tab = net.tabs[static_cast<std::size_t>(tabs++)];
    EXPECT_EQ(p.attribute("data-edge").as_uint(), tab.edge);
    const auto points = parse_points(p.attribute("points").value());
    ASSERT_EQ(points.size(), tab.polygon.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      EXPECT_NEAR(points[k][0], tab.polygon[k][0], 1e-3);
      EXPECT_NEAR(points[k][1], tab.polygon[k][1], 1e-3);
    }
  }
  EXPECT_EQ(tabs, cuts);
  // Cut: the mate side of each cut edge plus each tab's outline without its base.
  std::size_t tab_sides = 0;
  for (const Tab& t : net.tabs) tab_sides += t.polygon.size() - 1;
  const auto count = [&](const char* id, const char* child) {
    const auto c = layer(doc, id).children(child);
    return static_cast<std::size_t>(std::distance(c.begin(), c.end()));
  };
  EXPECT_EQ(count("cut", "line"), static_cast<std::size_t>(cuts) + tab_sides);
  // Joined edges of a tetrahedron are convex: mountains, and every tab base folds as a mountain too.
  int folds = 0;
  for (const NetEdge& e : net.edges) folds += e.kind == EdgeKind::mountain;
  EXPECT_EQ(count("mountain", "line"), static_cast<std::size_t>(folds + cuts));
  EXPECT_EQ(count("valley", "line"), 0u);
  // Each cut edge's number twice (tab and mate), each piece's number once.
  std::map<std::string, int> edge_labels;
  int piece_numbers = 0;
  for (const pugi::xml_node t : layer(doc, "labels").children("text")) {
    if (std::string(t.attribute("class").value()) == "edge-label") ++edge_labels[t.text().get()];
    if (std::string(t.attribute("class").value()) == "piece-number") ++piece_numbers;
  }
  EXPECT_EQ(edge_labels.size(), static_cast<std::size_t>(cuts));
  for (const auto& [text, n] : edge_labels) EXPECT_EQ(n, 2) << "label " << text;
  EXPECT_EQ(piece_numbers, static_cast<int>(net.pieces.size()));
  EXPECT_FALSE(layer(doc, "print").child("image"));
}

TEST(NetSvg, FlatFoldsAreHiddenAndGeometryAloneGivesTheSameDrawing) {
  Net net = packed(cube(40), join_all);
  auto with = net_svg_text(net, 1, nullptr);
  ASSERT_TRUE(with.ok()) << with.error().message();
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(with->c_str()));
  int mountains = 0, flats = 0, cuts = 0;
  for (const NetEdge& e : net.edges) {
    mountains += e.kind == EdgeKind::mountain;
    flats += e.kind == EdgeKind::flat;
    cuts += e.kind == EdgeKind::cut;
  }
  ASSERT_GT(flats, 0);
  const auto lines = layer(doc, "mountain").children("line");
  EXPECT_EQ(std::distance(lines.begin(), lines.end()), mountains + cuts);
  // Without face_vertices the writer matches sides by where they lie and by length.
  net.face_vertices.clear();
  auto without = net_svg_text(net, 1, nullptr);
  ASSERT_TRUE(without.ok()) << without.error().message();
  EXPECT_EQ(*without, *with);
}

TEST(NetSvg, TheTextureIsEmbeddedAsRgbPng) {
  const Net net = packed(tetrahedron(), join_all);
  NetTextures tex;
  tex.dpi = 20;
  cv::Mat page(print::mm_to_px(297, 20), print::mm_to_px(210, 20), CV_32FC3, cv::Scalar(0.2, 0.4, 1.0));
  tex.pages.push_back(page);
  auto svg = net_svg_text(net, 1, &tex);
  ASSERT_TRUE(svg.ok()) << svg.error().message();
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg->c_str()));
  const pugi::xml_node image = layer(doc, "print").child("image");
  ASSERT_TRUE(image);
  const std::string href = image.attribute("xlink:href").value();
  const std::string prefix = "data:image/png;base64,";
  ASSERT_EQ(href.rfind(prefix, 0), 0u);
  const std::string png = decode_base64(href.substr(prefix.size()));
  const cv::Mat bgr =
      cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())), cv::IMREAD_COLOR);
  ASSERT_EQ(bgr.cols, page.cols);
  ASSERT_EQ(bgr.rows, page.rows);
  const cv::Vec3b px = bgr.at<cv::Vec3b>(10, 10);
  EXPECT_EQ(px[2], 204);  // R = 1 - C
  EXPECT_EQ(px[1], 153);  // G = 1 - M
  EXPECT_EQ(px[0], 0);    // B = 1 - Y
  EXPECT_NEAR(image.attribute("width").as_double(), 210, 25.4 / 20);
}

TEST(NetSvg, BadPagesAndTexturesAreErrors) {
  const Net net = packed(tetrahedron(), join_all);
  for (const int page : {0, -1, 2, 1000000}) {
    auto svg = net_svg_text(net, page, nullptr);
    ASSERT_FALSE(svg.ok()) << page;
    EXPECT_THAT(svg.error().message(), HasSubstr("the net has 1 page"));
  }
  NetTextures tex;
  tex.dpi = 20;
  tex.pages.push_back(cv::Mat(10, 10, CV_32FC3, cv::Scalar(0, 0, 0)));
  auto small = net_svg_text(net, 1, &tex);
  ASSERT_FALSE(small.ok());
  EXPECT_THAT(small.error().message(), HasSubstr("is 10 x 10 px, the page at 20 dpi is 165 x 234 px"));
  tex.pages[0] = cv::Mat(234, 165, CV_8UC3, cv::Scalar(0, 0, 0));
  auto wrong = net_svg_text(net, 1, &tex);
  ASSERT_FALSE(wrong.ok());
  EXPECT_THAT(wrong.error().message(), HasSubstr("must be CV_32FC3"));
}

TEST(NetSvg, AnInconsistentNetIsAnErrorNamingWhatDisagrees) {
  const Net good = packed(tetrahedron(), join_none);
  Net fold_across = good;
  fold_across.edges[0].kind = EdgeKind::mountain;  // between two single-face pieces
  std::erase_if(fold_across.tabs, [](const Tab& t) { return t.edge == 0; });
  Net tab_on_fold = packed(tetrahedron(), join_all);
  for (NetEdge& e : tab_on_fold.edges) e.kind = e.kind == EdgeKind::cut ? EdgeKind::valley : e.kind;
  Net bad_face = good;
  bad_face.edges[1].faces[1] = 99;
  Net bad_tab = good;
  bad_tab.tabs[0].edge = 1000;
  const std::vector<std::pair<const Net*, std::string>> cases = {
      {&fold_across, "edge 0 is a fold between faces"},
      {&tab_on_fold, "which is a fold"},
      {&bad_face, "edge 1 names face 99, the net has 4"},
      {&bad_tab, "tab 0 names edge 1000"},
  };
  for (const auto& [net, want] : cases) {
    SCOPED_TRACE(want);
    auto svg = net_svg_text(*net, 1, nullptr);
    ASSERT_FALSE(svg.ok());
    EXPECT_THAT(svg.error().message(), HasSubstr(want));
  }
}

}  // namespace
}  // namespace ae::test
