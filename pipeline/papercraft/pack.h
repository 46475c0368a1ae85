// SPDX-License-Identifier: GPL-2.0-or-later
// Page packing of an unfolded net: each piece turned to its smallest bounding box, the boxes
// packed onto as few pages as possible inside the margins (rendering-and-papercraft.md §10).
#pragma once

#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/papercraft/net.h"

namespace ae::papercraft {

/// Room left between two pieces' boxes on a page (mm), so scissors pass between them.
inline constexpr double kPieceGapMm = 2.0;

/// Every point of a piece's outline: its faces' corners and its tabs' polygons.
[[nodiscard]] std::vector<Vec2d> piece_points(const Net& net, int piece);

/// Rotate and translate every piece (its corners and its tabs) onto pages inside the margins, no two
/// pieces' bounding boxes closer than kPieceGapMm; sets Piece::page (1-based) and Net::pages; as few
/// pages as a max-rects packer (best short side fit, largest box first, 90° turns) finds. Each piece
/// is first turned to its minimum-area box (angles of its convex hull's edges); a piece whose box
/// fits the printable area at no angle is an error naming the piece and both sizes. Rotation keeps
/// orientation (no mirroring), so the printed side stays the outside.
[[nodiscard]] Status pack_pieces(Net& net);

}  // namespace ae::papercraft
