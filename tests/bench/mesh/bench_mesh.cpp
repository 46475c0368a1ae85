// SPDX-License-Identifier: GPL-2.0-or-later
// Mesh input layer benchmark: load the whole SPL abdominal atlas (94 legacy VTK files) with
// load_meshes, then decimate every mesh to 10 %. Prints plain key=value lines.
//   bench_mesh [--threads N] [--atlas DIR] [--load-only]
// DIR defaults to $AE_SHARED_DATA/spl-abdominal-atlas/Data (else the configured shared data).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "pipeline/mesh/check.h"
#include "pipeline/mesh/decimate.h"
#include "pipeline/mesh/layer_files.h"
#include "pipeline/mesh/load_meshes.h"
#include "tests/bench/bench_clock.h"
#include "tests/support/paths.h"

namespace {

using ae::bench::cpu_seconds;
using ae::bench::seconds_since;

std::size_t triangle_count(const std::vector<ae::mesh::TriMesh>& meshes) {
  std::size_t n = 0;
  for (const auto& m : meshes) n += m.triangles.size();
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned threads = 0;
  bool load_only = false;
  std::filesystem::path atlas = ae::test::shared_data("spl-abdominal-atlas/Data");
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--threads" && i + 1 < argc)
      threads = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (arg == "--atlas" && i + 1 < argc)
      atlas = argv[++i];
    else if (arg == "--load-only")
      load_only = true;
    else {
      std::fprintf(stderr, "usage: bench_mesh [--threads N] [--atlas DIR] [--load-only]\n");
      return 2;
    }
  }
  auto files = ae::mesh::expand_layer_files({"*.vtk"}, atlas);
  if (!files) {
    std::fprintf(stderr, "%s\n", files.error().message().c_str());
    return 1;
  }
  ae::mesh::LoadOptions options;
  options.threads = threads;

  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  auto meshes = ae::mesh::load_meshes(*files, options);
  const double load_s = seconds_since(t0);
  const double load_cpu = cpu_seconds() - c0;
  if (!meshes) {
    std::fprintf(stderr, "%s\n", meshes.error().message().c_str());
    return 1;
  }
  std::size_t closed = 0;
  for (const auto& m : *meshes) closed += ae::mesh::check(m).closed ? 1 : 0;
  std::puts(fmt::format("files={} threads={}", files->size(), threads).c_str());
  std::puts(fmt::format("load_atlas_s={:.3f} triangles={} closed={} cpu_s={:.3f}", load_s, triangle_count(*meshes),
                        closed, load_cpu)
                .c_str());

  if (load_only) return 0;

  const double c1 = cpu_seconds();
  const auto t1 = std::chrono::steady_clock::now();
  auto decimated = ae::mesh::decimate_all(*meshes, ae::mesh::DecimateTarget{std::nullopt, 0.1}, threads);
  const double dec_s = seconds_since(t1);
  const double dec_cpu = cpu_seconds() - c1;
  if (!decimated) {
    std::fprintf(stderr, "%s\n", decimated.error().message().c_str());
    return 1;
  }
  std::size_t still_closed = 0;
  for (const auto& m : *decimated) still_closed += ae::mesh::check(m).closed ? 1 : 0;
  std::puts(fmt::format("decimate_atlas_10pct_s={:.3f} triangles={} closed={} cpu_s={:.3f}", dec_s,
                        triangle_count(*decimated), still_closed, dec_cpu)
                .c_str());
  return 0;
}
