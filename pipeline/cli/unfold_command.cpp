// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/cli/unfold_command.h"

#include <cmath>
#include <filesystem>
#include <ostream>

#include <fmt/format.h>

#include "common/exit_codes.h"
#include "pipeline/print/page.h"

namespace ae::cli {
namespace {

// A number a user typed: finite and within (low, high] or [low, high].
Result<double> checked(const char* flag, std::optional<double> value, double fallback, double low, double high,
                       bool low_inclusive) {
  const double v = value.value_or(fallback);
  if (!std::isfinite(v)) return fail(ErrorKind::invalid_input, fmt::format("{}: {} is not a finite number", flag, v));
  if ((low_inclusive ? v < low : v <= low) || v > high)
    return fail(ErrorKind::invalid_input, fmt::format("{}: {:g} is out of range ({:g} {} value <= {:g})", flag, v, low,
                                                      low_inclusive ? "<=" : "<", high));
  return v;
}

}  // namespace

Result<app::UnfoldRun> unfold_run_from_flags(const UnfoldFlags& flags) {
  if (flags.mesh.empty()) return fail(ErrorKind::invalid_input, "give a mesh file (OBJ, STL, PLY, OFF, VTK, VTP)");
  if (flags.out.empty()) return fail(ErrorKind::invalid_input, "--out: give an output folder");
  auto margin = checked("--margin", flags.margin_mm, 10, 0, kMaxMarginMm, true);
  if (!margin) return margin.error();
  auto tab = checked("--tab", flags.tab_mm, 5, 0, kMaxTabMm, false);
  if (!tab) return tab.error();
  auto scale = checked("--scale", flags.scale, 1, 0, kMaxScale, false);
  if (!scale) return scale.error();
  if (!print::parse_paper_size(flags.page))
    return fail(ErrorKind::invalid_input, fmt::format("--page: unknown page \"{}\" (A4, A3, Letter)", flags.page));
  auto sheet = app::sheet_for(flags.page, *margin);
  if (!sheet) return sheet.error().context("--margin");
  std::error_code ec;
  if (std::filesystem::exists(flags.out, ec) && !std::filesystem::is_directory(flags.out, ec))
    return fail(ErrorKind::invalid_input, fmt::format("--out: \"{}\" exists and is not a folder", flags.out));
  app::UnfoldRun run;
  run.mesh = flags.mesh;
  run.out = flags.out;
  run.sheet = *sheet;
  run.tab_mm = *tab;
  run.scale = *scale;
  run.single_piece = flags.single_piece;
  return run;
}

int run_unfold_command(const UnfoldFlags& flags, const app::Unfolder& unfolder, app::Progress& progress,
                       std::ostream& out, std::ostream& err) {
  auto run = unfold_run_from_flags(flags);
  if (!run) {
    err << "edutainer unfold: " << run.error().message() << "\n";
    return kExitUsage;
  }
  auto result = app::run_unfold(*run, unfolder, progress);
  if (!result) {
    err << "edutainer unfold: " << result.error().message() << "\n";
    return exit_code_for(result.error());
  }
  if (!flags.quiet) {
    const std::filesystem::path dir = std::filesystem::absolute(result->out_dir);
    const papercraft::NetReport& r = result->report;
    out << fmt::format("{} faces, {} piece(s) on {} {} page(s), {} tabs; wrote {} files in {:.2f} s to {}\n", r.faces,
                       r.pieces, r.pages, r.sheet, r.tabs, result->files.size(), r.seconds, dir.string());
    for (const std::string& file : result->files) out << "  " << (dir / file).string() << "\n";
  }
  return kExitOk;
}

}  // namespace ae::cli
