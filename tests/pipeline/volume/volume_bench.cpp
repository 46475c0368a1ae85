// SPDX-License-Identifier: GPL-2.0-or-later
// Timings of the volume module on Debian's Cranium.inv3: wall and process CPU seconds per stage.
// Usage: volume_bench [path/to/Cranium.inv3]   (not part of ctest; the machine's load shows in wall)
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <utility>

#include "pipeline/mesh/check.h"
#include "pipeline/volume/airways.h"
#include "pipeline/volume/inv3.h"
#include "pipeline/volume/isosurface.h"
#include "pipeline/volume/volume_source.h"
#include "tests/pipeline/volume/cranium.h"

namespace {

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  void report(const char* what) {
    const auto w = std::chrono::steady_clock::now();
    const std::clock_t c = std::clock();
    std::printf("%-34s wall %7.3f s   cpu %7.3f s\n", what, std::chrono::duration<double>(w - wall).count(),
                static_cast<double>(c - cpu) / CLOCKS_PER_SEC);
    wall = w;
    cpu = c;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path file = argc > 1 ? argv[1] : ae::volume::test::kCraniumInv3;
  Clock clock;
  auto project = ae::volume::read_inv3(file);
  if (!project.ok()) {
    std::fprintf(stderr, "%s\n", project.error().message().c_str());
    return 1;
  }
  clock.report("read_inv3");
  for (int threads : {1, 2, 0}) {
    const auto bone = ae::volume::isosurface(project->ct, 226.0f, {ae::volume::Solid::above, threads});
    const std::string what = "isosurface 226 HU, threads " + std::to_string(threads);
    clock.report(what.c_str());
    if (threads == 0) std::printf("  %s\n", ae::mesh::describe(ae::mesh::check(bone)).c_str());
  }
  ae::volume::AirwayReport report;
  auto mask = ae::volume::airway_mask(project->ct, {}, &report);
  clock.report("airway_mask");
  auto air = ae::volume::extract_airways(project->ct, {}, nullptr);
  clock.report("extract_airways (mask + surface)");
  if (air.ok()) std::printf("  %s\n", ae::mesh::describe(ae::mesh::check(*air)).c_str());
  std::printf("  airway voxels %zu = %.1f cm³ in %zu components (%zu found, %zu far ones dropped)\n",
              report.airway_voxels, report.airway_mm3 / 1000.0, report.component_mm3.size(), report.components_found,
              report.components_dropped_far);
  // The layers of configs/examples/head.toml (full resolution, as print2d loads them).
  ae::volume::VolumeSource bone;
  bone.surface = 0;
  bone.pieces.body_hu = -400.0f;
  ae::volume::VolumeSource skin = bone;
  skin.surface = 1;
  ae::volume::VolumeSource airways;
  airways.kind = ae::volume::SourceKind::airways;
  for (const auto& [name, source] : {std::pair{"bone", bone}, std::pair{"skin", skin}, std::pair{"airways", airways}}) {
    auto m = ae::volume::load_volume_source(*project, source, file.filename().string());
    const std::string what = std::string("load_volume_source ") + name;
    clock.report(what.c_str());
    if (m.ok()) std::printf("  %s\n", ae::mesh::describe(ae::mesh::check(*m)).c_str());
    else std::fprintf(stderr, "%s\n", m.error().message().c_str());
  }
  return 0;
}
