// SPDX-License-Identifier: GPL-2.0-or-later
// Real data (skipped where absent): the 94 SPL abdominal atlas meshes (legacy VTK, binary
// strips) and the two VTP surfaces of InVesalius' Cranium.inv3 (zlib + base64).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "pipeline/mesh/check.h"
#include "pipeline/mesh/decimate.h"
#include "pipeline/mesh/layer_files.h"
#include "pipeline/mesh/load_meshes.h"
#include "pipeline/mesh/read_mesh.h"
#include "pipeline/mesh/weld.h"
#include "tests/support/shared_data.h"

namespace ae::mesh {
namespace {

const std::filesystem::path kCranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";

struct Expected {
  std::size_t points = 0, welded = 0, triangles = 0;
};

/// Expected counts per file from CLOSED.tsv (points, welded points) and STATS.tsv (triangles).
std::map<std::string, Expected> expected_counts(const std::filesystem::path& atlas) {
  std::map<std::string, Expected> out;
  std::ifstream closed(atlas / "CLOSED.tsv");
  const std::regex re(R"(^(\S+)\tpts=(\d+) welded=(\d+))");
  for (std::string line; std::getline(closed, line);) {
    std::smatch m;
    if (std::regex_search(line, m, re)) {
      out[m[1]].points = std::stoul(m[2]);
      out[m[1]].welded = std::stoul(m[3]);
    }
  }
  std::ifstream stats(atlas / "STATS.tsv");
  std::string line;
  std::getline(stats, line);  // header
  while (std::getline(stats, line)) {
    std::istringstream in(line);
    std::string file, bytes, format, points, triangles;
    in >> file >> bytes >> format >> points >> triangles;
    if (!file.empty()) out[file].triangles = std::stoul(triangles);
  }
  return out;
}

TEST(MeshRealData, WholeAtlasLoadsWeldsAndIsClosedManifoldOriented) {
  const auto atlas = ae::test::shared_data("spl-abdominal-atlas");
  AE_SKIP_UNLESS_EXISTS(atlas / "Data");
  const auto expected = expected_counts(atlas);
  auto files = expand_layer_files({"Data/*.vtk"}, atlas);
  ASSERT_TRUE(files.ok()) << files.error().message();
  ASSERT_EQ(files->size(), 94u);

  LoadOptions raw_opts;
  raw_opts.weld = false;
  raw_opts.remove_degenerate = false;
  auto raw = load_meshes(*files, raw_opts);
  ASSERT_TRUE(raw.ok()) << raw.error().message();
  auto meshes = load_meshes(*files, LoadOptions{});
  ASSERT_TRUE(meshes.ok()) << meshes.error().message();

  std::size_t triangles = 0;
  for (std::size_t i = 0; i < files->size(); ++i) {
    const std::string name = (*files)[i].filename().string();
    SCOPED_TRACE(name);
    const TriMesh& m = (*meshes)[i];
    EXPECT_EQ(m.source, (*files)[i].string());
    const MeshReport r = check(m);
    EXPECT_TRUE(r.closed) << describe(r);
    EXPECT_TRUE(r.manifold) << describe(r);
    EXPECT_TRUE(r.oriented) << describe(r);
    EXPECT_EQ(r.degenerate_triangles, 0u);
    ASSERT_TRUE(expected.count(name)) << "not listed in CLOSED.tsv/STATS.tsv";
    const Expected& e = expected.at(name);
    EXPECT_EQ((*raw)[i].positions.size(), e.points);
    EXPECT_EQ((*raw)[i].triangles.size(), e.triangles);
    EXPECT_EQ(m.positions.size(), e.welded);
    EXPECT_EQ(m.triangles.size(), e.triangles);
    triangles += m.triangles.size();
  }
  EXPECT_GT(triangles, 1'150'000u);
  EXPECT_LT(triangles, 1'250'000u);
}

TEST(MeshRealData, AtlasMeshesDecimateClosedWithinOnePercent) {
  const auto data = ae::test::shared_data("spl-abdominal-atlas/Data");
  AE_SKIP_UNLESS_EXISTS(data);
  auto files = expand_layer_files({"Model_10_gallbladder.vtk", "Model_7_aorta.vtk", "Model_50[1-2]_*.vtk"}, data);
  ASSERT_TRUE(files.ok()) << files.error().message();
  auto meshes = load_meshes(*files, LoadOptions{});
  ASSERT_TRUE(meshes.ok()) << meshes.error().message();
  for (const TriMesh& m : *meshes) {
    SCOPED_TRACE(m.source);
    const MeshReport before = check(m);
    auto d = decimate(m, DecimateTarget{std::nullopt, 0.1});
    ASSERT_TRUE(d.ok()) << d.error().message();
    const MeshReport after = check(*d);
    const double want = std::round(0.1 * static_cast<double>(m.triangles.size()));
    EXPECT_LE(std::fabs(static_cast<double>(after.triangles) - want), std::max(1.0, 0.01 * want));
    EXPECT_TRUE(after.closed && after.manifold && after.oriented) << describe(after);
    EXPECT_NEAR(after.volume_mm3, before.volume_mm3, 0.05 * before.volume_mm3);
  }
}

TEST(MeshRealData, CraniumSurfacesFromInvesaliusExample) {
  AE_SKIP_UNLESS_EXISTS(kCranium);
  ae::test::TempDir dir;
  const std::string cmd = fmt::format("tar xzf '{}' -C '{}'", kCranium.string(), dir.path().string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::map<std::string, std::filesystem::path> surfaces;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    if (e.path().extension() == ".vtp") surfaces[e.path().filename().string()] = e.path();
  ASSERT_EQ(surfaces.count("surface_0.vtp"), 1u);
  ASSERT_EQ(surfaces.count("surface_1.vtp"), 1u);

  auto bone = read_mesh(surfaces["surface_0.vtp"]);
  ASSERT_TRUE(bone.ok()) << bone.error().message();
  EXPECT_EQ(bone->positions.size(), 205777u);
  EXPECT_EQ(bone->triangles.size(), 399757u);
  EXPECT_FALSE(check(weld(*bone)).closed) << "the bone is open where the scan ends";

  auto skin = read_mesh(surfaces["surface_1.vtp"]);
  ASSERT_TRUE(skin.ok()) << skin.error().message();
  EXPECT_EQ(skin->triangles.size(), 280251u);
  const MeshReport r = check(weld(*skin));
  EXPECT_TRUE(r.manifold) << describe(r);
  EXPECT_EQ(r.inconsistent_edges, 0u) << describe(r);
  EXPECT_GT(r.volume_mm3, 0.0);
  // The head fits the CT volume: 256 × 0.957 mm across, 108 × 1.5 mm high.
  const Box3 box = bounds(*skin);
  for (int i = 0; i < 3; ++i) EXPECT_LT(box.max[i] - box.min[i], 260.0f);
}

}  // namespace
}  // namespace ae::mesh
