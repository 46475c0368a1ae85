// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer`: the print pipeline's command line. main() only parses the flags; the subcommands
// are pipeline/cli/commands.h's run_* functions. Exceptions stop here. Exit codes: 0 ok,
// 1 failure, 2 usage or input error, 3 check failed (common/exit_codes.h).
// CLI11 2.1 trips gcc 12's -Wnull-dereference inside its own string helpers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>

#include "common/exit_codes.h"
#include "pipeline/app/progress.h"
#include "pipeline/cli/calibration_commands.h"
#include "pipeline/cli/commands.h"
#include "pipeline/cli/page_image_heap.h"
#include "pipeline/cli/papercraft_command.h"
#include "pipeline/cli/plan_command.h"
#include "pipeline/cli/unfold_command.h"

namespace {

using namespace ae;

// CLI11's Range lets NaN through (every comparison with NaN is false): numbers are checked here.
const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      double v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size()) return "not a number: " + text;
      return std::isfinite(v) ? std::string() : "not a finite number: " + text;
    },
    "FINITE");

std::string help(const std::string& what, const std::vector<std::string>& choices) {
  return what + ": " + cli::choices_text(choices);
}

int run(int argc, char** argv) {
  CLI::App app{"Anatomical Edutainer: anatomical meshes to prints that reveal their structures under coloured light"};
  app.require_subcommand(1);

  cli::Print2dFlags p;
  auto* print2d = app.add_subcommand("print2d", "Make a print-ready CMYK PDF, PNGs, filter previews, masks and a reveal report");
  print2d->add_option("recipe", p.recipe, "Recipe file (TOML); optional when --layer is given")->check(CLI::ExistingFile);
  print2d->add_option("--out", p.out, "Output folder (created; the previous set is replaced only on success)")->required();
  print2d->add_option("--layer", p.layers, "NAME:INK:FILE[,FILE...] (files may be globs; " + help("inks", cli::ink_choices()) + "); repeatable");
  print2d->add_option("--view", p.view, help("View", cli::view_choices()))->check(CLI::IsMember(cli::view_choices()));
  print2d->add_option("--projection", p.projection, help("Projection", cli::projection_choices()))
      ->check(CLI::IsMember(cli::projection_choices()));
  print2d->add_option("--page", p.page, help("Paper", cli::page_choices()))
      ->check(CLI::IsMember(cli::page_choices(), CLI::ignore_case));
  print2d->add_option("--orientation", p.orientation, help("Orientation", cli::orientation_choices()))
      ->check(CLI::IsMember(cli::orientation_choices()));
  print2d->add_option("--dpi", p.dpi, "Print resolution (72-1200)");  // ranges: recipe::limits, checked with the recipe
  print2d->add_option("--margin-mm", p.margin_mm, "Page margin in mm (0-100)");
  print2d->add_flag("--crop-marks", p.crop_marks, "Add crop marks outside the trim box");
  print2d->add_flag("--markers", p.markers,
                    "Add four ArUco markers in the margins' corners, for photocheck (margin >= 10 mm)");
  print2d->add_option("--backend", p.backend, help("Renderer (gl = OSMesa, cpu = reference rasteriser)", cli::backend_choices()))
      ->check(CLI::IsMember(cli::backend_choices()));
  print2d->add_option("--decimate-ratio", p.decimate_ratio, "Reduce every mesh to this fraction of its triangles")
      ->check(kFinite & CLI::Range(0.001, 1.0));
  print2d->add_option("--title", p.title, "Title printed in the legend");
  print2d->add_option("--attribution", p.attribution, "Data source credit printed in the legend");
  print2d->add_option("--lights", p.lights,
                      "Lights the print is made for and judged under: led | gel | ideal | a device "
                      "family (blink1, ...) | a Modbus map | FILE.csv | FILE.toml (default: the "
                      "recipe's lights, else led)");
  print2d->add_flag("--strict", p.strict,
                    "Exit with status 3 when the reveal check (measured model under the lights) fails");
  print2d->add_flag("--quiet,-q", p.quiet, "No progress output");

  cli::PapercraftFlags pc3;  // numbers: recipe::limits, checked with the recipe (named in the errors)
  auto* papercraft =
      app.add_subcommand("papercraft", "Make a foldable 3D paper model: net (SVG, PDF, OBJ) and lit renders");
  papercraft->add_option("recipe", pc3.print.recipe, "Recipe file (TOML); optional when --layer is given")
      ->check(CLI::ExistingFile);
  papercraft
      ->add_option("--out", pc3.print.out, "Output folder (created; the previous set is replaced only on success)")
      ->required();
  papercraft->add_option("--layer", pc3.print.layers, "NAME:INK:FILE[,FILE...] as print2d; repeatable");
  papercraft->add_option("--view", pc3.print.view, help("View of the lit renders", cli::view_choices()))
      ->check(CLI::IsMember(cli::view_choices()));
  papercraft->add_option("--lights", pc3.print.lights, "Lights the renders are judged under, as print2d's --lights");
  papercraft->add_option("--title", pc3.print.title, "Title for the report");
  papercraft->add_option("--triangles", pc3.triangles, "Paper mesh faces (12-20000; default 48)");
  papercraft->add_option("--offset", pc3.offset_mm, "Paper offset from the structures in mm (0-100; default 5)");
  papercraft->add_option("--page", pc3.page, help("The net's paper", cli::page_choices()))
      ->check(CLI::IsMember(cli::page_choices(), CLI::ignore_case));
  papercraft->add_option("--margin", pc3.margin_mm, "Page margin in mm (0-100; default 10)");
  papercraft->add_option("--tab", pc3.tab_mm, "Glue tab height in mm (0.5-50; default 5)");
  papercraft->add_flag("--single-piece", pc3.single_piece, "Search towards a single piece within --time-budget");
  papercraft->add_option("--time-budget", pc3.time_budget_s,
                         "Seconds for the single-piece search (0.1-3600; default 10)");
  papercraft->add_option("--seed", pc3.seed, "Seed of the unfolder's search (0-2^53; default 1)");
  papercraft->add_option("--dpi", pc3.dpi, "Texture resolution (72-1200; default 300)");
  papercraft->add_flag("--strict", pc3.strict,
                       "Exit with status 3 when a structure is not revealed in the lit renders");
  papercraft->add_flag("--quiet,-q", pc3.print.quiet, "No progress output");

  cli::VerifyFlags v;
  auto* verify = app.add_subcommand("verify", "Re-check a print folder: reveal figures, PDF and previews; exit 3 when it fails");
  verify->add_option("dir", v.dir, "A folder written by print2d")->required()->check(CLI::ExistingDirectory);
  verify->add_option("--model", v.model, help("Ink model (default measured)", cli::model_choices()))
      ->check(CLI::IsMember(cli::model_choices()));
  verify->add_option("--lights", v.lights,
                     "Lights to judge under: led | gel | ideal | a device family | a Modbus map | "
                     "FILE.csv | FILE.toml (default: the set report.json names if built-in or a "
                     "device, else led)");
  verify->add_option("--min-iou", v.min_iou, "Minimum IoU of each revealed layer against its mask (default 0.9)")
      ->check(kFinite & CLI::Range(0.0, 1.0));
  verify->add_option("--max-leak", v.max_leak, "Largest allowed ghost of another layer (default 0.15)")
      ->check(kFinite & CLI::Range(0.0, 1.0));
  verify->add_option("--light-log", v.light_log,
                     "Replay a JSON-lines light log (edutainer-sim --log): judge the page under each steady "
                     "step's light, one line per step; exit 3 naming a failing step");
  verify->add_option("--lamp", v.lamp,
                     "With --light-log: the lamp that made the log, a device family or Modbus map (default: the "
                     "log's \"device\", else the print's lights scaled by the logged levels)");
  verify->add_option("--schedule-check", v.schedule_check,
                     "With --light-log: expected steady time of each step in ms, comma-separated, * = any "
                     "(\"4000,4000,*\"); each within 20 ms");
  verify
      ->add_option("--step-tolerance", v.step_tolerance,
                   "With --light-log: a step's levels stay within this of its first line (default 0.01)")
      ->check(kFinite & CLI::Range(0.0, 0.999));
  verify
      ->add_option("--min-step-ms", v.min_step_ms,
                   "With --light-log: a steadier run shorter than this is a fade, not judged (default 500)")
      ->check(kFinite & CLI::Range(1.0, 1e12));

  cli::ChartFlags ch;
  auto* chart = app.add_subcommand("chart",
                                   "Make the calibration chart: chart.pdf (CMYK, K = 0) with C, M, Y ramps, "
                                   "overprints and four markers, chart.png, chart.json");
  chart->add_option("--out", ch.out, "Output folder (created; the previous chart set is replaced only on success)")
      ->required();
  chart->add_option("--page", ch.page, help("Paper", cli::page_choices()))
      ->check(CLI::IsMember(cli::page_choices(), CLI::ignore_case));
  chart->add_option("--dpi", ch.dpi, "Raster resolution of the chart (72-1200, default 300)");

  cli::CalibrateFlags cal;
  auto* calibrate = app.add_subcommand("calibrate",
                                       "Fit the measured ink model per light from photos of the printed "
                                       "chart; write an ink file for lights = FILE");
  calibrate->add_option("photos", cal.photos,
                        "Photos (JPEG or PNG) of the chart, each under one coloured light, "
                        "which is told from the photo");
  calibrate->add_option("--light", cal.lights,
                        "NAME=PHOTO: a photo whose light is given (red, green, blue or a light "
                        "name such as blue-led); repeatable");
  calibrate->add_option("--out", cal.out, "The ink file to write (TOML)")->required();

  cli::PhotocheckFlags pc;
  auto* photocheck = app.add_subcommand("photocheck",
                                        "Check a photo of a real print (made with print2d --markers) "
                                        "under one light against its masks: IoU and leaks; exit 3 when it fails");
  photocheck->add_option("print_dir", pc.print_dir, "The folder print2d --markers wrote")->required();
  photocheck->add_option("photo", pc.photo, "A photo (JPEG or PNG) of the print under the light")->required();
  photocheck->add_option("--light", pc.light, "The light of the photo: red, green, blue or a light name")->required();
  photocheck->add_option("--min-iou", pc.min_iou, "Minimum IoU of each revealed layer (default 0.9)")
      ->check(kFinite & CLI::Range(0.0, 1.0));
  photocheck->add_option("--max-leak", pc.max_leak, "Largest allowed ghost of another layer (default 0.15)")
      ->check(kFinite & CLI::Range(0.0, 1.0));

  cli::PlanFlags pl;
  auto* plan = app.add_subcommand("plan", "Rank the assignments of structures to inks under each light set (docs/plan.md)");
  plan->add_option("recipe", pl.recipe, "Recipe file (TOML)")->required()->check(CLI::ExistingFile);
  plan->add_option("--lights", pl.lights,
                   "Light sets to rank, comma-separated: led, gel, ideal, a device family or Modbus map, FILE.csv, "
                   "FILE.toml (default: led, gel and every catalogue family)")
      ->delimiter(',');
  plan->add_flag("--json", pl.json, "Print the ranking as JSON");
  plan->add_flag("--quiet,-q", pl.quiet, "No progress output");

  cli::UnfoldFlags u;
  auto* unfold = app.add_subcommand(
      "unfold", "Unfold a closed mesh into a papercraft net: paper.obj, net.obj, net-N.svg, net.pdf, report.json");
  unfold->add_option("mesh", u.mesh, "Mesh file (OBJ, STL, PLY, OFF, VTK, VTP): closed, manifold, genus 0")->required();
  unfold->add_option("--out", u.out, "Output folder (created; the previous set is replaced only on success)")
      ->required();
  unfold->add_option("--page", u.page, help("Paper (default A4)", cli::page_choices()));
  unfold->add_option("--margin", u.margin_mm, "Page margin in mm (0-100, default 10)");
  unfold->add_option("--tab", u.tab_mm, "Glue tab height in mm (up to 50, default 5)");
  unfold->add_option("--scale", u.scale, "Scale the mesh's coordinates (mm) by S (up to 1000, default 1)");
  unfold->add_flag("--single-piece", u.single_piece, "Search towards one piece (10 s budget)");
  unfold->add_flag("--quiet,-q", u.quiet, "No progress output");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the help or the error
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (print2d->parsed()) {
    app::StreamProgress progress(stderr, p.quiet);
    return cli::run_print2d_command(p, progress, std::cout, std::cerr);
  }
  if (papercraft->parsed()) {
    app::StreamProgress progress(stderr, pc3.print.quiet);
    return cli::run_papercraft_command(pc3, progress, std::cout, std::cerr);
  }
  if (plan->parsed()) {
    app::StreamProgress progress(stderr, pl.quiet);
    return cli::run_plan_command(pl, progress, std::cout, std::cerr);
  }
  if (unfold->parsed()) {
    app::StreamProgress progress(stderr, u.quiet);
    return cli::run_unfold_command(u, app::native_unfolder(), progress, std::cout, std::cerr);
  }
  if (verify->parsed()) return cli::run_verify_command(v, std::cout, std::cerr);
  if (chart->parsed()) return cli::run_chart_command(ch, std::cout, std::cerr);
  if (calibrate->parsed()) return cli::run_calibrate_command(cal, std::cout, std::cerr);
  if (photocheck->parsed()) return cli::run_photocheck_command(pc, std::cout, std::cerr);
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  ae::cli::prepare_heap_for_page_images();
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "edutainer: unexpected error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "edutainer: unexpected error\n");
  }
  return ae::kExitFailure;
}
