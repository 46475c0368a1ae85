// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/render/layer_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "common/parallel/parallel_for.h"

namespace ae::render::detail {
namespace {

using Vec3 = std::array<double, 3>;

Vec3 face_normal_unnormalised(const mesh::Vec3f& a, const mesh::Vec3f& b, const mesh::Vec3f& c) {
  const Vec3 u{double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
  const Vec3 v{double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

Result<LayerGeometry> build_layer_geometry(const std::vector<const mesh::TriMesh*>& meshes) {
  LayerGeometry g;
  std::size_t nv = 0, nf = 0;
  for (const mesh::TriMesh* m : meshes)
    if (m != nullptr) nv += m->positions.size(), nf += m->triangles.size();
  g.vertices.reserve(nv * 6);
  g.indices.reserve(nf * 3);

  for (const mesh::TriMesh* m : meshes) {
    if (m == nullptr || m->triangles.empty()) continue;
    const std::size_t n = m->positions.size();
    std::vector<Vec3> sum(n, Vec3{0, 0, 0});
    std::vector<Vec3> fallback(n, Vec3{0, 0, 0});  // some adjacent face's normal
    for (std::size_t f = 0; f < m->triangles.size(); ++f) {
      const mesh::Triangle& t = m->triangles[f];
      if (t[0] >= n || t[1] >= n || t[2] >= n)
        return fail("failed to prepare mesh " + (m->source.empty() ? std::string("(unnamed)") : m->source) +
                    " for rendering: triangle " + std::to_string(f) + " has a vertex index out of range");
      const Vec3 fn = face_normal_unnormalised(m->positions[t[0]], m->positions[t[1]], m->positions[t[2]]);
      for (std::uint32_t i : t) {
        for (int k = 0; k < 3; ++k) sum[i][static_cast<std::size_t>(k)] += fn[static_cast<std::size_t>(k)];
        if (norm(fallback[i]) == 0) fallback[i] = fn;
      }
    }
    const auto base = static_cast<std::uint32_t>(g.vertices.size() / 6);
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 nn = sum[i];
      double l = norm(nn);
      if (l < 1e-12 * std::max(1.0, norm(fallback[i]))) nn = fallback[i], l = norm(nn);
      const mesh::Vec3f& p = m->positions[i];
      g.vertices.insert(g.vertices.end(), {p[0], p[1], p[2]});
      for (int k = 0; k < 3; ++k)
        g.vertices.push_back(l > 0 ? static_cast<float>(nn[static_cast<std::size_t>(k)] / l) : 0.0f);
    }
    for (const mesh::Triangle& t : m->triangles)
      for (std::uint32_t i : t) g.indices.push_back(base + i);
  }
  return g;
}

void parallel_chunks(int count, const std::function<void(int, int)>& fn) {
  if (count <= 0) return;
  const int threads = static_cast<int>(std::min(16u, parallel::worker_limit()));
  const int chunks = std::clamp(count / 64, 1, threads);  // small jobs stay on the calling thread
  parallel::parallel_for(static_cast<std::size_t>(chunks), [&](std::size_t i) {
    const auto c = static_cast<long long>(i);
    fn(static_cast<int>(count * c / chunks), static_cast<int>(count * (c + 1) / chunks));
  });
}

void resolve_samples(const float* top_left, std::ptrdiff_t row_stride, int s, const PixelRect& rect, cv::Mat& density,
                     cv::Mat& mask) {
  const float inv = 1.0f / static_cast<float>(s * s);
  const int half = (s * s + 1) / 2;
  for (int y = 0; y < rect.height; ++y) {
    float* drow = density.ptr<float>(rect.y0 + y) + rect.x0;
    std::uint8_t* mrow = mask.ptr<std::uint8_t>(rect.y0 + y) + rect.x0;
    for (int x = 0; x < rect.width; ++x) {
      float t_sum = 0;
      int covered = 0;
      for (int j = 0; j < s; ++j) {
        const float* p = top_left + 2 * (static_cast<std::ptrdiff_t>(y * s + j) * row_stride + x * s);
        for (int i = 0; i < s; ++i) {
          t_sum += p[2 * i];
          covered += p[2 * i + 1] < 0.5f ? 1 : 0;
        }
      }
      drow[x] = std::clamp(1.0f - t_sum * inv, 0.0f, 1.0f);
      mrow[x] = covered >= half ? 255 : 0;
    }
  }
}

}  // namespace ae::render::detail
