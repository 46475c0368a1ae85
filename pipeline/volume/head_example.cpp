// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/head_example.h"

#include <cmath>
#include <cstdint>
#include <vector>
#include <utility>

#include "pipeline/mesh/decimate.h"
#include "pipeline/mesh/read_vtp.h"
#include "pipeline/mesh/remove_degenerate.h"
#include "pipeline/mesh/weld.h"
#include "pipeline/volume/inv3.h"
#include "pipeline/volume/make_manifold.h"
#include "pipeline/volume/patient_frame.h"

namespace ae::volume {

namespace {

// From /usr/share/doc/invesalius-examples/copyright (Files: *).
constexpr const char* kAttribution =
    "Head CT: InVesalius example Cranium.inv3, (c) 2008-2021 Centro de Tecnologia da Informacao "
    "Renato Archer (CTI), GPL-2; Debian package invesalius-examples. Airways extracted by "
    "Anatomical Edutainer.";

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

// Drop the connected pieces of a welded surface (inv3 frame) whose vertices lie mostly away from
// the head: InVesalius' surfaces include the head rest, which is dense plastic.
mesh::TriMesh keep_head_parts(const mesh::TriMesh& m, const Mask& head, std::size_t& dropped) {
  constexpr int kReach = 2;  // voxels: surface vertices sit on the head's boundary
  std::vector<std::uint32_t> parent(m.positions.size());
  for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  for (const mesh::Triangle& t : m.triangles) {
    const std::uint32_t a = find_root(parent, t[0]);
    parent[find_root(parent, t[1])] = a;
    parent[find_root(parent, t[2])] = a;
  }
  const auto near_head = [&head](const mesh::Vec3f& p) {
    // inv3 -> grid index: x / sx, -y / sy, z / sz.
    const std::array<double, 3> g = {p[0] / head.spacing_mm[0], -p[1] / head.spacing_mm[1], p[2] / head.spacing_mm[2]};
    std::array<int, 3> c{};
    for (std::size_t a = 0; a < 3; ++a) c[a] = static_cast<int>(std::lround(g[a]));
    for (int dk = -kReach; dk <= kReach; ++dk)
      for (int dj = -kReach; dj <= kReach; ++dj)
        for (int di = -kReach; di <= kReach; ++di) {
          const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
          if (i < 0 || j < 0 || k < 0 || i >= head.dims[0] || j >= head.dims[1] || k >= head.dims[2]) continue;
          const std::size_t at = (static_cast<std::size_t>(k) * static_cast<std::size_t>(head.dims[1]) + static_cast<std::size_t>(j)) *
                                     static_cast<std::size_t>(head.dims[0]) + static_cast<std::size_t>(i);
          if (head.in[at] != 0) return true;
        }
    return false;
  };
  std::vector<std::size_t> near(m.positions.size(), 0);
  std::vector<std::size_t> total(m.positions.size(), 0);
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
    const std::uint32_t r = find_root(parent, v);
    ++total[r];
    if (near_head(m.positions[v])) ++near[r];
  }
  mesh::TriMesh out;
  out.source = m.source;
  out.positions = m.positions;
  std::vector<std::uint8_t> counted(m.positions.size(), 0);
  dropped = 0;
  for (const mesh::Triangle& t : m.triangles) {
    const std::uint32_t r = find_root(parent, t[0]);
    if (2 * near[r] >= total[r]) {
      out.triangles.push_back(t);
    } else if (counted[r] == 0) {
      counted[r] = 1;
      ++dropped;
    }
  }
  return out;
}

Result<mesh::TriMesh> finish(mesh::TriMesh m, std::size_t budget, const std::string& name) {
  m = make_manifold(mesh::remove_degenerate(m));
  m.source = name;
  if (budget > 0 && m.triangles.size() > budget) {
    auto small = mesh::decimate(m, mesh::DecimateTarget{budget, std::nullopt});
    if (!small.ok()) return small.error().context("failed to decimate " + name);
    m = mesh::remove_degenerate(std::move(small).value());
    m.source = name;
  }
  return m;
}

}  // namespace

Result<mesh::TriMesh> inv3_surface(const Inv3Project& project, std::size_t index, const std::string& name,
                                   const HeadExampleOptions& options) {
  const std::string label = name + ":surface_" + std::to_string(index) + ".vtp";
  if (index >= project.surface_vtp.size())
    return fail("failed to read " + label + ": the project has " + std::to_string(project.surface_vtp.size()) + " surfaces");
  auto surface = mesh::read_vtp_buffer(project.surface_vtp[index], label);
  if (!surface.ok()) return surface.error();
  mesh::TriMesh m = mesh::weld(*surface, options.weld_tolerance_mm);
  std::size_t dropped = 0;
  if (options.drop_loose_parts) m = keep_head_parts(m, head_mask(project.ct, options.airways.air_below_hu), dropped);
  return finish(to_patient_frame(std::move(m), patient_from_inv3(project)), 0, label);
}

Result<mesh::TriMesh> inv3_airways(const Inv3Project& project, const HeadExampleOptions& options, AirwayReport* report) {
  auto airways = extract_airways(project.ct, options.airways, report);
  if (!airways.ok()) return airways.error();
  return finish(mesh::weld(to_patient_frame(std::move(airways).value(), patient_from_grid(project)), options.weld_tolerance_mm),
                options.airway_triangles, "airways");
}

Result<HeadExample> load_head_example(const std::filesystem::path& inv3, const HeadExampleOptions& options) {
  const std::string what = "failed to load the head example " + inv3.string();
  auto project = read_inv3(inv3);
  if (!project.ok()) return project.error().context(what);
  if (project->surface_vtp.size() < 2) return fail(what + ": expected a bone and a skin surface, found " +
                                                   std::to_string(project->surface_vtp.size()));

  // The first two surfaces, told apart by size: the skin encloses the bone.
  std::array<mesh::TriMesh, 2> surfaces;
  std::array<double, 2> volume{};
  for (std::size_t s = 0; s < 2; ++s) {
    auto m = mesh::read_vtp_buffer(project->surface_vtp[s], inv3.string() + ":surface_" + std::to_string(s) + ".vtp");
    if (!m.ok()) return m.error().context(what);
    surfaces[s] = std::move(m).value();
    volume[s] = std::abs(mesh::check(surfaces[s]).volume_mm3);
  }
  const std::size_t skin_index = volume[1] >= volume[0] ? 1 : 0;

  HeadExample ex;
  const Mask head = head_mask(project->ct, options.airways.air_below_hu);
  const Affine from_inv3 = patient_from_inv3(*project);
  std::array<mesh::TriMesh, 2> layers;  // bone, skin: welded, head rest dropped, patient frame
  for (std::size_t s = 0; s < 2; ++s) {
    mesh::TriMesh m = mesh::weld(surfaces[s == 0 ? 1 - skin_index : skin_index], options.weld_tolerance_mm);
    if (options.drop_loose_parts) m = keep_head_parts(m, head, s == 0 ? ex.bone_parts_dropped : ex.skin_parts_dropped);
    layers[s] = to_patient_frame(std::move(m), from_inv3);
  }
  auto bone = finish(std::move(layers[0]), options.bone_triangles, "bone");
  if (!bone.ok()) return bone.error().context(what);
  auto skin = finish(std::move(layers[1]), options.skin_triangles, "skin");
  if (!skin.ok()) return skin.error().context(what);

  auto airways = extract_airways(project->ct, options.airways, &ex.airway_stats);
  if (!airways.ok()) return airways.error().context(what);
  auto air = finish(mesh::weld(to_patient_frame(std::move(airways).value(), patient_from_grid(*project)),
                               options.weld_tolerance_mm),
                    options.airway_triangles, "airways");
  if (!air.ok()) return air.error().context(what);

  ex.bone = std::move(bone).value();
  ex.skin = std::move(skin).value();
  ex.airways = std::move(air).value();
  ex.bone_check = mesh::check(ex.bone);
  ex.skin_check = mesh::check(ex.skin);
  ex.airways_check = mesh::check(ex.airways);
  ex.attribution = kAttribution;
  return ex;
}

}  // namespace ae::volume
