// SPDX-License-Identifier: GPL-2.0-or-later
// The `edutainer unfold` run: a closed mesh in, a print-ready papercraft net out (paper.obj,
// net.obj, net-N.svg, net.pdf, report.json), all or nothing (print::OutputSet).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "firmware_iface/core/result.h"
#include "pipeline/app/progress.h"
#include "pipeline/mesh/tri_mesh.h"
#include "pipeline/papercraft/net.h"
#include "pipeline/papercraft/net_report.h"

namespace ae::app {

struct UnfoldRun {
  std::filesystem::path mesh;  // any file mesh::read_mesh reads; welded before use
  std::filesystem::path out;   // created; the previous set there is replaced only on success
  papercraft::Sheet sheet;
  double tab_mm = 5;
  double scale = 1;  // applied to the mesh's coordinates (mm) before anything else
  bool single_piece = false;
  double time_budget_s = 10;  // of the --single-piece search
};

/// The unfolder behind the run: the contract's papercraft::check_unfoldable and papercraft::unfold,
/// behind a seam so the run is tested with hand-made nets and the unfolder is wired in one place
/// (native_unfolder, unfold_native.cpp).
struct Unfolder {
  std::function<Status(const mesh::TriMesh& paper)> check;
  std::function<Result<papercraft::Net>(const mesh::TriMesh& paper, const UnfoldRun& run)> unfold;
};

/// papercraft::check_unfoldable and papercraft::unfold with the run's sheet, tab, single-piece and budget.
[[nodiscard]] Unfolder native_unfolder();

/// A sheet by paper name (A4, A3, Letter; any case), portrait, with `margin_mm` on every side.
/// Errors (invalid_input): an unknown name, a margin that is not finite, negative, or leaves less
/// than 10 mm of printable area either way.
[[nodiscard]] Result<papercraft::Sheet> sheet_for(const std::string& page, double margin_mm);

/// The largest relative difference between a face's side on the net and the same edge in 3D.
[[nodiscard]] double max_edge_length_error(const mesh::TriMesh& paper, const papercraft::Net& net);

struct UnfoldResult {
  std::filesystem::path out_dir;
  std::vector<std::string> files;  // in writing order
  papercraft::NetReport report;
};

/// Read and weld the mesh, scale it, check it, unfold, pack, write every file through one
/// OutputSet. Nothing is created or replaced in `run.out` unless every step succeeded. Errors name
/// the file or the problem (kind invalid_input for what the user can fix).
[[nodiscard]] Result<UnfoldResult> run_unfold(const UnfoldRun& run, const Unfolder& unfolder, Progress& progress);

}  // namespace ae::app
