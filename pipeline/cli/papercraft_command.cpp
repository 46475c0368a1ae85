// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/cli/papercraft_command.h"

#include <filesystem>
#include <ostream>

#include <fmt/format.h>

#include "common/exit_codes.h"
#include "pipeline/app/papercraft.h"
#include "pipeline/print/page.h"

namespace ae::cli {

Result<recipe::Recipe> papercraft_recipe_from_flags(const PapercraftFlags& f) {
  auto made = recipe_from_flags(f.print);
  if (!made) return made.error();
  recipe::Recipe recipe = std::move(made).value();
  recipe::PapercraftRecipe& p = recipe.papercraft;
  if (f.triangles) p.triangles = *f.triangles;
  if (f.offset_mm) p.offset_mm = *f.offset_mm;
  if (f.margin_mm) p.margin_mm = *f.margin_mm;
  if (f.tab_mm) p.tab_mm = *f.tab_mm;
  if (f.time_budget_s) p.time_budget_s = *f.time_budget_s;
  if (f.seed) p.seed = *f.seed;
  if (f.dpi) p.dpi = *f.dpi;
  if (f.single_piece) p.single_piece = true;
  if (!f.page.empty()) {
    const auto size = print::parse_paper_size(f.page);
    if (!size)
      return fail(ErrorKind::invalid_input,
                  fmt::format("--page: unknown paper size \"{}\" (known: {})", f.page, choices_text(page_choices())));
    p.page = *size;
  }
  AE_TRY(recipe::validate_settings(recipe), "invalid settings");
  return recipe;
}

int run_papercraft_command(const PapercraftFlags& flags, app::Progress& progress, std::ostream& out,
                           std::ostream& err) {
  if (flags.print.recipe.empty() && flags.print.layers.empty()) {
    err << "edutainer papercraft: give a recipe file or at least one --layer NAME:INK:FILE\n";
    return kExitUsage;
  }
  auto recipe = papercraft_recipe_from_flags(flags);
  if (!recipe) {
    err << "edutainer papercraft: " << recipe.error().message() << "\n";
    return kExitUsage;
  }
  auto result = app::run_papercraft(*recipe, flags.print.out, progress);
  if (!result) {
    err << "edutainer papercraft: " << result.error().message() << "\n";
    return exit_code_for(result.error());
  }
  if (!flags.print.quiet) {
    const std::filesystem::path dir = std::filesystem::absolute(result->out_dir);
    out << fmt::format("{} faces, {} pieces on {} pages; wrote {} files in {:.2f} s to {}\n", result->faces,
                       result->pieces, result->pages, result->files.size(), result->seconds, dir.string());
    for (const auto* figures : {&result->external, &result->internal})
      for (const papercraft::RevealRow& row : figures->rows)
        out << fmt::format(
            "  {:<12} {:<8} under {:<10} {:<8}  IoU {:.3f}  (wrapped mesh {:.3f})  contrast {:.2f}  {}\n", row.layer,
            row.ink, row.light, row.lighting, row.iou, row.iou_wrapped, row.contrast,
            row.revealed ? "revealed" : "NOT revealed");
  }
  if (!result->revealed) {
    for (const auto* figures : {&result->external, &result->internal})
      for (const std::string& failure : figures->failures) err << "  " << failure << "\n";
    err << "warning: the lit renders do not pass their reveal check (see report.json)\n";
    if (flags.strict) return kExitCheckFailed;
  }
  return kExitOk;
}

}  // namespace ae::cli
