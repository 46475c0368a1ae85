// SPDX-License-Identifier: GPL-2.0-or-later
// bench_paper_mesh: make_paper_meshes on the atlas pelvis scene (configs/examples/pelvis.toml's
// layers) at 48, 192 and 768 triangles (or the counts given). Loading is timed apart. Prints plain
// key=value lines: wall and process CPU seconds, smallest angle, how far the paper sits from the
// structures (mean and largest vertex distance against the offset).
//   bench_paper_mesh [--data DIR] [--offset MM] [COUNT...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "pipeline/mesh/layer_files.h"
#include "pipeline/mesh/load_meshes.h"
#include "pipeline/papercraft/closest_point.h"
#include "pipeline/papercraft/paper_mesh.h"
#include "tests/bench/bench_clock.h"
#include "tests/support/paths.h"

namespace {

using ae::bench::Clock;
using ae::bench::cpu_seconds;
using ae::bench::seconds_since;

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path data = ae::test::shared_data("spl-abdominal-atlas/Data");
  ae::papercraft::PaperMeshOptions options;
  std::vector<int> counts;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--data" && i + 1 < argc)
      data = argv[++i];
    else if (arg == "--offset" && i + 1 < argc)
      options.offset_mm = std::stod(argv[++i]);
    else if (!arg.empty() && arg[0] != '-')
      counts.push_back(std::stoi(arg));
    else {
      std::fprintf(stderr, "usage: bench_paper_mesh [--data DIR] [--offset MM] [COUNT...]\n");
      return 2;
    }
  }
  if (counts.empty()) counts = {48, 192, 768};
  const std::vector<std::vector<std::string>> patterns = {
      {"Model_299_Pelvis.vtk", "Model_600_Sacrum.vtk", "Model_50[1-5]_Lumbar*.vtk"},
      {"*psoas*.vtk", "*iliacus*.vtk", "*gluteus*.vtk"},
      {"Model_7_aorta.vtk", "Model_8_inferior_vena_cava.vtk", "*iliac_artery*.vtk", "*iliac_vein*.vtk"}};
  const auto t_load = Clock::now();
  std::vector<std::vector<ae::mesh::TriMesh>> meshes;
  std::size_t triangles = 0;
  for (const auto& p : patterns) {
    auto files = ae::mesh::expand_layer_files(p, data);
    if (!files) {
      std::fprintf(stderr, "bench_paper_mesh: %s\n", files.error().message().c_str());
      return 1;
    }
    auto loaded = ae::mesh::load_meshes(*files);
    if (!loaded) {
      std::fprintf(stderr, "bench_paper_mesh: %s\n", loaded.error().message().c_str());
      return 1;
    }
    for (const auto& m : *loaded) triangles += m.triangles.size();
    meshes.push_back(std::move(loaded).value());
  }
  std::printf("scene_triangles=%zu load_s=%.3f\n", triangles, seconds_since(t_load));
  std::vector<std::vector<const ae::mesh::TriMesh*>> layers;
  std::vector<const ae::mesh::TriMesh*> all;
  for (const auto& layer : meshes) {
    layers.emplace_back();
    for (const auto& m : layer) layers.back().push_back(&m), all.push_back(&m);
  }
  auto index = ae::papercraft::SurfaceIndex::build(all, "scene");
  if (!index) return 1;
  for (const int n : counts) {
    options.target_triangles = n;
    const double cpu0 = cpu_seconds();
    const auto t0 = Clock::now();
    auto r = ae::papercraft::make_paper_meshes(layers, options);
    const double wall = seconds_since(t0), cpu = cpu_seconds() - cpu0;
    if (!r) {
      std::printf("triangles=%d error=\"%s\"\n", n, r.error().message().c_str());
      continue;
    }
    double sum = 0, largest = 0;
    for (const auto& p : r->paper.positions) {
      const double d = std::sqrt(index->closest(ae::papercraft::to_vec3d(p)).squared_distance);
      sum += d;
      largest = std::max(largest, d);
    }
    std::printf(
        "triangles=%zu wall_s=%.3f cpu_s=%.3f min_angle_deg=%.1f offset_mm=%.1f mean_distance_mm=%.1f "
        "max_distance_mm=%.1f\n",
        r->paper.triangles.size(), wall, cpu, r->min_angle_deg, options.offset_mm,
        sum / static_cast<double>(r->paper.positions.size()), largest);
  }
  return 0;
}
