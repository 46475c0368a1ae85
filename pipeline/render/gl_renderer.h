// SPDX-License-Identifier: GPL-2.0-or-later
// Internal to ae_render: the OSMesa (llvmpipe) backend of render_layers. Compiled only when the
// project is built with OSMesa (AE_HAVE_OSMESA). See README.md for the GL state and thread rules.
#pragma once

#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/render/layer_geometry.h"
#include "pipeline/render/render_layers.h"

namespace ae::render::detail {

/// Render layers with GL on the process-wide OSMesa context (created on first use; calls serialised).
/// @param[in] layers   merged geometry, one per layer
/// @param[in] camera   camera
/// @param[in] options  validated options
/// @return one image per layer, or an error (context creation, shader compilation, GL errors)
[[nodiscard]] Result<std::vector<LayerImage>> render_layers_gl(const std::vector<LayerGeometry>& layers,
                                                               const camera::Camera& camera,
                                                               const RenderOptions& options);

/// Start context creation and shader compilation on a background thread (see warm_up_gl_async in
/// render_layers.h).
void warm_up_gl_async(int width, int height, int supersample);

/// See release_render_buffers in render_layers.h.
void release_gl_buffers();

/// Block until a warm-up started by warm_up_gl_async has finished (at once when none runs).
void wait_for_gl_warm_up();

}  // namespace ae::render::detail
