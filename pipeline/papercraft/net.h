// SPDX-License-Identifier: GPL-2.0-or-later
// The unfolded paper model as a value: where every face of the paper mesh lies on which page, which
// edges are folds (mountain, valley, hidden flat) and which are cuts, each cut edge's label and its
// one glue tab. The unfolder makes it, the packer places its pieces on pages, the writers (net.obj,
// SVG, PDF, report) and the checker read it. Pure data, no I/O.
//
// Frames and orientation:
//   - 2D positions are millimetres. Before packing they are piece-local (any origin); after
//     pack_pieces() they are page coordinates: x right, y down, origin at the page's top-left corner.
//   - The printed side of the sheet is the OUTSIDE of the folded model. A face's three corners, in the
//     order of its mesh triangle (counter-clockwise seen from outside), run counter-clockwise as a
//     reader looks at the printed page; in page coordinates (y down) their shoelace sum is negative.
//   - Mountain fold: the paper folds away from the reader (the model is convex there, seen from
//     outside). Valley: towards the reader (concave). Flat: |dihedral| below flat_fold_deg, drawn as
//     nothing (the paper stays flat there), but still a joined edge.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ae::papercraft {

using Vec2d = std::array<double, 2>;

/// The printable sheet: paper size in mm (after orientation) and the margin kept free on every side.
struct Sheet {
  double width_mm = 210, height_mm = 297;  // A4 portrait
  double margin_mm = 10;
  std::string name = "A4";  // for messages and the report
};

enum class EdgeKind : std::uint8_t { mountain, valley, flat, cut };

/// One edge of the paper mesh (each 3D edge once; the mesh is closed, so every edge has two faces).
struct NetEdge {
  std::array<std::uint32_t, 2> vertices{};  // paper-mesh vertex indices, smaller first
  std::array<std::uint32_t, 2> faces{};     // the two faces sharing it
  EdgeKind kind = EdgeKind::cut;
  double dihedral_deg = 0;  // signed fold angle: > 0 convex (mountain seen from outside), < 0 concave
  int label = 0;            // cut edges: 1, 2, 3, ... printed on both mates; folds: 0
};

/// A glue tab: a flap on one side of a cut edge, glued under the mate face when folding.
struct Tab {
  std::uint32_t edge = 0;      // index into Net::edges (a cut edge)
  std::uint32_t face = 0;      // the face whose side of the cut carries the tab (one of edge.faces)
  std::vector<Vec2d> polygon;  // closed outline, same frame as Net::corners, base on the edge
};

/// One connected piece of the net (an island): faces joined across fold edges.
struct Piece {
  int number = 0;                    // 1, 2, ... in assembly order (piece 1 first)
  std::vector<std::uint32_t> faces;  // paper-mesh face indices
  int page = 0;                      // 1-based page after pack_pieces(); 0 before
};

struct Net {
  Sheet sheet;
  std::vector<std::array<Vec2d, 3>> corners;  // per paper-mesh face: its corners in triangle order
  std::vector<int> face_piece;                // per face: index into pieces
  std::vector<Piece> pieces;
  std::vector<NetEdge> edges;
  std::vector<Tab> tabs;  // exactly one per cut edge
  int pages = 0;          // after pack_pieces()
  // Appended by the net writers (netout): per face its paper-mesh triangle, so corners[f][k] lies at
  // vertex face_vertices[f][k]; tells the writers which side of a face is which edge (labels on
  // the mate edge). Empty: they match sides by geometry (joined sides coincide, then by length).
  std::vector<std::array<std::uint32_t, 3>> face_vertices;
};

}  // namespace ae::papercraft
