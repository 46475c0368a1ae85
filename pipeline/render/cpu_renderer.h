// SPDX-License-Identifier: GPL-2.0-or-later
// Internal to ae_render: the CPU reference backend of render_layers (see render_layers.h for the model).
//
// Vertices are transformed in double precision, clipped against the near and far planes (and a wide
// guard band, only so fixed-point coordinates cannot overflow), snapped to 1/256 of a sample, and
// rasterised with exact 64-bit edge functions and a top-left fill rule (image y down), so a sample on
// an edge shared by two triangles is counted exactly once. Each sample's factors are multiplied in
// triangle order within one thread, so results are bit-identical from run to run and across hosts
// with IEEE arithmetic. Bands of rows run in parallel on all cores.
#pragma once

#include "firmware_iface/core/result.h"
#include "pipeline/render/layer_geometry.h"
#include "pipeline/render/render_layers.h"

namespace ae::render::detail {

/// Render one layer with the CPU backend.
/// @param[in] geometry  merged layer geometry
/// @param[in] camera    camera
/// @param[in] options   validated options (size, supersample, shading)
/// @return the layer image (density and mask of options.width × options.height)
[[nodiscard]] LayerImage render_layer_cpu(const LayerGeometry& geometry, const camera::Camera& camera,
                                          const RenderOptions& options);

}  // namespace ae::render::detail
