// SPDX-License-Identifier: GPL-2.0-or-later
// The paper mesh on the atlas pelvis scene (bones, muscles, vessels as in configs/examples/pelvis.toml),
// skipped where ../shared/data is absent.
#include <gtest/gtest.h>

#include "pipeline/mesh/layer_files.h"
#include "pipeline/mesh/load_meshes.h"
#include "pipeline/papercraft/paper_mesh.h"
#include "tests/pipeline/papercraft/paper_mesh_checks.h"
#include "tests/support/shared_data.h"

namespace ae::papercraft {
namespace {

/// The three layers of configs/examples/pelvis.toml.
std::vector<std::vector<mesh::TriMesh>> pelvis_layers(const std::filesystem::path& data) {
  const std::vector<std::vector<std::string>> patterns = {
      {"Model_299_Pelvis.vtk", "Model_600_Sacrum.vtk", "Model_50[1-5]_Lumbar*.vtk"},
      {"*psoas*.vtk", "*iliacus*.vtk", "*gluteus*.vtk"},
      {"Model_7_aorta.vtk", "Model_8_inferior_vena_cava.vtk", "*iliac_artery*.vtk", "*iliac_vein*.vtk"}};
  std::vector<std::vector<mesh::TriMesh>> out;
  for (const auto& p : patterns) {
    auto files = mesh::expand_layer_files(p, data);
    EXPECT_TRUE(files.ok()) << files.error().message();
    if (!files) return {};
    auto meshes = mesh::load_meshes(*files);
    EXPECT_TRUE(meshes.ok()) << meshes.error().message();
    if (!meshes) return {};
    out.push_back(std::move(meshes).value());
  }
  return out;
}

TEST(PaperMeshRealData, PelvisAt48IsClosedEnclosingAndGuarded) {
  const auto data = ae::test::shared_data("spl-abdominal-atlas/Data");
  AE_SKIP_UNLESS_EXISTS(data);
  const auto layers = pelvis_layers(data);
  ASSERT_EQ(layers.size(), 3u);
  std::vector<std::vector<const mesh::TriMesh*>> refs;
  std::vector<const mesh::TriMesh*> all;
  for (const auto& layer : layers) {
    refs.emplace_back();
    for (const auto& m : layer) refs.back().push_back(&m), all.push_back(&m);
  }
  auto r = make_paper_meshes(refs, PaperMeshOptions{});
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->paper.triangles.size(), 48u);
  test::expect_closed_genus0(r->paper);
  EXPECT_GE(test::smallest_angle_deg(r->paper), 15.0 - 1e-3);
  EXPECT_EQ(test::count_outside(r->paper, all), 0u);
  EXPECT_LE(test::largest_fold_deg(r->paper), 150.0 + 1e-3);
  EXPECT_EQ(test::self_intersections(r->paper), 0u);
  ASSERT_EQ(r->wrapped.size(), 3u);
  for (std::size_t l = 0; l < 3; ++l) {
    SCOPED_TRACE(l);
    EXPECT_EQ(r->wrapped[l].triangles, r->paper.triangles);
    test::expect_closed_genus0(r->wrapped[l]);
    EXPECT_EQ(test::count_outside(r->wrapped[l], refs[l]), 0u);
  }
  std::printf("pelvis paper mesh: %zu triangles, smallest angle %.1f degrees\n", r->paper.triangles.size(),
              r->min_angle_deg);
}

}  // namespace
}  // namespace ae::papercraft
