// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/papercraft/net_obj.h"

#include <fmt/format.h>

namespace ae::papercraft {

std::string net_obj_text(const Net& net) {
  std::string out = fmt::format(
      "# net.obj: {} faces of the paper mesh in paper order, each on its page in mm\n"
      "# (x right, y down from the page's top-left corner, z = 0); sheet {} {:g} x {:g} mm, {} page(s)\n",
      net.corners.size(), net.sheet.name, net.sheet.width_mm, net.sheet.height_mm, net.pages);
  for (const auto& face : net.corners)
    for (const Vec2d& p : face) fmt::format_to(std::back_inserter(out), "v {:.6f} {:.6f} 0\n", p[0], p[1]);
  int group = -1;
  for (std::size_t f = 0; f < net.corners.size(); ++f) {
    const int piece = f < net.face_piece.size() ? net.face_piece[f] : -1;
    const int page = piece >= 0 && piece < static_cast<int>(net.pieces.size())
                         ? net.pieces[static_cast<std::size_t>(piece)].page
                         : 0;
    if (page != group) {
      fmt::format_to(std::back_inserter(out), "g page-{}\n", page);
      group = page;
    }
    fmt::format_to(std::back_inserter(out), "f {} {} {}\n", 3 * f + 1, 3 * f + 2, 3 * f + 3);
  }
  return out;
}

std::string paper_obj_text(const mesh::TriMesh& paper) {
  std::string out = fmt::format(
      "# paper.obj: the paper mesh in mm, {} vertices, {} faces (counter-clockwise "
      "seen from outside)\n",
      paper.positions.size(), paper.triangles.size());
  // {} is the shortest text that reads back as the same float.
  for (const mesh::Vec3f& p : paper.positions)
    fmt::format_to(std::back_inserter(out), "v {} {} {}\n", p[0], p[1], p[2]);
  for (const mesh::Triangle& t : paper.triangles)
    fmt::format_to(std::back_inserter(out), "f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
  return out;
}

}  // namespace ae::papercraft
