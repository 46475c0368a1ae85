// SPDX-License-Identifier: GPL-2.0-or-later
// Internal to ae_render: a layer's meshes merged into one vertex/index list with vertex normals,
// and the supersample resolve. Both backends use these, so they see identical input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "firmware_iface/core/result.h"
#include "pipeline/mesh/tri_mesh.h"

namespace ae::render::detail {

struct LayerGeometry {
  std::vector<float> vertices;        // #V × 6: x, y, z (mm), nx, ny, nz (unit vertex normal)
  std::vector<std::uint32_t> indices; // #F × 3, into vertices
};

/// Merge the meshes of one layer. Vertex normals are the area-weighted sum of the adjacent face
/// normals, normalised (the face's own normal where the sum cancels).
/// @param[in] meshes  the layer's meshes; null pointers and empty meshes are skipped
/// @return the merged geometry, or an error naming the mesh with an out-of-range index
[[nodiscard]] Result<LayerGeometry> build_layer_geometry(const std::vector<const mesh::TriMesh*>& meshes);

/// Run fn(begin, end) over [0, count) split into contiguous chunks on up to all cores (the calling
/// thread takes one chunk). Used to spread first-touch page faults and box filtering of large pages.
void parallel_chunks(int count, const std::function<void(int, int)>& fn);

/// A rectangle of output pixels (row 0 = top).
struct PixelRect {
  int x0 = 0, y0 = 0, width = 0, height = 0;
};

/// Resolve supersampled samples into output pixels of `rect`.
/// @param[in] top_left    the top-left sample of the rect: interleaved float pairs (T, uncovered),
///                        uncovered = 1 where no triangle covered the sample, 0 otherwise
/// @param[in] row_stride  samples from one sample row to the one below it (negative for
///                        bottom-up buffers such as glReadPixels output)
/// @param[in] s           supersample factor
/// @param[out] density   CV_32FC1 image; pixels of rect get 1 − mean(T), clamped to [0, 1]
/// @param[out] mask      CV_8UC1 image; pixels of rect get 255 where >= half of the samples are covered
void resolve_samples(const float* top_left, std::ptrdiff_t row_stride, int s, const PixelRect& rect, cv::Mat& density,
                     cv::Mat& mask);

}  // namespace ae::render::detail
