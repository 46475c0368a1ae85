// SPDX-License-Identifier: GPL-2.0-or-later
// The seed paper's manual texture repair made automatic: find the faces of a textured net whose
// texture disagrees with their neighbours'. Each 3D edge of the paper mesh is printed twice, once
// on each of its two faces (side by side across a fold, on different pieces across a cut); a
// structure's ink mask, sampled just inside both copies of the edge, should agree. A face whose
// edges disagree on most of their length (e.g. a wrapped triangle that looks at its structure from a
// bad angle, so its tile shows ink where all its neighbours show paper) is a candidate to re-render.
// Pure functions of the net and the page masks; texture_net (texture.h) does the re-rendering.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

struct FlattenOptions {
  bool enabled = true;
  double max_disagreement = 0.5;  // in [0, 1]: a face is corrected above this mean mismatch of its edges
  int samples_per_edge = 16;      // 2..1000
  double inset_mm = 0.5;          // samples lie this far inside each face (at least 1.5 pixels)
};

/// Per face, for one layer: the mean over its three edges of the fraction of edge samples where the
/// layer's mask on this face differs from the mask at the same place on the face across the edge.
/// @param[in] net         packed net (page coordinates); its edges say which faces share an edge
/// @param[in] paper       the paper mesh (its triangles give each face's corner order)
/// @param[in] page_masks  one CV_8UC1 mask per page (0 / 255), page raster at px_per_mm
/// @param[in] px_per_mm   raster resolution
/// @return one score in [0, 1] per face (0 for a face with no usable edge)
[[nodiscard]] std::vector<double> seam_disagreement(const Net& net, const mesh::TriMesh& paper,
                                                    const std::vector<cv::Mat>& page_masks, double px_per_mm,
                                                    const FlattenOptions& options);

/// The faces whose score is above options.max_disagreement, ascending.
[[nodiscard]] std::vector<std::uint32_t> faces_to_flatten(const std::vector<double>& scores,
                                                          const FlattenOptions& options);

}  // namespace ae::papercraft
