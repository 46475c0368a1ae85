// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/render/render_layers.h"

#include <cmath>
#include <algorithm>
#include <string>

#include "common/parallel/parallel_for.h"
#include "pipeline/render/cpu_renderer.h"
#include "pipeline/render/layer_geometry.h"
#ifdef AE_HAVE_OSMESA
#include "pipeline/render/gl_renderer.h"
#endif

namespace ae::render {
namespace {

Status check(const camera::Camera& camera, const RenderOptions& o) {
  if (o.width <= 0 || o.height <= 0)
    return fail("bad image size " + std::to_string(o.width) + " x " + std::to_string(o.height));
  if (o.supersample < 1 || o.supersample > 8)
    return fail("supersample must be 1..8, got " + std::to_string(o.supersample));
  if (static_cast<long long>(o.width) * o.supersample > (1 << 20) ||
      static_cast<long long>(o.height) * o.supersample > (1 << 20))
    return fail("image too large: " + std::to_string(o.width) + " x " + std::to_string(o.height));
  const ShadingOptions& s = o.shading;
  if (!(s.opacity >= 0 && s.opacity <= 1)) return fail("opacity must be in [0, 1]");
  if (!(s.edge_weight_min >= 0 && s.edge_weight_min <= 1)) return fail("edge weight minimum must be in [0, 1]");
  if (!(s.edge_exponent >= 0) || !std::isfinite(s.edge_exponent)) return fail("edge exponent must be >= 0");
  if (!(camera.far > camera.near) || !(camera.aspect > 0)) return fail("bad camera (near/far/aspect)");
  if (camera.projection == camera::Projection::orthographic && !(camera.ortho_half_height > 0))
    return fail("bad camera (orthographic half-height must be > 0)");
  if (camera.projection == camera::Projection::perspective && !(camera.near > 0 && camera.fov_deg > 0 && camera.fov_deg < 180))
    return fail("bad camera (perspective near must be > 0, fov in (0, 180))");
  return ok();
}

}  // namespace

bool have_gl_backend() {
#ifdef AE_HAVE_OSMESA
  return true;
#else
  return false;
#endif
}

void release_render_buffers() {
#ifdef AE_HAVE_OSMESA
  detail::release_gl_buffers();
#endif
}

GlWarmUp warm_up_gl_async(int width, int height, int supersample) {
#ifdef AE_HAVE_OSMESA
  detail::warm_up_gl_async(width, height, supersample);
#else
  (void)width, (void)height, (void)supersample;
#endif
  return {};
}

void GlWarmUp::wait() {
#ifdef AE_HAVE_OSMESA
  detail::wait_for_gl_warm_up();
#endif
}

GlWarmUp::~GlWarmUp() { wait(); }

Result<std::vector<LayerImage>> render_layers(const std::vector<std::vector<const mesh::TriMesh*>>& layers,
                                              const camera::Camera& camera, const RenderOptions& options) {
  if (Status s = check(camera, options); !s) return s.error().context("failed to render layers");
  // Merge and compute normals for the layers in parallel (a few layers, ~100 k triangles each).
  std::vector<Result<detail::LayerGeometry>> built(layers.size(), detail::LayerGeometry{});
  parallel::parallel_for(layers.size(), [&](std::size_t i) { built[i] = detail::build_layer_geometry(layers[i]); });
  std::vector<detail::LayerGeometry> geometry;
  geometry.reserve(layers.size());
  for (std::size_t i = 0; i < layers.size(); ++i) {
    if (!built[i]) return built[i].error().context("failed to render layer " + std::to_string(i));
    geometry.push_back(std::move(built[i].value()));
  }
#ifdef AE_HAVE_OSMESA
  if (options.backend == RenderOptions::Backend::gl) {
    Result<std::vector<LayerImage>> images = detail::render_layers_gl(geometry, camera, options);
    if (!images) return images.error().context("failed to render layers with gl");
    return images;
  }
#endif
  std::vector<LayerImage> out;
  out.reserve(geometry.size());
  for (const detail::LayerGeometry& g : geometry) out.push_back(detail::render_layer_cpu(g, camera, options));
  return out;
}

}  // namespace ae::render
