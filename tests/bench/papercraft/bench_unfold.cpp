// SPDX-License-Identifier: GPL-2.0-or-later
// bench_unfold: unfold (papercraft::unfold) and pack (pack_pieces) icospheres of 320, 1280 and 5120
// faces (radius 50 mm) and, when the shared data is there, the pelvis paper mesh at 48, 192 and 768
// triangles; each net then checked by the independent checker. One key=value line per mesh:
//   bench_unfold mesh=icosphere-1280 faces=1280 unfold_s=.. pack_s=.. total_s=.. check_s=.. pieces=.. pages=..
// Times are the best of --repeat runs (default 3), wall clock, plus process CPU seconds.
//   bench_unfold [--repeat N] [--page A4|A3] [--pelvis-scale S] [--write-obj DIR] [--no-pelvis]
// --write-obj writes each paper mesh as DIR/NAME.obj (mm) for blender_paper_model.sh.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "pipeline/mesh/layer_files.h"
#include "pipeline/mesh/load_meshes.h"
#include "pipeline/papercraft/net_check.h"
#include "pipeline/papercraft/net_obj.h"
#include "pipeline/papercraft/pack.h"
#include "pipeline/papercraft/paper_mesh.h"
#include "pipeline/papercraft/unfold.h"
#include "tests/bench/bench_clock.h"
#include "tests/support/icosphere.h"
#include "tests/support/paths.h"

namespace {

using ae::bench::Clock;
using ae::bench::cpu_seconds;
using ae::bench::seconds_since;

namespace pc = ae::papercraft;
struct Case {
  std::string name;
  ae::mesh::TriMesh paper;
};

pc::Sheet sheet_named(const std::string& name) {
  if (name == "A3") return {297, 420, 10, "A3"};
  return {210, 297, 10, "A4"};
}

// The pelvis scene's layers (as bench_render), their paper mesh at `triangles`, scaled about its centre.
bool pelvis_cases(int triangles, double scale, std::vector<Case>& cases) {
  const std::filesystem::path data = ae::test::shared_data("spl-abdominal-atlas/Data");
  if (!std::filesystem::exists(data)) {
    std::fprintf(stderr, "bench_unfold: no atlas at %s (set AE_SHARED_DATA); pelvis skipped\n", data.c_str());
    return false;
  }
  const std::vector<std::vector<std::string>> defs = {
      {"Model_299_Pelvis.vtk", "Model_600_Sacrum.vtk", "Model_50[1-5]_Lumbar*.vtk"},
      {"*psoas*.vtk", "*iliacus*.vtk", "*gluteus*.vtk"},
      {"Model_7_aorta.vtk", "Model_8_inferior_vena_cava.vtk", "*iliac_artery*.vtk", "*iliac_vein*.vtk"}};
  static std::vector<std::vector<ae::mesh::TriMesh>> meshes;  // loaded once for all counts
  if (meshes.empty())
    for (const auto& d : defs) {
      auto files = ae::mesh::expand_layer_files(d, data);
      if (!files) return std::fprintf(stderr, "bench_unfold: %s\n", files.error().message().c_str()), false;
      auto loaded = ae::mesh::load_meshes(*files);
      if (!loaded) return std::fprintf(stderr, "bench_unfold: %s\n", loaded.error().message().c_str()), false;
      meshes.push_back(std::move(*loaded));
    }
  std::vector<std::vector<const ae::mesh::TriMesh*>> layers;
  for (const auto& layer : meshes) {
    layers.emplace_back();
    for (const auto& m : layer) layers.back().push_back(&m);
  }
  pc::PaperMeshOptions options;
  options.target_triangles = triangles;
  const auto t0 = Clock::now();
  auto paper = pc::make_paper_meshes(layers, options);
  if (!paper)
    return std::fprintf(stderr, "bench_unfold: pelvis %d: %s\n", triangles, paper.error().message().c_str()), false;
  std::printf("bench_unfold paper_mesh=pelvis-%d triangles=%zu seconds=%.3f\n", triangles,
              paper->paper.triangles.size(), seconds_since(t0));
  ae::mesh::TriMesh m = std::move(paper->paper);
  const ae::mesh::Box3 box = ae::mesh::bounds(m);
  for (auto& p : m.positions)
    for (int i = 0; i < 3; ++i)
      p[i] = static_cast<float>((box.min[i] + box.max[i]) / 2 + scale * (p[i] - (box.min[i] + box.max[i]) / 2));
  cases.push_back({fmt::format("pelvis-{}", triangles), std::move(m)});
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  std::string page = "A4";
  double pelvis_scale = 0.5;
  bool pelvis = true;
  std::filesystem::path obj_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::stoi(argv[++i]));
    else if (arg == "--page" && i + 1 < argc)
      page = argv[++i];
    else if (arg == "--pelvis-scale" && i + 1 < argc)
      pelvis_scale = std::stod(argv[++i]);
    else if (arg == "--write-obj" && i + 1 < argc)
      obj_dir = argv[++i];
    else if (arg == "--no-pelvis")
      pelvis = false;
    else {
      std::fprintf(
          stderr,
          "usage: bench_unfold [--repeat N] [--page A4|A3] [--pelvis-scale S] [--write-obj DIR] [--no-pelvis]\n");
      return 2;
    }
  }
  std::vector<Case> cases;
  for (int level : {2, 3, 4}) {
    ae::mesh::TriMesh m = ae::test::icosphere(level, 50.0);
    cases.push_back({fmt::format("icosphere-{}", m.triangles.size()), std::move(m)});
  }
  if (pelvis)
    for (int t : {48, 192, 768}) pelvis_cases(t, pelvis_scale, cases);

  pc::UnfoldOptions options;
  options.sheet = sheet_named(page);
  int failures = 0;
  for (const Case& c : cases) {
    if (!obj_dir.empty()) {
      std::filesystem::create_directories(obj_dir);
      std::ofstream(obj_dir / (c.name + ".obj")) << pc::paper_obj_text(c.paper);
    }
    double best_unfold = 1e300, best_pack = 1e300, best_total = 1e300, cpu = 0;
    pc::Net net;
    std::string error;
    for (int r = 0; r < repeat && error.empty(); ++r) {
      const double cpu0 = cpu_seconds();
      const auto t0 = Clock::now();
      auto unfolded = pc::unfold(c.paper, options);
      const double unfold_s = seconds_since(t0);
      if (!unfolded) {
        error = unfolded.error().message();
        break;
      }
      const auto t1 = Clock::now();
      if (auto s = pc::pack_pieces(*unfolded); !s) {
        error = s.error().message();
        break;
      }
      const double pack_s = seconds_since(t1), total_s = seconds_since(t0);
      if (total_s < best_total) cpu = cpu_seconds() - cpu0;
      best_unfold = std::min(best_unfold, unfold_s), best_pack = std::min(best_pack, pack_s);
      best_total = std::min(best_total, total_s);
      net = std::move(*unfolded);
    }
    if (!error.empty()) {
      ++failures;
      std::printf("bench_unfold mesh=%s faces=%zu status=failed error=\"%s\"\n", c.name.c_str(),
                  c.paper.triangles.size(), error.c_str());
      continue;
    }
    const auto t2 = Clock::now();
    const pc::NetCheck check = pc::check_net(c.paper, net);
    const double check_s = seconds_since(t2);
    std::printf(
        "bench_unfold mesh=%s faces=%zu unfold_s=%.4f pack_s=%.4f total_s=%.4f cpu_s=%.4f check_s=%.4f pieces=%zu "
        "pages=%d overlap_mm2=%.3g max_edge_error=%.2g check=%s\n",
        c.name.c_str(), c.paper.triangles.size(), best_unfold, best_pack, best_total, cpu, check_s, net.pieces.size(),
        net.pages, check.overlap_area_mm2, check.max_edge_length_error, pc::passes(check) ? "pass" : "FAIL");
    if (!pc::passes(check)) {
      ++failures;
      for (std::size_t i = 0; i < std::min<std::size_t>(5, check.problems.size()); ++i)
        std::printf("  problem: %s\n", check.problems[i].c_str());
    }
  }
  return failures == 0 ? 0 : 1;
}
