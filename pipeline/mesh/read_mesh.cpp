// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/read_mesh.h"

#include <fmt/format.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <string>

#include "pipeline/mesh/read_vtk_legacy.h"
#include "pipeline/mesh/read_vtp.h"
#include "pipeline/mesh/validate_mesh.h"

namespace ae::mesh {
namespace {

using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh's readers are process-wide singletons with per-read member state, and its log
// streams are global: one read at a time.
std::mutex& openmesh_mutex() {
  static std::mutex m;
  return m;
}

Result<TriMesh> read_with_openmesh(const std::filesystem::path& file) {
  const std::string name = file.string();
  OmMesh om;
  bool read_ok = false;
  {
    const std::lock_guard<std::mutex> lock{openmesh_mutex()};
    // OpenMesh reports problems on its own streams; our error carries the message instead.
    omerr().disable();
    omlog().disable();
    OpenMesh::IO::Options opt;
    read_ok = OpenMesh::IO::read_mesh(om, name, opt);
    omerr().enable();
    omlog().enable();
  }
  if (!read_ok) return fail(fmt::format("failed to read \"{}\": not a valid {} file", name, file.extension().string()));
  TriMesh mesh;
  mesh.source = name;
  mesh.positions.reserve(om.n_vertices());
  for (const auto vh : om.vertices()) {
    const auto& p = om.point(vh);
    mesh.positions.push_back({p[0], p[1], p[2]});
  }
  mesh.triangles.reserve(om.n_faces());
  for (const auto fh : om.faces()) {
    Triangle t{};
    std::size_t k = 0;
    for (const auto vh : om.fv_range(fh)) {
      if (k < 3) t[k] = static_cast<std::uint32_t>(vh.idx());
      ++k;
    }
    if (k == 3) mesh.triangles.push_back(t);
  }
  if (Status st = validate_mesh(mesh); !st) return st.error().context(fmt::format("failed to read \"{}\"", name));
  return mesh;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

Result<TriMesh> read_mesh(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return fail(fmt::format("failed to read \"{}\": no such file", name));
  if (!std::filesystem::is_regular_file(file, ec))
    return fail(fmt::format("failed to read \"{}\": not a regular file", name));
  const std::string ext = lower(file.extension().string());
  if (ext == ".vtk") return read_vtk_legacy(file);
  if (ext == ".vtp") return read_vtp(file);
  if (ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".off") return read_with_openmesh(file);
  return fail(fmt::format("failed to read \"{}\": unknown extension \"{}\" (expected .obj .stl .ply .off .vtk .vtp)",
                          name, file.extension().string()));
}

}  // namespace ae::mesh
