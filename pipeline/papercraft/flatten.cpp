// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/flatten.h"

#include <algorithm>
#include <cmath>

namespace ae::papercraft {
namespace {

/// Which corner (0..2) of `tri` is vertex v; 3 when none.
int corner_of(const mesh::Triangle& tri, std::uint32_t v) {
  for (int i = 0; i < 3; ++i)
    if (tri[std::size_t(i)] == v) return i;
  return 3;
}

/// The mask value at page point p (mm); -1 outside the raster.
int mask_at(const cv::Mat& mask, Vec2d p, double px_per_mm) {
  const int x = int(std::floor(p[0] * px_per_mm)), y = int(std::floor(p[1] * px_per_mm));
  if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) return -1;
  return mask.at<std::uint8_t>(y, x) >= 128 ? 1 : 0;
}

/// Sample points along the edge from corner a to corner b of a face, moved `inset` mm towards
/// the face's centroid (so they read the face's own texture, not its neighbour's).
Vec2d edge_sample(const std::array<Vec2d, 3>& c, int a, int b, double t, double inset) {
  const Vec2d& pa = c[std::size_t(a)];
  const Vec2d& pb = c[std::size_t(b)];
  const Vec2d centroid{(c[0][0] + c[1][0] + c[2][0]) / 3, (c[0][1] + c[1][1] + c[2][1]) / 3};
  const Vec2d p{pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])};
  const double dx = centroid[0] - p[0], dy = centroid[1] - p[1];
  const double d = std::hypot(dx, dy);
  if (d <= inset || d == 0) return centroid;
  return {p[0] + dx / d * inset, p[1] + dy / d * inset};
}

}  // namespace

std::vector<double> seam_disagreement(const Net& net, const mesh::TriMesh& paper,
                                      const std::vector<cv::Mat>& page_masks, double px_per_mm,
                                      const FlattenOptions& options) {
  const std::size_t faces = net.corners.size();
  std::vector<double> sum(faces, 0.0);
  std::vector<int> count(faces, 0);
  const int samples = std::clamp(options.samples_per_edge, 2, 1000);
  const double inset = std::max(options.inset_mm, 1.5 / px_per_mm);
  auto page_mask = [&](std::uint32_t face) -> const cv::Mat* {
    if (face >= net.face_piece.size()) return nullptr;
    const int piece = net.face_piece[face];
    if (piece < 0 || std::size_t(piece) >= net.pieces.size()) return nullptr;
    const int page = net.pieces[std::size_t(piece)].page;
    if (page < 1 || std::size_t(page) > page_masks.size()) return nullptr;
    return &page_masks[std::size_t(page - 1)];
  };
  for (const NetEdge& e : net.edges) {
    const auto [fa, fb] = e.faces;
    if (fa >= faces || fb >= faces || fa >= paper.triangles.size() || fb >= paper.triangles.size()) continue;
    const int a0 = corner_of(paper.triangles[fa], e.vertices[0]), a1 = corner_of(paper.triangles[fa], e.vertices[1]);
    const int b0 = corner_of(paper.triangles[fb], e.vertices[0]), b1 = corner_of(paper.triangles[fb], e.vertices[1]);
    const cv::Mat* ma = page_mask(fa);
    const cv::Mat* mb = page_mask(fb);
    if (a0 > 2 || a1 > 2 || b0 > 2 || b1 > 2 || !ma || !mb) continue;
    int compared = 0, differ = 0;
    for (int s = 0; s < samples; ++s) {
      const double t = (s + 0.5) / samples;  // the same 3D point on both faces, vertex 0 -> vertex 1
      const int va = mask_at(*ma, edge_sample(net.corners[fa], a0, a1, t, inset), px_per_mm);
      const int vb = mask_at(*mb, edge_sample(net.corners[fb], b0, b1, t, inset), px_per_mm);
      if (va < 0 || vb < 0) continue;
      ++compared;
      differ += va != vb;
    }
    if (compared == 0) continue;
    const double mismatch = double(differ) / compared;
    sum[fa] += mismatch, ++count[fa];
    sum[fb] += mismatch, ++count[fb];
  }
  std::vector<double> score(faces, 0.0);
  for (std::size_t f = 0; f < faces; ++f)
    if (count[f] > 0) score[f] = sum[f] / count[f];
  return score;
}

std::vector<std::uint32_t> faces_to_flatten(const std::vector<double>& scores, const FlattenOptions& options) {
  std::vector<std::uint32_t> out;
  for (std::size_t f = 0; f < scores.size(); ++f)
    if (scores[f] > options.max_disagreement) out.push_back(std::uint32_t(f));
  return out;
}

}  // namespace ae::papercraft
