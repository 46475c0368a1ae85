// SPDX-License-Identifier: GPL-2.0-or-later
// X-ray rendering of anatomy layers: one density image and one silhouette mask per layer.
//
// Product model (the formula docs/architecture.md quotes):
//   Each layer (one structure, made of many meshes) is rendered alone. Every fragment f of every
//   surface of the layer, front and back faces and all nested surfaces alike, multiplies the
//   layer's transmission at the sample point p:
//
//     T_layer(p) = Π_f ( 1 − a · w(c_f) ),   c_f = |n_f · v|,
//     w(c)       = w_min + (1 − w_min) · (1 − c)^k,
//     D_layer(p) = 1 − T_layer(p),
//
//   with a = ShadingOptions::opacity, w_min = edge_weight_min, k = edge_exponent, n_f the surface
//   normal at the fragment (vertex normals, area-weighted, interpolated and renormalised), and v the
//   unit direction to the eye (−forward for orthographic cameras, (eye − p)/|eye − p| for perspective).
//   w is smallest (w_min) where the surface faces the viewer and reaches 1 at grazing incidence, so
//   silhouettes and inner contours read darker, as in an X-ray. The back of the pelvis shows through
//   its front; vessels inside muscles show.
//
//   Multiplication is commutative and associative, so T does not depend on the order fragments
//   arrive: no sorting, no depth test, no depth peeling. This equals depth peeling with unlimited
//   peels, without its loss of fragments at equal depth.
//
// Anti-aliasing: each output pixel holds supersample² samples at the centres of a regular sub-grid;
// density = 1 − mean(T over the samples); mask = 255 where at least half of the samples are covered
// by some triangle of the layer (so the mask is the layer's silhouette at pixel resolution), else 0.
//
// Backends: `gl` renders with OSMesa (llvmpipe) and falls back to `cpu` when the project was built
// without OSMesa (have_gl_backend() == false); `cpu` is an exact, deterministic reference of the same
// model (fixed-point half-space rasteriser with a top-left fill rule). See README.md in this folder.
//
// Thread rules: render_layers may be called from any thread. The gl backend uses one process-wide
// OSMesa context, created on first use and kept for the process lifetime; calls are serialised by a
// mutex (a second caller waits). On first use, if LP_NUM_THREADS is unset it is set to the number of
// cores (and GALLIUM_DRIVER to llvmpipe), before any Mesa code reads them.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/render/shading.h"
#include "pipeline/camera/camera.h"

namespace ae::render {

struct RenderOptions {
  int width = 0, height = 0;  // output image size, pixels (> 0)
  int supersample = 2;        // samples per pixel along each axis, 1..8
  ShadingOptions shading;
  enum class Backend { gl, cpu } backend = Backend::gl;
};

struct LayerImage {
  cv::Mat density;  // CV_32FC1, height × width, in [0, 1]; row 0 = top of the image
  cv::Mat mask;     // CV_8UC1, height × width, 0 or 255 (silhouette)
};

/// Render each layer alone with the product model above.
/// @param[in] layers   one entry per layer; each a list of meshes (positions in mm, patient frame);
///                     null pointers and empty meshes are ignored
/// @param[in] camera   shared camera (its aspect should equal width / height)
/// @param[in] options  image size, supersampling, shading, backend
/// @return one LayerImage per layer, in order, or an error (bad options, bad triangle index, GL failure)
[[nodiscard]] Result<std::vector<LayerImage>> render_layers(
    const std::vector<std::vector<const mesh::TriMesh*>>& layers, const camera::Camera& camera,
    const RenderOptions& options);

/// Free the GL renderer's page-sized buffers (render target and read-back, ~110 MB at A4 300 dpi)
/// until the next render_layers call, which makes them again. For a program that renders once
/// and then needs the memory for something else. A no-op without OSMesa or before any rendering.
void release_render_buffers();

/// True when the project was built with OSMesa (Backend::gl really renders with GL).
[[nodiscard]] bool have_gl_backend();

/// Optional: on a background thread, create the GL context, compile the shaders and, when the page
/// size is given, allocate the page's render buffers (first-touching ~140 MB for A4 at 300 dpi
/// costs ~0.3 s here), so this overlaps with work such as mesh loading. The next render_layers call
/// waits for it. Returns at once; a no-op without OSMesa or when already done. Errors are not
/// reported here: render_layers reports them.
/// Keep the returned guard for as long as the work it overlaps: its destructor waits for the
/// warm-up, because a process that exits while the thread is inside Mesa has Mesa's exit handlers
/// tear llvmpipe down under it (seen as crashes and hangs when loading failed early).
/// @param[in] width, height, supersample  the RenderOptions the print will use (0 = unknown)
class GlWarmUp {
 public:
  GlWarmUp() = default;
  GlWarmUp(const GlWarmUp&) = delete;
  GlWarmUp& operator=(const GlWarmUp&) = delete;
  ~GlWarmUp();
  /// Block until the background work is done (also safe when none was started).
  void wait();
};
[[nodiscard]] GlWarmUp warm_up_gl_async(int width = 0, int height = 0, int supersample = 2);

}  // namespace ae::render
