// SPDX-License-Identifier: GPL-2.0-or-later
// A TriMesh written as a plain OBJ (v and f lines, 1-based), for tests that hand a mesh file to a
// command or a loader.
#pragma once

#include <filesystem>
#include <fstream>

#include "pipeline/mesh/tri_mesh.h"

namespace ae::test {

inline void write_obj(const std::filesystem::path& file, const ae::mesh::TriMesh& m) {
  std::ofstream out(file);
  for (const auto& p : m.positions) out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : m.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

}  // namespace ae::test
