// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/render/cpu_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/parallel/parallel_for.h"

namespace ae::render::detail {
namespace {

constexpr int kSubBits = 8;  // fixed point: 1/256 of a sample, as GL rasterisers use
constexpr std::int64_t kOne = std::int64_t{1} << kSubBits;
constexpr int kBandRows = 16;  // output rows per parallel work item

struct ClipVertex {
  std::array<double, 4> clip;  // x, y, z, w
  std::array<double, 6> attr;  // normal (3), position (3)
};

/// A triangle ready to rasterise: fixed-point sample coordinates and perspective-divided attributes.
struct Setup {
  std::array<std::int64_t, 3> x, y;
  std::int64_t area;
  std::array<std::array<double, 7>, 3> attr;  // n/w, p/w, 1/w
  int sx0, sx1, sy0, sy1;                     // inclusive sample bounds
};

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

class SetupBuilder {
 public:
  SetupBuilder(const std::array<double, 16>& vp, int ws, int hs) : vp_{vp}, ws_{ws}, hs_{hs} {
    // Guard band: keep window coordinates within ±2^21 samples so edge products fit in int64.
    guard_ = std::ldexp(1.0, 21) / std::max(ws, hs);
    planes_ = {{{0, 0, 1, 1},            // near: z + w >= 0
                {0, 0, -1, 1},           // far: w - z >= 0
                {-1, 0, 0, guard_},      // x <= g w
                {1, 0, 0, guard_},       // x >= -g w
                {0, -1, 0, guard_},      // y <= g w
                {0, 1, 0, guard_}}};     // y >= -g w
  }

  void add_triangle(const float* v0, const float* v1, const float* v2, std::vector<Setup>& out) const {
    std::array<ClipVertex, 3> tri{transform(v0), transform(v1), transform(v2)};
    std::uint32_t outside_any = 0;
    for (std::size_t p = 0; p < planes_.size(); ++p) {
      int outside = 0;
      for (const ClipVertex& v : tri) outside += distance(p, v) < 0 ? 1 : 0;
      if (outside == 3) return;  // entirely outside one plane
      if (outside > 0) outside_any |= 1u << p;
    }
    if (outside_any == 0) {
      emit(tri[0], tri[1], tri[2], out);
      return;
    }
    // Sutherland-Hodgman against the planes some vertex fails, then a fan.
    std::vector<ClipVertex> poly(tri.begin(), tri.end()), next;
    for (std::size_t p = 0; p < planes_.size(); ++p) {
      if ((outside_any & (1u << p)) == 0) continue;
      next.clear();
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const ClipVertex& a = poly[i];
        const ClipVertex& b = poly[(i + 1) % poly.size()];
        const double da = distance(p, a), db = distance(p, b);
        if (da >= 0) next.push_back(a);
        if ((da >= 0) != (db >= 0)) next.push_back(lerp(a, b, da / (da - db)));
      }
      poly.swap(next);
      if (poly.size() < 3) return;
    }
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) emit(poly[0], poly[i], poly[i + 1], out);
  }

 private:
  ClipVertex transform(const float* v) const {
    ClipVertex c{};
    const double x = v[0], y = v[1], z = v[2];
    for (std::size_t r = 0; r < 4; ++r) c.clip[r] = vp_[r] * x + vp_[4 + r] * y + vp_[8 + r] * z + vp_[12 + r];
    for (std::size_t k = 0; k < 3; ++k) c.attr[k] = v[3 + k], c.attr[3 + k] = v[k];
    return c;
  }

  double distance(std::size_t p, const ClipVertex& v) const {
    const auto& q = planes_[p];
    return q[0] * v.clip[0] + q[1] * v.clip[1] + q[2] * v.clip[2] + q[3] * v.clip[3];
  }

  static ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
    ClipVertex c{};
    for (std::size_t k = 0; k < 4; ++k) c.clip[k] = a.clip[k] + t * (b.clip[k] - a.clip[k]);
    for (std::size_t k = 0; k < 6; ++k) c.attr[k] = a.attr[k] + t * (b.attr[k] - a.attr[k]);
    return c;
  }

  void emit(ClipVertex a, ClipVertex b, ClipVertex c, std::vector<Setup>& out) const {
    std::array<ClipVertex*, 3> v{&a, &b, &c};
    Setup s{};
    for (std::size_t i = 0; i < 3; ++i) {
      const double w = v[i]->clip[3];
      if (!(w > 0)) return;
      const double inv_w = 1.0 / w;
      const double xs = (v[i]->clip[0] * inv_w + 1.0) * 0.5 * ws_;
      const double ys = (1.0 - v[i]->clip[1] * inv_w) * 0.5 * hs_;  // image y down
      s.x[i] = std::llround(xs * kOne);
      s.y[i] = std::llround(ys * kOne);
      for (std::size_t k = 0; k < 6; ++k) s.attr[i][k] = v[i]->attr[k] * inv_w;
      s.attr[i][6] = inv_w;
    }
    s.area = (s.x[1] - s.x[0]) * (s.y[2] - s.y[0]) - (s.x[2] - s.x[0]) * (s.y[1] - s.y[0]);
    if (s.area == 0) return;
    if (s.area < 0) {  // no culling: make every triangle positively oriented
      std::swap(s.x[1], s.x[2]);
      std::swap(s.y[1], s.y[2]);
      std::swap(s.attr[1], s.attr[2]);
      s.area = -s.area;
    }
    const std::int64_t xmin = std::min({s.x[0], s.x[1], s.x[2]}), xmax = std::max({s.x[0], s.x[1], s.x[2]});
    const std::int64_t ymin = std::min({s.y[0], s.y[1], s.y[2]}), ymax = std::max({s.y[0], s.y[1], s.y[2]});
    // Sample i sits at i*kOne + kOne/2.
    const std::int64_t sx0 = std::max<std::int64_t>(floor_div(xmin - kOne / 2 + kOne - 1, kOne), 0);
    const std::int64_t sx1 = std::min<std::int64_t>(floor_div(xmax - kOne / 2, kOne), ws_ - 1);
    const std::int64_t sy0 = std::max<std::int64_t>(floor_div(ymin - kOne / 2 + kOne - 1, kOne), 0);
    const std::int64_t sy1 = std::min<std::int64_t>(floor_div(ymax - kOne / 2, kOne), hs_ - 1);
    if (sx0 > sx1 || sy0 > sy1) return;
    s.sx0 = static_cast<int>(sx0), s.sx1 = static_cast<int>(sx1);
    s.sy0 = static_cast<int>(sy0), s.sy1 = static_cast<int>(sy1);
    out.push_back(s);
  }

  std::array<double, 16> vp_;
  int ws_, hs_;
  double guard_ = 1;
  std::array<std::array<double, 4>, 6> planes_{};
};

struct Shader {
  const ShadingOptions* shading;
  bool perspective;
  std::array<double, 3> eye, to_eye;  // to_eye = −forward (orthographic)

  [[nodiscard]] float factor(const double n[3], const double p[3]) const {
    std::array<double, 3> v = to_eye;
    if (perspective) {
      v = {eye[0] - p[0], eye[1] - p[1], eye[2] - p[2]};
      const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (l > 0) v = {v[0] / l, v[1] / l, v[2] / l};
    }
    const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double c = nl > 1e-20 ? std::abs(n[0] * v[0] + n[1] * v[1] + n[2] * v[2]) / nl : 0.0;
    return static_cast<float>(fragment_factor(c, *shading));
  }
};

/// Top-left rule in image coordinates (y down) for an edge a→b of a positively oriented triangle:
/// a top edge is horizontal with the interior below, a left edge has the interior to its right.
bool is_top_left(std::int64_t dx, std::int64_t dy) { return (dy == 0 && dx > 0) || dy < 0; }

/// Multiply one triangle's factors into the band buffer (sample rows [row0, row1)).
void raster(const Setup& s, const Shader& shader, int ws, int row0, int row1, float* band) {
  const int y_begin = std::max(s.sy0, row0), y_end = std::min(s.sy1, row1 - 1);
  std::array<std::int64_t, 3> ax{}, ay{}, dx{}, dy{}, bias{};
  constexpr std::array<std::array<std::size_t, 2>, 3> kEdges{{{1, 2}, {2, 0}, {0, 1}}};  // edge i: λ_i
  for (std::size_t e = 0; e < 3; ++e) {
    const std::size_t a = kEdges[e][0], b = kEdges[e][1];
    ax[e] = s.x[a], ay[e] = s.y[a];
    dx[e] = s.x[b] - s.x[a], dy[e] = s.y[b] - s.y[a];
    bias[e] = is_top_left(dx[e], dy[e]) ? 0 : 1;
  }
  const double inv_area = 1.0 / static_cast<double>(s.area);
  const std::int64_t px0 = std::int64_t{s.sx0} * kOne + kOne / 2;
  for (int y = y_begin; y <= y_end; ++y) {
    const std::int64_t py = std::int64_t{y} * kOne + kOne / 2;
    std::array<std::int64_t, 3> e{}, step{};
    for (std::size_t k = 0; k < 3; ++k) {
      e[k] = dx[k] * (py - ay[k]) - dy[k] * (px0 - ax[k]);
      step[k] = -dy[k] * kOne;
    }
    float* row = band + 2 * (static_cast<std::ptrdiff_t>(y - row0) * ws);
    for (int x = s.sx0; x <= s.sx1; ++x) {
      if (e[0] >= bias[0] && e[1] >= bias[1] && e[2] >= bias[2]) {
        const double l0 = static_cast<double>(e[0]) * inv_area;
        const double l1 = static_cast<double>(e[1]) * inv_area;
        const double l2 = static_cast<double>(e[2]) * inv_area;
        double a[7];
        for (std::size_t k = 0; k < 7; ++k) a[k] = l0 * s.attr[0][k] + l1 * s.attr[1][k] + l2 * s.attr[2][k];
        const double w = 1.0 / a[6];
        const double n[3] = {a[0] * w, a[1] * w, a[2] * w};
        const double p[3] = {a[3] * w, a[4] * w, a[5] * w};
        float* sample = row + 2 * x;
        sample[0] *= shader.factor(n, p);
        sample[1] = 0.0f;
      }
      e[0] += step[0], e[1] += step[1], e[2] += step[2];
    }
  }
}

}  // namespace

LayerImage render_layer_cpu(const LayerGeometry& geometry, const camera::Camera& camera,
                            const RenderOptions& options) {
  const int s = options.supersample;
  const int ws = options.width * s, hs = options.height * s;
  LayerImage image{cv::Mat(options.height, options.width, CV_32FC1, cv::Scalar(0)),
                   cv::Mat(options.height, options.width, CV_8UC1, cv::Scalar(0))};

  const SetupBuilder builder(camera.view_projection_d(), ws, hs);
  std::vector<Setup> setups;
  setups.reserve(geometry.indices.size() / 3);
  const float* v = geometry.vertices.data();
  for (std::size_t t = 0; t + 2 < geometry.indices.size(); t += 3)
    builder.add_triangle(v + 6 * std::size_t{geometry.indices[t]}, v + 6 * std::size_t{geometry.indices[t + 1]},
                         v + 6 * std::size_t{geometry.indices[t + 2]}, setups);

  const int band_samples = kBandRows * s;
  const int bands = (hs + band_samples - 1) / band_samples;
  std::vector<std::vector<std::uint32_t>> binned(static_cast<std::size_t>(bands));
  for (std::size_t i = 0; i < setups.size(); ++i)
    for (int b = setups[i].sy0 / band_samples; b <= setups[i].sy1 / band_samples; ++b)
      binned[static_cast<std::size_t>(b)].push_back(static_cast<std::uint32_t>(i));

  const camera::Vec3d f = camera.forward();
  const Shader shader{&options.shading, camera.projection == camera::Projection::perspective, camera.eye,
                      {-f[0], -f[1], -f[2]}};

  // One band buffer per worker, reused over the bands it draws.
  const std::size_t band_count = static_cast<std::size_t>(std::max(0, bands));
  std::vector<std::vector<float>> buffers(parallel::workers_for(band_count, 64));
  parallel::parallel_for(band_count, [&](std::size_t band_index, unsigned worker) {
    std::vector<float>& band = buffers[worker];
    band.assign(2 * static_cast<std::size_t>(ws) * static_cast<std::size_t>(band_samples), 1.0f);
    const int b = static_cast<int>(band_index);
    const int row0 = b * band_samples, row1 = std::min(hs, row0 + band_samples);
    for (std::uint32_t i : binned[band_index]) raster(setups[i], shader, ws, row0, row1, band.data());
    const PixelRect rect{0, row0 / s, options.width, (row1 - row0) / s};
    resolve_samples(band.data(), ws, s, rect, image.density, image.mask);
  }, static_cast<unsigned>(buffers.size()));
  return image;
}

}  // namespace ae::render::detail
