// SPDX-License-Identifier: GPL-2.0-or-later
// The X-ray renderers against an exact analytic scene: concentric icospheres seen orthographically.
// At image-plane distance ρ from the centre a ray crosses each sphere of radius R > ρ twice, both
// times with |n·v| = sqrt(1 − (ρ/R)²), so T = Π_R (1 − a·w(c_R))². At the centre c = 1 exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "pipeline/render/render_layers.h"
#include "pipeline/camera/camera.h"
#include "test_scenes.h"

namespace ae::render {
namespace {

using test::icosphere;

constexpr std::array<double, 3> kRadii = {40.0, 30.0, 20.0};  // mm
constexpr int kSize = 255;                                     // odd: pixel 127 is centred

struct SphereScene {
  std::vector<mesh::TriMesh> meshes;
  std::vector<std::vector<const mesh::TriMesh*>> layers;
  camera::Camera camera;
};

SphereScene nested_spheres(int level, camera::Projection projection = camera::Projection::orthographic) {
  SphereScene s;
  for (double r : kRadii) s.meshes.push_back(icosphere(level, r));
  s.layers.emplace_back();
  for (const mesh::TriMesh& m : s.meshes) s.layers[0].push_back(&m);
  mesh::Box3 box;
  for (const mesh::TriMesh& m : s.meshes) box.add(mesh::bounds(m));
  camera::ViewSpec spec;
  spec.projection = projection;
  spec.fit_margin = 0.1;
  Result<camera::Camera> cam = camera::fit_camera(spec, box, 1.0);
  EXPECT_TRUE(cam.ok());
  s.camera = *cam;
  return s;
}

RenderOptions options(RenderOptions::Backend backend, int w = kSize, int h = kSize) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.supersample = 2;
  o.backend = backend;
  return o;
}

/// Expected transmission of one ray at image-plane distance rho (mm) from the centre.
double expected_transmission(double rho, const ShadingOptions& shading) {
  double t = 1;
  for (double r : kRadii) {
    if (rho >= r) continue;
    const double c = std::sqrt(1.0 - (rho / r) * (rho / r));
    t *= fragment_factor(c, shading) * fragment_factor(c, shading);
  }
  return t;
}

/// Expected pixel density: the mean over the 2×2 samples of pixel (px, py).
double expected_density(int px, int py, const camera::Camera& cam, int size) {
  const double mm = cam.mm_per_pixel(size);
  double t = 0;
  for (double sy : {0.25, 0.75})
    for (double sx : {0.25, 0.75}) {
      const double dx = (px + sx - size / 2.0) * mm, dy = (py + sy - size / 2.0) * mm;
      t += expected_transmission(std::hypot(dx, dy), ShadingOptions{});
    }
  return 1.0 - t / 4.0;
}

LayerImage render_one(const SphereScene& s, const RenderOptions& o) {
  Result<std::vector<LayerImage>> r = render_layers(s.layers, s.camera, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  if (!r.ok() || r->size() != 1) return {};
  return (*r)[0];
}

void require_gl() {
  if (!have_gl_backend()) GTEST_SKIP() << "built without OSMesa (AE_WITH_OSMESA=OFF)";
}

double max_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  double mx = 0;
  cv::minMaxLoc(cv::abs(a - b), nullptr, &mx);
  return mx;
}

/// Masks equal the projected disc of the outer sphere within 1 px.
void expect_disc_mask(const cv::Mat& mask, const camera::Camera& cam) {
  const double r_px = kRadii[0] / cam.mm_per_pixel(kSize);
  int wrong = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double d = std::hypot(x + 0.5 - kSize / 2.0, y + 0.5 - kSize / 2.0);
      const bool on = mask.at<std::uint8_t>(y, x) == 255;
      if ((d < r_px - 1 && !on) || (d > r_px + 1 && on)) ++wrong;
    }
  EXPECT_EQ(wrong, 0) << "disc radius " << r_px << " px";
}

void expect_analytic(const LayerImage& img, const camera::Camera& cam, double tol_centre, double tol_off) {
  ASSERT_EQ(img.density.type(), CV_32FC1);
  ASSERT_EQ(img.density.rows, kSize);
  const double t1 = fragment_factor(1.0, ShadingOptions{});
  const double centre = 1.0 - std::pow(t1, 2.0 * kRadii.size());
  EXPECT_NEAR(img.density.at<float>(kSize / 2, kSize / 2), centre, tol_centre);
  // Off-centre pixels on several radii (avoiding the inner silhouettes, where c changes fastest).
  const double mm = cam.mm_per_pixel(kSize);
  for (double rho_mm : {5.0, 12.0, 25.0, 35.0}) {
    const int off = static_cast<int>(std::lround(rho_mm / mm));
    for (auto [px, py] : {std::pair{kSize / 2 + off, kSize / 2}, std::pair{kSize / 2, kSize / 2 - off},
                          std::pair{kSize / 2 - off, kSize / 2 + off / 2}}) {
      SCOPED_TRACE("pixel " + std::to_string(px) + "," + std::to_string(py));
      EXPECT_NEAR(img.density.at<float>(py, px), expected_density(px, py, cam, kSize), tol_off);
    }
  }
  EXPECT_EQ(img.density.at<float>(0, 0), 0.0f);  // outside everything
}

TEST(RenderCpu, NestedSpheresCentreExact_MaxAbs1e5_OffCentre_MaxAbs001) {
  const SphereScene s = nested_spheres(4);
  const LayerImage img = render_one(s, options(RenderOptions::Backend::cpu));
  expect_analytic(img, s.camera, 1e-5, 0.01);
}

TEST(RenderCpu, MaskIsProjectedDisc_Within1px) {
  const SphereScene s = nested_spheres(3);
  expect_disc_mask(render_one(s, options(RenderOptions::Backend::cpu)).mask, s.camera);
}

TEST(RenderCpu, DeterministicAndOrderIndependent_MaxAbs1e6) {
  SphereScene s = nested_spheres(3);
  const LayerImage a = render_one(s, options(RenderOptions::Backend::cpu));
  const LayerImage b = render_one(s, options(RenderOptions::Backend::cpu));
  EXPECT_EQ(max_abs_diff(a.density, b.density), 0.0);
  // Shuffle the triangles and the mesh order: the product only changes by float rounding.
  std::mt19937 rng(7);
  for (mesh::TriMesh& m : s.meshes) std::shuffle(m.triangles.begin(), m.triangles.end(), rng);
  std::reverse(s.layers[0].begin(), s.layers[0].end());
  const LayerImage c = render_one(s, options(RenderOptions::Backend::cpu));
  EXPECT_LT(max_abs_diff(a.density, c.density), 1e-6);
  EXPECT_EQ(cv::countNonZero(a.mask != c.mask), 0);
}

TEST(RenderCpu, SharedEdgesCountedOnce_SplitQuadEqualsOneFactor) {
  // A flat square facing the camera, split into many triangles: every covered sample multiplies
  // exactly one factor (top-left rule), so the density is a·w_min everywhere inside.
  mesh::TriMesh quad;
  const int n = 7;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) quad.positions.push_back({-10.0f + 20.0f * i / n, 0.0f, -10.0f + 20.0f * j / n});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto v = static_cast<std::uint32_t>(j * (n + 1) + i);
      quad.triangles.push_back({v, v + 1, v + n + 2});
      quad.triangles.push_back({v, v + n + 2, v + n + 1});
    }
  camera::Camera cam;
  cam.eye = {0, 100, 0};
  cam.target = {0, 0, 0};
  cam.up = {0, 0, 1};
  cam.ortho_half_height = 12;
  cam.near = 50, cam.far = 150;
  for (auto backend : {RenderOptions::Backend::cpu, RenderOptions::Backend::gl}) {
    if (backend == RenderOptions::Backend::gl && !have_gl_backend()) continue;
    Result<std::vector<LayerImage>> r = render_layers({{&quad}}, cam, options(backend, 97, 97));
    ASSERT_TRUE(r.ok()) << r.error().message();
    const float expected = static_cast<float>(0.35 * 0.35);
    const cv::Mat& d = (*r)[0].density;
    int bad = 0;
    for (int y = 10; y < 87; ++y)
      for (int x = 10; x < 87; ++x) bad += std::abs(d.at<float>(y, x) - expected) > 1e-6f ? 1 : 0;
    EXPECT_EQ(bad, 0) << (backend == RenderOptions::Backend::gl ? "gl" : "cpu");
  }
}

TEST(RenderCpu, AnteriorViewShowsPatientRightOnImageLeft) {
  const mesh::TriMesh centre = icosphere(2, 10);
  const mesh::TriMesh marker = icosphere(2, 5, {60, 0, 0});  // patient's right
  mesh::Box3 box;
  box.add(mesh::bounds(centre));
  box.add(mesh::bounds(marker));
  for (auto [view, marker_left] : {std::pair{camera::NamedView::anterior, true}, std::pair{camera::NamedView::posterior, false}}) {
    camera::ViewSpec spec;
    spec.named = view;
    Result<camera::Camera> cam = camera::fit_camera(spec, box, 2.0);
    ASSERT_TRUE(cam.ok());
    Result<std::vector<LayerImage>> r = render_layers({{&marker}}, *cam, options(RenderOptions::Backend::cpu, 200, 100));
    ASSERT_TRUE(r.ok());
    const cv::Moments m = cv::moments((*r)[0].mask, true);
    ASSERT_GT(m.m00, 0);
    EXPECT_EQ(m.m10 / m.m00 < 100, marker_left) << camera::name(view);
  }
}

TEST(RenderCpu, RejectsBadOptionsAndIndices) {
  const mesh::TriMesh sphere = icosphere(1, 10);
  mesh::TriMesh broken = sphere;
  broken.triangles.push_back({0, 1, 9999});
  broken.source = "broken.obj";
  const SphereScene s = nested_spheres(1);
  EXPECT_FALSE(render_layers({{&sphere}}, s.camera, options(RenderOptions::Backend::cpu, 0, 10)).ok());
  RenderOptions bad_ss = options(RenderOptions::Backend::cpu);
  bad_ss.supersample = 0;
  EXPECT_FALSE(render_layers({{&sphere}}, s.camera, bad_ss).ok());
  Result<std::vector<LayerImage>> r = render_layers({{&broken}}, s.camera, options(RenderOptions::Backend::cpu));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("broken.obj"), std::string::npos) << r.error().message();
}

TEST(RenderGl, NestedSpheresCentreExact_MaxAbs1e4_OffCentre_MaxAbs001) {
  require_gl();
  const SphereScene s = nested_spheres(4);
  const LayerImage img = render_one(s, options(RenderOptions::Backend::gl));
  expect_analytic(img, s.camera, 1e-4, 0.01);
}

TEST(RenderGl, MaskIsProjectedDisc_Within1px) {
  require_gl();
  const SphereScene s = nested_spheres(3);
  expect_disc_mask(render_one(s, options(RenderOptions::Backend::gl)).mask, s.camera);
}

TEST(RenderGl, GlMatchesCpu_MaxAbs002) {
  require_gl();
  const SphereScene s = nested_spheres(3);
  const LayerImage gl = render_one(s, options(RenderOptions::Backend::gl));
  const LayerImage cpu = render_one(s, options(RenderOptions::Backend::cpu));
  EXPECT_LE(max_abs_diff(gl.density, cpu.density), 0.02);
  EXPECT_LE(cv::countNonZero(gl.mask != cpu.mask), 4);
}

TEST(RenderGl, PerspectiveGlMatchesCpu_MaxAbs002) {
  require_gl();
  const SphereScene s = nested_spheres(3, camera::Projection::perspective);
  const LayerImage gl = render_one(s, options(RenderOptions::Backend::gl));
  const LayerImage cpu = render_one(s, options(RenderOptions::Backend::cpu));
  EXPECT_LE(max_abs_diff(gl.density, cpu.density), 0.02);
  EXPECT_LE(cv::countNonZero(gl.mask != cpu.mask), 4);
  // At the centre the ray meets each sphere at normal incidence in perspective too.
  EXPECT_NEAR(gl.density.at<float>(kSize / 2, kSize / 2), 1.0 - std::pow(fragment_factor(1.0, {}), 6.0), 1e-3);
}

TEST(RenderGl, TiledPageMatchesCpu_MaxAbs002) {
  // 2100 px × 2 supersampling exceeds the 4096 px tile limit: the page is drawn in two tiles.
  require_gl();
  SphereScene s = nested_spheres(2);
  camera::ViewSpec spec;
  mesh::Box3 box;
  box.add(mesh::bounds(s.meshes[0]));
  Result<camera::Camera> cam = camera::fit_camera(spec, box, 2100.0 / 40.0);
  ASSERT_TRUE(cam.ok());
  s.camera = *cam;
  s.camera.ortho_half_height /= 6;  // a horizontal strip through the centre
  const RenderOptions o = options(RenderOptions::Backend::gl, 2100, 40);
  Result<std::vector<LayerImage>> gl = render_layers(s.layers, s.camera, o);
  RenderOptions oc = o;
  oc.backend = RenderOptions::Backend::cpu;
  Result<std::vector<LayerImage>> cpu = render_layers(s.layers, s.camera, oc);
  ASSERT_TRUE(gl.ok()) << gl.error().message();
  ASSERT_TRUE(cpu.ok());
  EXPECT_LE(max_abs_diff((*gl)[0].density, (*cpu)[0].density), 0.02);
  EXPECT_GT(cv::countNonZero((*gl)[0].mask), 1000);
  EXPECT_LE(cv::countNonZero((*gl)[0].mask != (*cpu)[0].mask), 8);
}

TEST(RenderGl, RowsReadBackInBandsMatchCpu_MaxAbs002) {
  // 300 rows are read back as bands of 128, 128 and 44 rows; the disc (rows ~123-177) crosses the
  // first seam, so a band placed a row off or upside down differs from the CPU reference.
  require_gl();
  SphereScene s = nested_spheres(2);
  camera::ViewSpec spec;
  mesh::Box3 box;
  box.add(mesh::bounds(s.meshes[0]));
  Result<camera::Camera> cam = camera::fit_camera(spec, box, 60.0 / 300.0);
  ASSERT_TRUE(cam.ok());
  s.camera = *cam;
  const RenderOptions o = options(RenderOptions::Backend::gl, 60, 300);
  Result<std::vector<LayerImage>> gl = render_layers(s.layers, s.camera, o);
  RenderOptions oc = o;
  oc.backend = RenderOptions::Backend::cpu;
  Result<std::vector<LayerImage>> cpu = render_layers(s.layers, s.camera, oc);
  ASSERT_TRUE(gl.ok()) << gl.error().message();
  ASSERT_TRUE(cpu.ok());
  EXPECT_LE(max_abs_diff((*gl)[0].density, (*cpu)[0].density), 0.02);
  EXPECT_GT(cv::countNonZero((*gl)[0].mask), 1000);
  EXPECT_LE(cv::countNonZero((*gl)[0].mask != (*cpu)[0].mask), 8);
}

TEST(RenderGl, SeveralLayersShareOneContext) {
  require_gl();
  const SphereScene s = nested_spheres(2);
  const mesh::TriMesh small = icosphere(2, 10);
  std::vector<std::vector<const mesh::TriMesh*>> layers = {s.layers[0], {&small}, {}};
  Result<std::vector<LayerImage>> r = render_layers(layers, s.camera, options(RenderOptions::Backend::gl));
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->size(), 3u);
  EXPECT_GT(cv::countNonZero((*r)[0].mask), cv::countNonZero((*r)[1].mask));
  EXPECT_EQ(cv::countNonZero((*r)[2].mask), 0);  // an empty layer renders as blank paper
  EXPECT_NEAR((*r)[1].density.at<float>(kSize / 2, kSize / 2), 1.0 - std::pow(fragment_factor(1.0, {}), 2.0), 1e-4);
}

}  // namespace
}  // namespace ae::render
