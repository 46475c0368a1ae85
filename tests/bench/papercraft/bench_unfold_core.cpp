// SPDX-License-Identifier: GPL-2.0-or-later
// The unfolder alone (no files): paper-mesh-like wrapped boxes of 48, 192, 768 faces, icospheres of
// radius 50 mm and their star-shaped, non-convex variants, A4 with 10 mm margins, 5 mm tabs. Best of --repeat runs.
// Prints key=value lines.
//   bench_unfold_core [--repeat N] [--single-piece SECONDS]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "pipeline/papercraft/unfold.h"
#include "tests/pipeline/papercraft/papercraft_meshes.h"
#include "tests/support/icosphere.h"

namespace {

void run(const ae::mesh::TriMesh& mesh, const std::string& name, const ae::papercraft::UnfoldOptions& options,
         int repeat) {
  double best = 1e30;
  std::size_t pieces = 0, tabs = 0;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto net = ae::papercraft::unfold(mesh, options);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!net.ok()) {
      fmt::print("mesh={} error=\"{}\"\n", name, net.error().message());
      return;
    }
    best = std::min(best, s);
    pieces = net->pieces.size();
    tabs = net->tabs.size();
  }
  fmt::print("mesh={} faces={} single_piece={} seconds={:.4f} pieces={} tabs={}\n", name, mesh.triangles.size(),
             options.single_piece ? 1 : 0, best, pieces, tabs);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  double single_piece = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--repeat")
      repeat = std::max(1, std::atoi(argv[i + 1]));
    else if (arg == "--single-piece")
      single_piece = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: bench_unfold_core [--repeat N] [--single-piece SECONDS]\n");
      return 2;
    }
  }
  ae::papercraft::UnfoldOptions options;
  for (int level = 1; level <= 3; ++level)
    run(ae::test::wrapped_box(level), fmt::format("wrapped_box{}", 12 << (2 * level)), options, repeat);
  for (int level = 2; level <= 4; ++level) {
    run(ae::test::icosphere(level, 50), fmt::format("icosphere{}", 20 << (2 * level)), options, repeat);
    run(ae::test::star_sphere(level), fmt::format("star{}", 20 << (2 * level)), options, repeat);
  }
  if (single_piece >= 0) {
    options.single_piece = true;
    options.time_budget_s = single_piece;
    for (int level = 1; level <= 3; ++level)
      run(ae::test::wrapped_box(level), fmt::format("wrapped_box{}", 12 << (2 * level)), options, 1);
    for (int level = 2; level <= 3; ++level)
      run(ae::test::icosphere(level, 50), fmt::format("icosphere{}", 20 << (2 * level)), options, 1);
  }
  return 0;
}
