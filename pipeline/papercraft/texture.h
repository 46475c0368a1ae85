// SPDX-License-Identifier: GPL-2.0-or-later
// The per-structure texture of a packed net: each paper face shows each structure as seen through
// the matching triangle of that structure's wrapped paper mesh (the seed paper's per-triangle
// projection, rendering-and-papercraft.md §4-§5), inked and multiplied exactly as the 2D print is.
//
// Per face f and layer L (see README.md, "## Texture", for the choices and their artefacts):
//   1. an orthographic camera looks inward along −n (n = the outward normal of f's triangle in L's
//      wrapped mesh) at that triangle, with a limited depth: from front_mm in front of the
//      triangle's plane to depth_fraction × the wrapped mesh's thickness along −n (capped at
//      max_depth_mm), so structures on the far side are not mirrored onto the front;
//   2. render::render_layers renders L alone there (the print's X-ray product model) at the
//      page's resolution;
//   3. the image is warped (affine: the triangle's 3 projected corners -> f's 3 page corners) onto
//      L's page raster, over the face and bleed_mm beyond its edges (onto cut gaps and tabs; never
//      over another face).
// Then the seams are checked (flatten.h) and disagreeing faces re-rendered along the mean normal
// of their neighbours; then each layer is brightened (render::brighten, once over all pages, so one
// structure has one tone scale on the whole net) and the layers multiplied (render::composite_cmy).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "optics/ink.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/flatten.h"
#include "pipeline/papercraft/net.h"
#include "pipeline/papercraft/net_textures.h"
#include "pipeline/render/brighten.h"
#include "pipeline/render/render_layers.h"

namespace ae::papercraft {

struct TextureOptions {
  int dpi = 300;                     // page raster resolution, 10..1200
  double bleed_mm = 1.5;             // texture beyond the face's edges, [0, 5]
  int supersample = 2;               // renderer samples per pixel along each axis, 1..8
  double depth_fraction = 0.5;       // (0, 1]: how deep each face looks, as a fraction of the wrapped mesh's
                                     // thickness along its inward normal (0.5 = the mid-surface)
  double max_depth_mm = 0;           // > 0 caps that depth (mm); 0 = no cap
  double front_mm = 10;              // the view starts this far in front of the triangle's plane (>= 0), for
                                     // structure parts poking out of a flat wrapped triangle
  render::ShadingOptions shading;    // as the print's [render] shading
  render::BrightenOptions brighten;  // as the print's [brighten]
  render::RenderOptions::Backend backend = render::RenderOptions::Backend::cpu;  // cpu: exact, no GL context
  FlattenOptions flatten;
};

struct NetTexture {
  NetTextures print;                              // the page images (C, M, Y) for net_svg_text / net_pdf_bytes
  std::vector<std::vector<cv::Mat>> layer_masks;  // [layer][page] CV_8UC1 0/255: where that structure's ink is
  std::vector<std::uint32_t> flattened_faces;     // faces whose texture was corrected (report), ascending
};

/// Texture a packed net.
/// @param[in] net      packed (every piece on a page 1..net.pages, corners in page mm)
/// @param[in] paper    the paper mesh the net unfolds (face i = net.corners[i])
/// @param[in] wrapped  per layer: the paper mesh wrapped onto that layer (same vertex count and
///                     triangles as paper); pass the paper itself to project straight through it
/// @param[in] layers   per layer: its meshes (the structure), as print2d passes them to render_layers
/// @param[in] inks     per layer: its ink
/// @param[in] options  resolution, bleed, depth limit, shading, brightening, flattening
/// @return the page images, per-layer masks and the corrected faces, or an invalid_input error naming
///         the problem (mismatched counts or connectivity, a non-finite position, an unpacked net, a
///         face off its page, an option out of range)
[[nodiscard]] Result<NetTexture> texture_net(const Net& net, const mesh::TriMesh& paper,
                                             const std::vector<mesh::TriMesh>& wrapped,
                                             const std::vector<std::vector<const mesh::TriMesh*>>& layers,
                                             const std::vector<optics::Ink>& inks, const TextureOptions& options);

}  // namespace ae::papercraft
