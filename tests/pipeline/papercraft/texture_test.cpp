// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <opencv2/imgproc.hpp>

#include "pipeline/papercraft/flatten.h"
#include "tests/pipeline/papercraft/texture_fixtures.h"

namespace ae::papercraft {
namespace {

using testing::Vec3d;

constexpr double kHalf = 20;  // the paper box [-20, 20]³
constexpr int kDpi = 50;
constexpr double kPxPerMm = kDpi / 25.4;

TextureOptions small_options() {
  TextureOptions o;
  o.dpi = kDpi;
  o.supersample = 2;
  return o;
}

struct Scene {
  mesh::TriMesh paper = testing::box_mesh(kHalf);
  Net net = testing::one_piece_per_face(paper, 65, 8);  // 12 faces on 2 pages
  std::vector<mesh::TriMesh> structures;
  std::vector<mesh::TriMesh> wrapped;
  std::vector<optics::Ink> inks;
  std::vector<std::vector<const mesh::TriMesh*>> layers() const {
    std::vector<std::vector<const mesh::TriMesh*>> out;
    for (const mesh::TriMesh& m : structures) out.push_back({&m});
    return out;
  }
  void add(mesh::TriMesh structure, optics::Ink ink) {
    structures.push_back(std::move(structure));
    wrapped.push_back(paper);  // projected straight through the paper face
    inks.push_back(ink);
  }
  Result<NetTexture> texture(const TextureOptions& o = small_options()) const {
    return texture_net(net, paper, wrapped, layers(), inks, o);
  }
};

Vec3d corner3(const mesh::TriMesh& m, std::uint32_t f, int i) {
  const auto& p = m.positions[m.triangles[f][std::size_t(i)]];
  return {p[0], p[1], p[2]};
}

Vec3d face_normal(const mesh::TriMesh& m, std::uint32_t f) {
  const Vec3d a = corner3(m, f, 0), b = corner3(m, f, 1), c = corner3(m, f, 2);
  const Vec3d e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  Vec3d n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return {n[0] / l, n[1] / l, n[2] / l};
}

/// A point of face f at barycentric (u, v, 1 − u − v): in 3D, and on its page (mm).
struct FacePoint {
  Vec3d p3;
  Vec2d page;
};
FacePoint face_point(const Scene& s, std::uint32_t f, double u, double v) {
  const double w = 1 - u - v;
  const Vec3d a = corner3(s.paper, f, 0), b = corner3(s.paper, f, 1), c = corner3(s.paper, f, 2);
  const auto& k = s.net.corners[f];
  return {{u * a[0] + v * b[0] + w * c[0], u * a[1] + v * b[1] + w * c[1], u * a[2] + v * b[2] + w * c[2]},
          {u * k[0][0] + v * k[1][0] + w * k[2][0], u * k[0][1] + v * k[1][1] + w * k[2][1]}};
}

int page_of(const Net& net, std::uint32_t f) { return net.pieces[std::size_t(net.face_piece[f])].page; }

cv::Point pixel(Vec2d mm) { return {int(std::floor(mm[0] * kPxPerMm)), int(std::floor(mm[1] * kPxPerMm))}; }

/// Ink pixels of a layer mask inside face f (sampled on a barycentric grid).
int inked_samples(const Scene& s, const NetTexture& t, std::size_t layer, std::uint32_t f, int* total = nullptr) {
  int inked = 0, n = 0;
  for (int i = 1; i < 20; ++i)
    for (int j = 1; i + j < 20; ++j) {
      const FacePoint fp = face_point(s, f, i / 20.0, j / 20.0);
      inked += t.layer_masks[layer][std::size_t(page_of(s.net, f) - 1)].at<std::uint8_t>(pixel(fp.page)) != 0;
      ++n;
    }
  if (total) *total = n;
  return inked;
}

TEST(TextureNet, CentredSphereIsADiscOnEveryFaceInCyanOnly) {
  Scene s;
  const double r = 12;
  s.add(testing::sphere_mesh({0, 0, 0}, r), optics::Ink::cyan);
  auto t = s.texture();
  ASSERT_TRUE(t.ok()) << t.error().message();
  ASSERT_EQ(t->print.pages.size(), 2u);
  ASSERT_EQ(t->layer_masks.size(), 1u);
  ASSERT_EQ(t->layer_masks[0].size(), 2u);
  EXPECT_EQ(t->print.dpi, kDpi);
  const cv::Size page(int(std::lround(210 / 25.4 * kDpi)), int(std::lround(297 / 25.4 * kDpi)));
  for (const cv::Mat& p : t->print.pages) {
    EXPECT_EQ(p.type(), CV_32FC3);
    EXPECT_EQ(p.size(), page);
  }
  EXPECT_TRUE(t->flattened_faces.empty());
  for (std::uint32_t f = 0; f < s.paper.triangles.size(); ++f) {
    const Vec3d n = face_normal(s.paper, f);
    const cv::Mat& cmy = t->print.pages[std::size_t(page_of(s.net, f) - 1)];
    const cv::Mat& mask = t->layer_masks[0][std::size_t(page_of(s.net, f) - 1)];
    int inside = 0;
    for (int i = 1; i < 30; ++i)
      for (int j = 1; i + j < 30; ++j) {
        const FacePoint fp = face_point(s, f, i / 30.0, j / 30.0);
        const double along = fp.p3[0] * n[0] + fp.p3[1] * n[1] + fp.p3[2] * n[2];
        const double radial =
            std::sqrt(std::max(0.0, fp.p3[0] * fp.p3[0] + fp.p3[1] * fp.p3[1] + fp.p3[2] * fp.p3[2] - along * along));
        const cv::Vec3f ink = cmy.at<cv::Vec3f>(pixel(fp.page));
        EXPECT_EQ(ink[1], 0.0f) << "magenta on face " << f;
        EXPECT_EQ(ink[2], 0.0f) << "yellow on face " << f;
        if (radial < r - 1.5) {  // well inside the disc: the structure's ink (at least the brighten floor)
          ++inside;
          EXPECT_EQ(mask.at<std::uint8_t>(pixel(fp.page)), 255) << "face " << f << " radial " << radial;
          EXPECT_GE(ink[0], 0.5f) << "face " << f << " radial " << radial;
        } else if (radial > r + 1.5) {  // well outside: bare paper
          EXPECT_EQ(mask.at<std::uint8_t>(pixel(fp.page)), 0) << "face " << f << " radial " << radial;
          EXPECT_EQ(ink[0], 0.0f) << "face " << f << " radial " << radial;
        }
      }
    EXPECT_GT(inside, 20) << "face " << f << " shows too little of the disc";
  }
  // Bare paper far from every face.
  EXPECT_EQ(t->print.pages[0].at<cv::Vec3f>(2, 2), cv::Vec3f(0, 0, 0));
}

TEST(TextureNet, DepthLimitKeepsAOneSidedStructureOffTheFarSide) {
  Scene s;
  s.add(testing::sphere_mesh({12, 0, 0}, 6), optics::Ink::magenta);
  auto t = s.texture();
  ASSERT_TRUE(t.ok()) << t.error().message();
  int plus_x = 0, minus_x = 0;
  for (std::uint32_t f = 0; f < s.paper.triangles.size(); ++f) {
    const Vec3d n = face_normal(s.paper, f);
    if (n[0] > 0.9) plus_x += inked_samples(s, *t, 0, f);
    if (n[0] < -0.9) minus_x += inked_samples(s, *t, 0, f);
  }
  EXPECT_GT(plus_x, 10);
  EXPECT_EQ(minus_x, 0) << "the +x structure is mirrored onto the -x side";
  // Without the depth limit (the whole thickness) it would show on -x: the check above can fail.
  TextureOptions deep = small_options();
  deep.depth_fraction = 1;
  auto all = s.texture(deep);
  ASSERT_TRUE(all.ok()) << all.error().message();
  int minus_x_deep = 0;
  for (std::uint32_t f = 0; f < s.paper.triangles.size(); ++f)
    if (face_normal(s.paper, f)[0] < -0.9) minus_x_deep += inked_samples(s, *all, 0, f);
  EXPECT_GT(minus_x_deep, 10);
  // A magenta scene prints magenta only.
  for (const cv::Mat& p : t->print.pages) {
    std::vector<cv::Mat> ch;
    cv::split(p, ch);
    EXPECT_EQ(cv::countNonZero(ch[0]), 0);
    EXPECT_EQ(cv::countNonZero(ch[2]), 0);
    EXPECT_GT(cv::countNonZero(ch[1]), 0);
  }
  // max_depth_mm caps the depth too.
  TextureOptions capped = deep;
  capped.max_depth_mm = 10;  // from x = +20 the +x face reaches x = 10 only: the sphere spans 6..18
  auto cap = s.texture(capped);
  ASSERT_TRUE(cap.ok()) << cap.error().message();
  int minus_x_capped = 0;
  for (std::uint32_t f = 0; f < s.paper.triangles.size(); ++f)
    if (face_normal(s.paper, f)[0] < -0.9) minus_x_capped += inked_samples(s, *cap, 0, f);
  EXPECT_EQ(minus_x_capped, 0);
}

TEST(TextureNet, TwoLayersKeepTheirOwnMasksAndInks) {
  Scene s;
  s.add(testing::sphere_mesh({0, 0, 0}, 12), optics::Ink::cyan);
  s.add(testing::sphere_mesh({12, 0, 0}, 5), optics::Ink::yellow);
  auto t = s.texture();
  ASSERT_TRUE(t.ok()) << t.error().message();
  ASSERT_EQ(t->layer_masks.size(), 2u);
  for (std::uint32_t f = 0; f < s.paper.triangles.size(); ++f) {
    EXPECT_GT(inked_samples(s, *t, 0, f), 0) << "cyan disc missing on face " << f;
    if (face_normal(s.paper, f)[0] < -0.9) {
      EXPECT_EQ(inked_samples(s, *t, 1, f), 0) << "face " << f;
    }
  }
  // Where only cyan lies, only C; where both, C and Y (multiplied), never M.
  for (const cv::Mat& p : t->print.pages) {
    std::vector<cv::Mat> ch;
    cv::split(p, ch);
    EXPECT_EQ(cv::countNonZero(ch[1]), 0);
    EXPECT_GT(cv::countNonZero(ch[0]), 0);
  }
  int yellow = 0;
  for (const cv::Mat& p : t->print.pages) {
    std::vector<cv::Mat> ch;
    cv::split(p, ch);
    yellow += cv::countNonZero(ch[2]);
  }
  EXPECT_GT(yellow, 0);
}

TEST(TextureNet, BleedExtendsPastTheFaceEdge) {
  Scene s;
  s.add(testing::sphere_mesh({0, 0, 0}, 12), optics::Ink::cyan);
  TextureOptions o = small_options();
  o.bleed_mm = 1.5;
  auto t = s.texture(o);
  ASSERT_TRUE(t.ok()) << t.error().message();
  TextureOptions none = o;
  none.bleed_mm = 0;
  auto bare = s.texture(none);
  ASSERT_TRUE(bare.ok()) << bare.error().message();
  // Each box side's diagonal runs through the disc's centre: just outside that edge of either
  // triangle the face's own view continues the disc.
  int checked = 0;
  for (std::uint32_t f = 0; f < s.paper.triangles.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const Vec3d a = corner3(s.paper, f, i), b = corner3(s.paper, f, (i + 1) % 3);
      if (std::abs(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) - 2 * kHalf * std::sqrt(2.0)) > 1e-3) continue;
      const Vec2d pa = s.net.corners[f][std::size_t(i)], pb = s.net.corners[f][std::size_t((i + 1) % 3)];
      const Vec2d mid{(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2};
      const Vec2d third = s.net.corners[f][std::size_t((i + 2) % 3)];
      double ox = mid[0] - third[0], oy = mid[1] - third[1];
      // outward = away from the third corner, perpendicular to the edge
      const double ex = pb[0] - pa[0], ey = pb[1] - pa[1], el = std::hypot(ex, ey);
      double nx = -ey / el, ny = ex / el;
      if (nx * ox + ny * oy < 0) nx = -nx, ny = -ny;
      const cv::Mat& mask = t->layer_masks[0][std::size_t(page_of(s.net, f) - 1)];
      const cv::Mat& bare_mask = bare->layer_masks[0][std::size_t(page_of(s.net, f) - 1)];
      const cv::Mat& cmy = t->print.pages[std::size_t(page_of(s.net, f) - 1)];
      const Vec2d near{mid[0] + 1.1 * nx, mid[1] + 1.1 * ny}, far{mid[0] + 2.6 * nx, mid[1] + 2.6 * ny};
      EXPECT_EQ(mask.at<std::uint8_t>(pixel(near)), 255) << "no bleed 1.1 mm outside face " << f;
      EXPECT_GE(cmy.at<cv::Vec3f>(pixel(near))[0], 0.5f) << "face " << f;
      EXPECT_EQ(bare_mask.at<std::uint8_t>(pixel(near)), 0) << "bleed 0 still paints outside face " << f;
      EXPECT_EQ(mask.at<std::uint8_t>(pixel(far)), 0) << "bleed reaches 2.6 mm outside face " << f;
      ++checked;
    }
  EXPECT_EQ(checked, 12);  // one diagonal per triangle
}

TEST(Flatten, FindsADeliberatelyCorruptedFace) {
  Scene s;
  s.add(testing::sphere_mesh({0, 0, 0}, 12), optics::Ink::cyan);
  TextureOptions o = small_options();
  o.flatten.enabled = false;
  auto t = s.texture(o);
  ASSERT_TRUE(t.ok()) << t.error().message();
  std::vector<cv::Mat> masks;
  for (const cv::Mat& m : t->layer_masks[0]) masks.push_back(m.clone());
  EXPECT_TRUE(faces_to_flatten(seam_disagreement(s.net, s.paper, masks, kPxPerMm, o.flatten), o.flatten).empty());
  // Invert face 5's texture (a tile that shows paper where its neighbours show the structure).
  const std::uint32_t bad = 5;
  cv::Mat& m = masks[std::size_t(page_of(s.net, bad) - 1)];
  cv::Mat inside(m.size(), CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> pts;
  for (const Vec2d& c : s.net.corners[bad]) pts.push_back(pixel(c));
  cv::fillConvexPoly(inside, pts, cv::Scalar(255));
  cv::Mat inverted = 255 - m;
  inverted.copyTo(m, inside);
  const auto scores = seam_disagreement(s.net, s.paper, masks, kPxPerMm, o.flatten);
  EXPECT_GT(scores[bad], 0.5);
  EXPECT_EQ(faces_to_flatten(scores, o.flatten), std::vector<std::uint32_t>{bad});
}

TEST(TextureNet, DegenerateWrappedTriangleFallsBackAndIsListed) {
  Scene s;
  s.add(testing::sphere_mesh({0, 0, 0}, 12), optics::Ink::cyan);
  // Collapse wrapped vertex 1 onto vertex 0: the faces on edge 0-1 become degenerate.
  s.wrapped[0].positions[1] = s.wrapped[0].positions[0];
  auto t = s.texture();
  ASSERT_TRUE(t.ok()) << t.error().message();
  for (std::uint32_t f = 0; f < s.paper.triangles.size(); ++f) {
    const auto& tri = s.paper.triangles[f];
    const bool has0 = tri[0] == 0 || tri[1] == 0 || tri[2] == 0, has1 = tri[0] == 1 || tri[1] == 1 || tri[2] == 1;
    if (has0 && has1) {
      EXPECT_TRUE(std::find(t->flattened_faces.begin(), t->flattened_faces.end(), f) != t->flattened_faces.end())
          << "degenerate face " << f << " not listed";
    }
  }
  EXPECT_FALSE(t->flattened_faces.empty());
}

TEST(TextureNet, RejectsBadInput) {
  Scene s;
  s.add(testing::sphere_mesh({0, 0, 0}, 12), optics::Ink::cyan);
  auto expect_error = [](const Result<NetTexture>& r, const std::string& words) {
    ASSERT_FALSE(r.ok()) << "expected an error with \"" << words << "\"";
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(r.error().message().find(words), std::string::npos) << r.error().message();
  };
  {
    Scene b = s;
    std::swap(b.wrapped[0].triangles[0], b.wrapped[0].triangles[1]);
    expect_error(b.texture(), "connectivity");
    b.wrapped[0].positions.pop_back();
    expect_error(b.texture(), "connectivity");
  }
  {
    Scene b = s;
    b.wrapped[0].positions[3][1] = std::numeric_limits<float>::quiet_NaN();
    expect_error(b.texture(), "wrapped mesh of layer 0: vertex 3 is not finite");
  }
  {
    Scene b = s;
    b.paper.positions[2][0] = std::numeric_limits<float>::infinity();
    b.wrapped[0] = b.paper;
    expect_error(b.texture(), "paper mesh: vertex 2 is not finite");
  }
  {
    Scene b = s;
    b.structures[0].positions[7][2] = std::numeric_limits<float>::quiet_NaN();
    expect_error(b.texture(), "mesh 0 of layer 0: vertex 7 is not finite");
  }
  {
    Scene b = s;
    b.net.pieces[4].page = 0;
    expect_error(b.texture(), "piece 5 is on page 0");
    b.net.pages = 0;
    expect_error(b.texture(), "not packed");
  }
  {
    Scene b = s;
    b.net.corners[2][1][0] = 500;
    expect_error(b.texture(), "face 2 has a corner at (500");
    b.net.corners[2][1][0] = std::numeric_limits<double>::quiet_NaN();
    expect_error(b.texture(), "face 2 has a corner");
  }
  {
    Scene b = s;
    b.net.corners.pop_back();
    expect_error(b.texture(), "the net has 11 faces, the paper mesh 12");
  }
  {
    Scene b = s;
    b.inks.push_back(optics::Ink::magenta);
    expect_error(b.texture(), "1 layers, 1 wrapped meshes and 2 inks");
    b.structures.clear();
    b.wrapped.clear();
    b.inks.clear();
    expect_error(b.texture(), "no layers");
  }
  for (int dpi : {0, -5, 9, 601, 100000}) {
    TextureOptions o = small_options();
    o.dpi = dpi;
    expect_error(s.texture(o), "dpi " + std::to_string(dpi) + " is outside 10..600");
  }
  for (double bleed : {-1.0, 6.0, std::numeric_limits<double>::quiet_NaN()}) {
    TextureOptions o = small_options();
    o.bleed_mm = bleed;
    expect_error(s.texture(o), "bleed");
  }
  for (double f : {0.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    TextureOptions o = small_options();
    o.depth_fraction = f;
    expect_error(s.texture(o), "depth fraction");
  }
  {
    TextureOptions o = small_options();
    o.max_depth_mm = std::numeric_limits<double>::infinity();
    expect_error(s.texture(o), "max depth");
    o = small_options();
    o.front_mm = -1;
    expect_error(s.texture(o), "front");
    o = small_options();
    o.supersample = 0;
    expect_error(s.texture(o), "supersample 0");
    o = small_options();
    o.flatten.max_disagreement = 2;
    expect_error(s.texture(o), "flatten threshold");
  }
}

}  // namespace
}  // namespace ae::papercraft
