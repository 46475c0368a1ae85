// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/volume/head_example.h"

#include <cmath>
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

Result<mesh::TriMesh> finish(mesh::TriMesh m, std::size_t budget, float tolerance, const std::string& name) {
  m = make_manifold(mesh::remove_degenerate(mesh::weld(m, tolerance)));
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
  const Affine from_inv3 = patient_from_inv3(*project);
  auto bone = finish(to_patient_frame(std::move(surfaces[1 - skin_index]), from_inv3), options.bone_triangles,
                     options.weld_tolerance_mm, "bone");
  if (!bone.ok()) return bone.error().context(what);
  auto skin = finish(to_patient_frame(std::move(surfaces[skin_index]), from_inv3), options.skin_triangles,
                     options.weld_tolerance_mm, "skin");
  if (!skin.ok()) return skin.error().context(what);

  auto airways = extract_airways(project->ct, options.airways, &ex.airway_stats);
  if (!airways.ok()) return airways.error().context(what);
  auto air = finish(to_patient_frame(std::move(airways).value(), patient_from_grid(*project)), options.airway_triangles,
                    options.weld_tolerance_mm, "airways");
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
