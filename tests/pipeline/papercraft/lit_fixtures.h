// SPDX-License-Identifier: GPL-2.0-or-later
// A hand-made textured net for the lit-render tests: a 40 mm cube paper mesh, each of its 12
// triangles its own piece on page 1 (a 4 x 3 grid of 40 mm right triangles), and a texture that
// paints chosen cube sides with chosen inks, with a mask per layer where its ink is.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/lit_render.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft::test {

/// Cube sides by outward normal.
enum class Side { px, nx, py, ny, pz, nz };

/// The 40 mm cube centred at the origin, CCW seen from outside; faces 2s and 2s+1 make side s.
inline mesh::TriMesh cube() {
  mesh::TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) ? 20.f : -20.f, (i & 2) ? 20.f : -20.f, (i & 4) ? 20.f : -20.f});
  // Each side's corners counter-clockwise seen from outside.
  const std::array<std::array<std::uint32_t, 4>, 6> sides = {{
      {1, 3, 7, 5},  // +x
      {0, 4, 6, 2},  // -x
      {2, 6, 7, 3},  // +y
      {0, 1, 5, 4},  // -y
      {4, 5, 7, 6},  // +z
      {0, 2, 3, 1},  // -z
  }};
  for (const auto& s : sides) {
    m.triangles.push_back({s[0], s[1], s[2]});
    m.triangles.push_back({s[0], s[2], s[3]});
  }
  m.source = "cube";
  return m;
}

/// Each face its own piece on page 1: face f in cell (f % 4, f / 4) of 50 mm, a 40 mm right
/// triangle (the texture coordinates; the render does not care that they are not congruent).
inline Net cube_net() {
  Net net;
  for (std::uint32_t f = 0; f < 12; ++f) {
    const double x = 10 + 50.0 * (f % 4), y = 10 + 50.0 * (f / 4);
    net.corners.push_back({Vec2d{x, y + 40}, Vec2d{x + 40, y + 40}, Vec2d{x, y}});
    net.face_piece.push_back(int(f));
    net.pieces.push_back(Piece{int(f) + 1, {f}, 1});
  }
  net.pages = 1;
  return net;
}

constexpr int kDpi = 50;

inline cv::Mat blank_page() {
  const int w = int(std::lround(210 / 25.4 * kDpi)), h = int(std::lround(297 / 25.4 * kDpi));
  return cv::Mat(h, w, CV_32FC3, cv::Scalar::all(0));
}

// The page pixels of a face's triangle, with 2 px of bleed.
inline void fill_face(cv::Mat& image, const Net& net, std::uint32_t face, const cv::Scalar& value) {
  std::vector<cv::Point> poly;
  for (const Vec2d& c : net.corners[face])
    poly.emplace_back(int(std::lround(c[0] * kDpi / 25.4)), int(std::lround(c[1] * kDpi / 25.4)));
  cv::fillConvexPoly(image, poly, value);
  cv::polylines(image, poly, true, value, 4);
}

struct PaintedSide {
  Side side;
  std::array<float, 3> cmy;  // ink painted on it
  int layer = -1;            // which layer's mask it is in (−1: none)
};

/// The texture: painted sides, masks for `layers` layers (page 1 only).
inline PageTextures cube_texture(const Net& net, const std::vector<PaintedSide>& painted, int layers) {
  PageTextures t;
  t.dpi = kDpi;
  t.pages.push_back(blank_page());
  for (int l = 0; l < layers; ++l) t.layer_masks.push_back({cv::Mat(t.pages[0].size(), CV_8UC1, cv::Scalar(0))});
  for (const PaintedSide& p : painted)
    for (std::uint32_t k = 0; k < 2; ++k) {
      const std::uint32_t face = 2 * std::uint32_t(p.side) + k;
      fill_face(t.pages[0], net, face, cv::Scalar(p.cmy[0], p.cmy[1], p.cmy[2]));
      if (p.layer >= 0) fill_face(t.layer_masks[std::size_t(p.layer)][0], net, face, cv::Scalar(255));
    }
  return t;
}

/// Seen from the front (anterior: the +y side), turned so that +x... three sides show: +y, the
/// patient's left (-x) and the top (+z).
inline ViewOptions three_sides_view(int height = 240) {
  ViewOptions o;
  o.view.azimuth_deg = 30;
  o.view.elevation_deg = 25;
  o.image_height = height;
  return o;
}

}  // namespace ae::papercraft::test
