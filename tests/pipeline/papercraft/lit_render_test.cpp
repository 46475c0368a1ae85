// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/lit_render.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "optics/light_set.h"
#include "tests/pipeline/papercraft/lit_fixtures.h"

namespace ae::papercraft {
namespace {

using test::Side;

const std::vector<LitLayer> kLayers = {{"bones", optics::Ink::cyan}, {"muscles", optics::Ink::magenta}};

// Bones: the front (+y) in cyan; muscles: the top (+z) in magenta; the left side (-x) bare.
struct Scene {
  mesh::TriMesh paper = test::cube();
  Net net = test::cube_net();
  PageTextures texture;
  ModelView view;
};

Scene make_scene(const std::vector<test::PaintedSide>& painted, int layers = 2) {
  Scene s;
  s.texture = test::cube_texture(s.net, painted, layers);
  auto view = view_folded_model(s.paper, s.net, s.texture, {}, test::three_sides_view());
  EXPECT_TRUE(view.ok()) << view.error().message();
  if (view) s.view = std::move(view).value();
  return s;
}

Scene default_scene() { return make_scene({{Side::py, {1, 0, 0}, 0}, {Side::pz, {0, 1, 0}, 1}}); }

RevealInput input_for(const Scene& s, const optics::LightSet& lights, Lighting lighting, optics::InkModelKind kind) {
  RevealInput in;
  in.lighting = lighting;
  for (const auto& [primary, light] : lights.by_primary) {
    in.luminance[primary] = lit_luminance(s.view, light, lighting, kind, {});
    in.light_names[primary] = light.name;
  }
  in.silhouette = s.view.silhouette;
  in.layers = kLayers;
  in.masks = s.view.masks;
  return in;
}

double mean_in(const cv::Mat& l, const cv::Mat& mask) { return cv::mean(l, mask)[0]; }

cv::Mat region_without(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat out;
  cv::bitwise_and(a, ~b, out);
  return out;
}

TEST(LitRender, ViewSeesThreeSidesAndProjectsTheMasks) {
  const Scene s = default_scene();
  ASSERT_EQ(s.view.masks.size(), 2u);
  const int model = cv::countNonZero(s.view.silhouette);
  const int bones = cv::countNonZero(s.view.masks[0]), muscles = cv::countNonZero(s.view.masks[1]);
  EXPECT_GT(model, 5000);
  EXPECT_GT(bones, model / 5);                     // the front is the largest side in view
  EXPECT_GT(muscles, model / 8);                   // the top, foreshortened
  EXPECT_LT(bones + muscles, model - model / 10);  // the left side is bare
  // Every visible face of the front is the +y side (faces 4 and 5).
  for (int y = 0; y < s.view.face.rows; ++y)
    for (int x = 0; x < s.view.face.cols; ++x)
      if (s.view.masks[0].at<std::uint8_t>(y, x)) {
        const int f = s.view.face.at<int>(y, x);
        ASSERT_TRUE(f == 4 || f == 5) << "pixel " << x << "," << y << " face " << f;
        ASSERT_NEAR(s.view.cmy.at<cv::Vec3f>(y, x)[0], 1.f, 1e-6);
      }
  // The image is wider than high or so: the aspect follows the model, the background is empty.
  EXPECT_EQ(s.view.cmy.at<cv::Vec3f>(0, 0)[0], 0.f);
  EXPECT_EQ(s.view.face.at<int>(0, 0), -1);
}

TEST(LitRender, CyanIsDarkUnderRedAndInvisibleUnderGreenAndBlue) {
  const Scene s = default_scene();
  const auto ideal = optics::builtin_light_set("ideal");
  ASSERT_TRUE(ideal.ok());
  const cv::Mat bones = s.view.masks[0];
  const cv::Mat rest = region_without(s.view.silhouette, bones);
  for (const Lighting lighting : {Lighting::external, Lighting::internal}) {
    const cv::Mat red = lit_luminance(s.view, ideal->by_primary.at("red"), lighting, optics::InkModelKind::ideal, {});
    const cv::Mat green =
        lit_luminance(s.view, ideal->by_primary.at("green"), lighting, optics::InkModelKind::ideal, {});
    const cv::Mat blue = lit_luminance(s.view, ideal->by_primary.at("blue"), lighting, optics::InkModelKind::ideal, {});
    EXPECT_NEAR(mean_in(red, bones), 0.0, 1e-6) << name(lighting);
    EXPECT_NEAR(mean_in(blue, bones), 1.0, 1e-6) << name(lighting);  // cyan: invisible under blue
    // Under green the cyan side is paper-white too; only the magenta top is dark.
    EXPECT_NEAR(mean_in(green, bones), 1.0, 1e-6) << name(lighting);
    EXPECT_NEAR(mean_in(green, s.view.masks[1]), 0.0, 1e-6) << name(lighting);
    EXPECT_NEAR(mean_in(red, region_without(rest, s.view.masks[1])), 1.0, 1e-6);
  }
}

TEST(LitRender, IdealLightsRevealEachLayerOutsideAndInside) {
  const Scene s = default_scene();
  const auto ideal = optics::builtin_light_set("ideal");
  ASSERT_TRUE(ideal.ok());
  for (const Lighting lighting : {Lighting::external, Lighting::internal}) {
    auto figures = reveal_figures(input_for(s, *ideal, lighting, optics::InkModelKind::ideal), {});
    ASSERT_TRUE(figures.ok()) << figures.error().message();
    EXPECT_TRUE(figures->pass) << (figures->failures.empty() ? "" : figures->failures[0]);
    ASSERT_EQ(figures->rows.size(), 2u);
    for (const RevealRow& row : figures->rows) {
      EXPECT_GE(row.iou, 0.95) << row.layer;
      EXPECT_EQ(row.lighting, name(lighting));
      EXPECT_EQ(row.iou_wrapped, -1);  // no wrapped meshes given
      ASSERT_EQ(row.leak_by_layer.size(), 1u);
      EXPECT_NEAR(row.leak_by_layer.begin()->second, 0.0, 1e-6);
    }
  }
}

// Pure process inks under real LEDs: each structure is revealed, and cyan ghosts under green (real
// cross-talk, which print2d's compensated separation takes out): the leak is reported, not hidden.
TEST(LitRender, MeasuredLedsRevealOutsideAndInsideAndInsideHasLessContrast) {
  const Scene s = default_scene();
  const auto led = optics::builtin_light_set("led");
  ASSERT_TRUE(led.ok());
  auto outside = reveal_figures(input_for(s, *led, Lighting::external, optics::InkModelKind::measured), {});
  auto inside = reveal_figures(input_for(s, *led, Lighting::internal, optics::InkModelKind::measured), {});
  ASSERT_TRUE(outside.ok() && inside.ok());
  for (std::size_t i = 0; i < outside->rows.size(); ++i) {
    const RevealRow &o = outside->rows[i], &in = inside->rows[i];
    EXPECT_TRUE(o.revealed && in.revealed) << o.layer << " " << o.iou << " " << in.iou;
    EXPECT_GE(in.iou, 0.95) << o.layer;
    EXPECT_GT(o.contrast, 3.0) << o.layer;
    // Once through the ink instead of twice: the contrast is the square root.
    EXPECT_NEAR(in.contrast, std::sqrt(o.contrast), 0.05 * in.contrast) << o.layer;
  }
  EXPECT_FALSE(outside->pass);
  EXPECT_GT(outside->rows[1].leak_by_layer.at("bones"), inside->rows[1].leak_by_layer.at("bones"));
}

TEST(LitRender, WrongTextureIsNotRevealed) {
  // The bones' ink is printed on the left side, but its mask says the front.
  Scene s = make_scene({{Side::nx, {1, 0, 0}, -1}, {Side::pz, {0, 1, 0}, 1}});
  const auto ideal = optics::builtin_light_set("ideal");
  ASSERT_TRUE(ideal.ok());
  Scene truth = default_scene();
  s.view.masks[0] = truth.view.masks[0];
  auto figures = reveal_figures(input_for(s, *ideal, Lighting::external, optics::InkModelKind::ideal), {});
  ASSERT_TRUE(figures.ok());
  EXPECT_FALSE(figures->pass);
  EXPECT_LT(figures->rows[0].iou, 0.5);
  EXPECT_FALSE(figures->rows[0].revealed);
  ASSERT_FALSE(figures->failures.empty());
  EXPECT_NE(figures->failures[0].find("bones not revealed under red"), std::string::npos) << figures->failures[0];
}

TEST(LitRender, EmptyMaskIsNotRevealed) {
  // Bones have no ink and no mask: two empty regions must not count as a perfect match.
  Scene s = make_scene({{Side::pz, {0, 1, 0}, 1}});
  const auto ideal = optics::builtin_light_set("ideal");
  ASSERT_TRUE(ideal.ok());
  auto figures = reveal_figures(input_for(s, *ideal, Lighting::internal, optics::InkModelKind::ideal), {});
  ASSERT_TRUE(figures.ok());
  EXPECT_FALSE(figures->pass);
  EXPECT_EQ(figures->rows[0].iou, 0.0);
  EXPECT_NE(figures->failures[0].find("bones is not seen"), std::string::npos) << figures->failures[0];
}

TEST(LitRender, WrongInkOnTheRightPlaceIsNotRevealed) {
  // Bones printed in yellow where the mask is: red light shows nothing there.
  Scene s = make_scene({{Side::py, {0, 0, 1}, 0}, {Side::pz, {0, 1, 0}, 1}});
  const auto ideal = optics::builtin_light_set("ideal");
  auto figures = reveal_figures(input_for(s, *ideal, Lighting::external, optics::InkModelKind::ideal), {});
  ASSERT_TRUE(figures.ok());
  EXPECT_FALSE(figures->pass);
  EXPECT_FALSE(figures->rows[0].revealed);
}

TEST(LitRender, LeakOfAnInkSeenUnderTheWrongLightIsReported) {
  // The muscles' region also carries cyan: it shows under red, a ghost of the muscles.
  Scene s = make_scene({{Side::py, {1, 0, 0}, 0}, {Side::pz, {0.5f, 1, 0}, 1}});
  const auto ideal = optics::builtin_light_set("ideal");
  auto figures = reveal_figures(input_for(s, *ideal, Lighting::external, optics::InkModelKind::ideal), {});
  ASSERT_TRUE(figures.ok());
  EXPECT_FALSE(figures->pass);
  EXPECT_NEAR(figures->rows[0].leak_by_layer.at("muscles"), 0.5, 1e-3);
  EXPECT_FALSE(figures->rows[0].leak_ok);
}

TEST(LitRender, WrappedSilhouetteIsProjectedWithTheSameCamera) {
  Scene s = default_scene();
  // The bones' "wrapped mesh": a thin plate just in front of the +y side, as big as it.
  mesh::TriMesh plate = test::cube();
  for (auto& p : plate.positions) p[1] = p[1] > 0 ? 21.f : 19.f;
  auto view = view_folded_model(s.paper, s.net, s.texture, {plate, plate}, test::three_sides_view());
  ASSERT_TRUE(view.ok());
  ASSERT_EQ(view->wrapped.size(), 2u);
  s.view = *view;
  const auto ideal = optics::builtin_light_set("ideal");
  RevealInput in = input_for(s, *ideal, Lighting::external, optics::InkModelKind::ideal);
  in.wrapped = view->wrapped;
  auto figures = reveal_figures(in, {});
  ASSERT_TRUE(figures.ok());
  EXPECT_GT(figures->rows[0].iou_wrapped, 0.85);  // the plate's outline is the front's, plus 1 mm of side
  EXPECT_LT(figures->rows[1].iou_wrapped, 0.3);   // the muscles are on top, not in front
}

TEST(LitRender, TransmissionIsTheSquareRootOfReflectance) {
  auto red = optics::light_by_name("red-led");
  ASSERT_TRUE(red.ok());
  const optics::Light t = transmission_light(*red);
  EXPECT_DOUBLE_EQ(t.primaries[0], 1.0);
  for (std::size_t i = 0; i < t.primaries.size(); ++i) EXPECT_NEAR(t.primaries[i], std::sqrt(red->primaries[i]), 1e-12);
  EXPECT_NE(t.label.find("through the paper"), std::string::npos);
}

TEST(LitRender, LuminanceSurvivesAnEightBitImage) {
  const Scene s = default_scene();
  auto red = optics::light_by_name("red-led");
  ASSERT_TRUE(red.ok());
  const cv::Mat l = lit_luminance(s.view, *red, Lighting::external, optics::InkModelKind::measured, {});
  cv::Mat rgb8;
  lit_rgb(l, *red).convertTo(rgb8, CV_8UC3, 255.0);
  const cv::Mat back = luminance_from_rgb8(rgb8, *red);
  double worst = 0;
  for (int y = 0; y < l.rows; ++y)
    for (int x = 0; x < l.cols; ++x)
      worst = std::max(worst, double(std::abs(back.at<float>(y, x) - l.at<float>(y, x))));
  EXPECT_LT(worst, 0.01);
  // Under the red light the render is red: no green or blue.
  EXPECT_EQ(cv::countNonZero(rgb8.reshape(1, int(rgb8.total())).col(1)), 0);
}

TEST(LitRender, AssembledShowsThePrintColours) {
  const Scene s = default_scene();
  auto rgb = assembled_rgb(s.view, optics::InkModelKind::ideal, {});
  ASSERT_TRUE(rgb.ok());
  const cv::Scalar front = cv::mean(*rgb, s.view.masks[0]);  // cyan: no red
  EXPECT_LT(front[0], 0.05);
  EXPECT_GT(front[1], 0.3);
  EXPECT_GT(front[2], 0.3);
}

TEST(LitRender, BadInputsAreClearErrors) {
  const Scene s = default_scene();
  const auto err = [&](const mesh::TriMesh& paper, const Net& net, const PageTextures& tex, const ViewOptions& o) {
    auto r = view_folded_model(paper, net, tex, {}, o);
    EXPECT_FALSE(r.ok());
    return r.ok() ? std::string() : r.error().message();
  };
  const ViewOptions o = test::three_sides_view();
  Net short_net = s.net;
  short_net.corners.pop_back();
  EXPECT_NE(err(s.paper, short_net, s.texture, o).find("11 faces' corners"), std::string::npos);
  Net unpacked = s.net;
  unpacked.pieces[3].page = 0;
  EXPECT_NE(err(s.paper, unpacked, s.texture, o).find("is the net packed"), std::string::npos);
  Net far_page = s.net;
  far_page.pieces[3].page = 2;
  EXPECT_NE(err(s.paper, far_page, s.texture, o).find("page 2"), std::string::npos);
  Net nan_corner = s.net;
  nan_corner.corners[2][1][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(err(s.paper, nan_corner, s.texture, o).find("not finite"), std::string::npos);
  mesh::TriMesh nan_paper = s.paper;
  nan_paper.positions[0][2] = std::numeric_limits<float>::infinity();
  EXPECT_NE(err(nan_paper, s.net, s.texture, o).find("not finite"), std::string::npos);
  mesh::TriMesh bad_index = s.paper;
  bad_index.triangles[0][0] = 99;
  EXPECT_NE(err(bad_index, s.net, s.texture, o).find("out of range"), std::string::npos);
  EXPECT_NE(err(mesh::TriMesh{}, s.net, s.texture, o).find("no faces"), std::string::npos);
  for (const int h : {0, -5, 8193}) {
    ViewOptions tiny = o;
    tiny.image_height = h;
    EXPECT_NE(err(s.paper, s.net, s.texture, tiny).find("image height"), std::string::npos) << h;
  }
  for (const int dpi : {0, -300, 100000}) {
    PageTextures t = s.texture;
    t.dpi = dpi;
    EXPECT_NE(err(s.paper, s.net, t, o).find("dpi"), std::string::npos) << dpi;
  }
  PageTextures grey = s.texture;
  grey.pages[0] = cv::Mat(10, 10, CV_8UC3);
  EXPECT_NE(err(s.paper, s.net, grey, o).find("CV_32FC3"), std::string::npos);
  PageTextures missing_mask = s.texture;
  missing_mask.layer_masks[1].clear();
  EXPECT_NE(err(s.paper, s.net, missing_mask, o).find("layer 2 has masks for 0 pages"), std::string::npos);
  ViewOptions nan_view = o;
  nan_view.view.fit_margin = 0.7;
  EXPECT_NE(err(s.paper, s.net, s.texture, nan_view).find("camera"), std::string::npos);
}

TEST(LitRender, BadRevealInputsAreClearErrors) {
  const Scene s = default_scene();
  const auto ideal = optics::builtin_light_set("ideal");
  RevealInput in = input_for(s, *ideal, Lighting::external, optics::InkModelKind::ideal);
  for (const double t : {std::numeric_limits<double>::quiet_NaN(), -0.1, 1.5}) {
    EXPECT_FALSE(reveal_figures(in, {t, 0.15}).ok()) << t;
    EXPECT_FALSE(reveal_figures(in, {0.9, t}).ok()) << t;
  }
  RevealInput no_red = in;
  no_red.luminance.erase("red");
  auto r = reveal_figures(no_red, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("no red light for layer \"bones\""), std::string::npos);
  RevealInput small = in;
  small.masks[1] = cv::Mat(3, 3, CV_8UC1, cv::Scalar(0));
  EXPECT_FALSE(reveal_figures(small, {}).ok());
  RevealInput no_model = in;
  no_model.silhouette = cv::Mat();
  EXPECT_FALSE(reveal_figures(no_model, {}).ok());
  RevealInput none = in;
  none.layers.clear();
  none.masks.clear();
  auto empty = reveal_figures(none, {});
  ASSERT_TRUE(empty.ok());
  EXPECT_FALSE(empty->pass);  // nothing to reveal is not a pass
}

}  // namespace
}  // namespace ae::papercraft
