// SPDX-License-Identifier: GPL-2.0-or-later
// Named views map patient axes as camera.h documents; fit_camera frames boxes with the margin.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "pipeline/camera/camera.h"

namespace ae::camera {
namespace {

/// NDC (x right, y up = top of the image) of a patient-frame point.
std::array<double, 3> ndc(const Camera& cam, const std::array<double, 3>& p) {
  const std::array<double, 16> m = cam.view_projection_d();
  std::array<double, 4> c{};
  for (std::size_t r = 0; r < 4; ++r) c[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
  return {c[0] / c[3], c[1] / c[3], c[2] / c[3]};
}

mesh::Box3 box(std::array<float, 3> lo, std::array<float, 3> hi) {
  mesh::Box3 b;
  b.add(lo);
  b.add(hi);
  return b;
}

Camera fitted(NamedView view, Projection projection = Projection::orthographic) {
  ViewSpec spec;
  spec.named = view;
  spec.projection = projection;
  Result<Camera> cam = fit_camera(spec, box({-50, -50, -50}, {50, 50, 50}), 1.0);
  EXPECT_TRUE(cam.ok());
  return *cam;
}

TEST(SceneCamera, ParsesNamedViews) {
  for (NamedView v : {NamedView::anterior, NamedView::posterior, NamedView::left, NamedView::right,
                      NamedView::superior, NamedView::inferior}) {
    EXPECT_EQ(parse_named_view(name(v)), v);
  }
  EXPECT_FALSE(parse_named_view("Anterior").has_value());
  EXPECT_FALSE(parse_named_view("front").has_value());
}

struct Mapping {
  NamedView view;
  std::array<double, 3> image_right;  // patient direction toward the image's right
  std::array<double, 3> image_up;     // patient direction toward the image's top
};

TEST(SceneCamera, NamedViewsMapPatientAxesAsDocumented) {
  const Mapping table[] = {
      {NamedView::anterior, {-1, 0, 0}, {0, 0, 1}},  // patient's right (+x) on the image's left
      {NamedView::posterior, {1, 0, 0}, {0, 0, 1}},
      {NamedView::left, {0, -1, 0}, {0, 0, 1}},      // anterior on the image's left
      {NamedView::right, {0, 1, 0}, {0, 0, 1}},
      {NamedView::superior, {1, 0, 0}, {0, 1, 0}},   // anterior at the top
      {NamedView::inferior, {-1, 0, 0}, {0, 1, 0}},
  };
  for (const Mapping& m : table) {
    SCOPED_TRACE(std::string(name(m.view)));
    for (Projection p : {Projection::orthographic, Projection::perspective}) {
      const Camera cam = fitted(m.view, p);
      const auto r = ndc(cam, {30 * m.image_right[0], 30 * m.image_right[1], 30 * m.image_right[2]});
      EXPECT_GT(r[0], 0.1);
      EXPECT_NEAR(r[1], 0.0, 1e-9);
      const auto u = ndc(cam, {30 * m.image_up[0], 30 * m.image_up[1], 30 * m.image_up[2]});
      EXPECT_GT(u[1], 0.1);
      EXPECT_NEAR(u[0], 0.0, 1e-9);
    }
  }
  // The anterior camera sits in front of the patient (+y) and looks along −y.
  const Camera a = fitted(NamedView::anterior);
  EXPECT_GT(a.eye[1], 50);
  EXPECT_NEAR(a.forward()[1], -1.0, 1e-12);
}

TEST(SceneCamera, AzimuthElevationRoll) {
  ViewSpec spec;
  spec.azimuth_deg = 90;  // anterior eye orbits to the patient's left: the left view
  const mesh::Box3 b = box({-10, -10, -10}, {10, 10, 10});
  Result<Camera> cam = fit_camera(spec, b, 1.0);
  ASSERT_TRUE(cam.ok());
  EXPECT_NEAR(cam->forward()[0], 1.0, 1e-12);
  spec = {};
  spec.elevation_deg = 90;  // from above: looks down
  cam = fit_camera(spec, b, 1.0);
  ASSERT_TRUE(cam.ok());
  EXPECT_NEAR(cam->forward()[2], -1.0, 1e-12);
  EXPECT_NEAR(cam->up[1], -1.0, 1e-12);  // up (+z) turns with the eye: anterior at the bottom
  spec = {};
  spec.roll_deg = 90;  // content turns clockwise: the patient's head (+z) points to the image's right
  cam = fit_camera(spec, b, 1.0);
  ASSERT_TRUE(cam.ok());
  EXPECT_GT(ndc(*cam, {0, 0, 5})[0], 0.1);
}

TEST(SceneCamera, ExplicitDirectionAndUp) {
  ViewSpec spec;
  spec.view_direction = std::array<double, 3>{0, 2, 0};  // = posterior
  Result<Camera> cam = fit_camera(spec, box({-1, -1, -1}, {1, 1, 1}), 1.0);
  ASSERT_TRUE(cam.ok());
  EXPECT_NEAR(cam->right()[0], 1.0, 1e-12);
  EXPECT_NEAR(cam->up[2], 1.0, 1e-12);
  spec.view_direction = std::array<double, 3>{0, 0, -1};  // straight down: default up becomes +y
  cam = fit_camera(spec, box({-1, -1, -1}, {1, 1, 1}), 1.0);
  ASSERT_TRUE(cam.ok());
  EXPECT_NEAR(cam->up[1], 1.0, 1e-12);
}

TEST(SceneCamera, ErrorsForEmptyBoundsAndDegenerateViews) {
  ViewSpec spec;
  EXPECT_FALSE(fit_camera(spec, mesh::Box3{}, 1.0).ok());
  const mesh::Box3 b = box({0, 0, 0}, {1, 1, 1});
  EXPECT_FALSE(fit_camera(spec, b, 0.0).ok());
  spec.up = std::array<double, 3>{0, -3, 0};  // parallel to the anterior view direction
  Result<Camera> r = fit_camera(spec, b, 1.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("parallel"), std::string::npos);
  spec = {};
  spec.view_direction = std::array<double, 3>{0, 0, 0};
  EXPECT_FALSE(fit_camera(spec, b, 1.0).ok());
  spec = {};
  spec.fit_margin = 0.5;
  EXPECT_FALSE(fit_camera(spec, b, 1.0).ok());
}

TEST(SceneCamera, FitKeepsAllCornersInsideTheMargin) {
  const mesh::Box3 b = box({-120, -40, -300}, {80, 90, 10});  // off-centre, elongated
  for (Projection p : {Projection::orthographic, Projection::perspective})
    for (NamedView v : {NamedView::anterior, NamedView::posterior, NamedView::left, NamedView::right,
                        NamedView::superior, NamedView::inferior})
      for (double aspect : {0.7071, 1.0, 1.6}) {
        SCOPED_TRACE(std::string(name(v)) + (p == Projection::orthographic ? " ortho " : " persp ") + std::to_string(aspect));
        ViewSpec spec;
        spec.named = v;
        spec.projection = p;
        spec.azimuth_deg = 20;
        spec.elevation_deg = -15;
        spec.fit_margin = 0.05;
        Result<Camera> cam = fit_camera(spec, b, aspect);
        ASSERT_TRUE(cam.ok());
        const double limit = 1.0 - 2 * spec.fit_margin;
        double extent = 0;
        for (int i = 0; i < 8; ++i) {
          const std::array<double, 3> c{(i & 1) ? 80.0 : -120.0, (i & 2) ? 90.0 : -40.0, (i & 4) ? 10.0 : -300.0};
          const auto q = ndc(*cam, c);
          EXPECT_LE(std::abs(q[0]), limit + 1e-9);
          EXPECT_LE(std::abs(q[1]), limit + 1e-9);
          EXPECT_GT(q[2], -1.0);  // between near and far
          EXPECT_LT(q[2], 1.0);
          extent = std::max({extent, std::abs(q[0]), std::abs(q[1])});
        }
        if (p == Projection::orthographic) {
          EXPECT_NEAR(extent, limit, 1e-9);  // tight for the corners
        }
      }
}

TEST(SceneCamera, MillimetresPerPixel) {
  ViewSpec spec;
  spec.fit_margin = 0;
  Result<Camera> cam = fit_camera(spec, box({-100, -10, -150}, {100, 10, 150}), 200.0 / 300.0);
  ASSERT_TRUE(cam.ok());
  EXPECT_NEAR(cam->ortho_half_height, 150, 1e-9);
  EXPECT_NEAR(cam->mm_per_pixel(3000), 0.1, 1e-12);  // 300 mm over 3000 px
  EXPECT_EQ(cam->mm_per_pixel(0), 0.0);
}

TEST(SceneCamera, ViewProjectionIsColumnMajorGl) {
  const Camera cam = fitted(NamedView::anterior);
  const std::array<float, 16> m = cam.view_projection();
  EXPECT_FLOAT_EQ(m[15], 1.0f);  // orthographic: w row is (0, 0, 0, 1)
  EXPECT_FLOAT_EQ(m[3], 0.0f);
  // +x maps to −x_ndc: column 0 (the x axis's image) has a negative first element.
  EXPECT_LT(m[0], 0.0f);
}

}  // namespace
}  // namespace ae::camera
