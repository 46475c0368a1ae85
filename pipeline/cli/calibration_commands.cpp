// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/cli/calibration_commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <ostream>

#include "common/exit_codes.h"
#include "pipeline/app/verification.h"
#include "pipeline/calibration/calibrate.h"
#include "pipeline/calibration/chart.h"
#include "pipeline/calibration/ink_file.h"
#include "pipeline/calibration/photo.h"
#include "pipeline/calibration/photocheck.h"
#include "pipeline/print/output_set.h"
#include "pipeline/print/write_cmyk_pdf.h"
#include "pipeline/print/write_png.h"
#include "pipeline/render/composite.h"

namespace ae::cli {
namespace {

namespace fs = std::filesystem;

int report_error(std::ostream& err, const char* command, const Error& e) {
  err << "edutainer " << command << ": " << e.message() << "\n";
  return exit_code_for(e);
}

Status write_chart(const calibration::Chart& chart, const cv::Mat& cmy, const fs::path& dir) {
  auto outputs = print::OutputSet::open(dir);
  if (!outputs) return outputs.error();
  print::Legend legend;
  legend.title = "Anatomical Edutainer calibration chart";
  legend.notes = {
      "Print at 100 % with colour management off (no ICC, no black); photograph it under each light, whole "
      "and flat, then run: edutainer calibrate PHOTOS... --out inks.toml"};
  AE_TRY(print::write_cmyk_pdf(outputs->stage("chart.pdf"), cmy, chart.layout, chart.spec, legend),
         "failed to write chart.pdf");
  AE_TRY(print::write_png_rows(
             outputs->stage("chart.png"), cmy.cols, cmy.rows, 3, chart.spec.dpi,
             [&](int y, std::uint8_t* row) { render::cmy_row_to_rgb8(cmy.ptr<cv::Vec3f>(y), cmy.cols, row); }),
         "failed to write chart.png");
  AE_TRY(print::write_file_atomically(outputs->stage("chart.json"), calibration::chart_to_json(chart).dump(2) + "\n"),
         "failed to write chart.json");
  return outputs->commit().context("failed to publish the chart in " + dir.string());
}

}  // namespace

int run_chart_command(const ChartFlags& flags, std::ostream& out, std::ostream& err) {
  const auto size = print::parse_paper_size(flags.page);
  if (!size) {
    err << fmt::format("edutainer chart: --page \"{}\": not one of A4 | A3 | Letter\n", flags.page);
    return kExitUsage;
  }
  auto chart = calibration::make_chart(*size, flags.dpi);
  if (!chart) return report_error(err, "chart", chart.error());
  auto cmy = calibration::render_chart(*chart);
  if (!cmy) return report_error(err, "chart", cmy.error());
  if (Status s = write_chart(*chart, *cmy, flags.out); !s) return report_error(err, "chart", s.error());
  out << fmt::format("wrote chart.pdf, chart.png and chart.json ({}, {} patches, markers {} to {}) to {}\n",
                     print::paper_size_name(*size), chart->patches.size(), chart->markers.front().id,
                     chart->markers.back().id, fs::absolute(flags.out).string());
  return kExitOk;
}

int run_calibrate_command(const CalibrateFlags& flags, std::ostream& out, std::ostream& err) {
  std::vector<calibration::PhotoInput> inputs;
  for (const std::string& p : flags.photos) inputs.push_back({p, ""});
  for (const std::string& given : flags.lights) {
    const auto eq = given.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == given.size()) {
      err << fmt::format("edutainer calibrate: --light \"{}\": expected NAME=PHOTO (e.g. red=red.jpg)\n", given);
      return kExitUsage;
    }
    inputs.push_back({given.substr(eq + 1), given.substr(0, eq)});
  }
  if (inputs.empty()) {
    err << "edutainer calibrate: give at least one photo of the chart\n";
    return kExitUsage;
  }
  auto result = calibration::calibrate(inputs);
  if (!result) return report_error(err, "calibrate", result.error());
  const fs::path file = flags.out;
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    err << fmt::format("edutainer calibrate: failed to write {}: the folder {} does not exist\n", file.string(),
                       dir.string());
    return kExitUsage;
  }
  if (fs::is_directory(file, ec)) {
    err << fmt::format("edutainer calibrate: failed to write {}: it is a folder\n", file.string());
    return kExitUsage;
  }
  if (Status s =
          print::write_file_atomically(file, calibration::format_calibration(result->lights, file.stem().string()));
      !s)
    return report_error(err, "calibrate", s.error().context("failed to write " + file.string()));
  for (const calibration::ChartPhoto& p : result->photos)
    out << fmt::format("{}: {} chart under {} light ({})\n", p.what, p.paper, p.reveals, p.decided_by);
  for (const calibration::FittedLight& l : result->lights) {
    out << fmt::format("{:<6} primaries", l.reveals);
    for (const double v : l.primaries) out << fmt::format(" {:.3f}", v);
    out << fmt::format("  Yule-Nielsen n {:.2f}  rms {:.4f}\n", l.yule_nielsen_n, l.rms);
  }
  for (const std::string primary : {"red", "green", "blue"})
    if (std::none_of(result->lights.begin(), result->lights.end(), [&](const auto& l) { return l.reveals == primary; }))
      out << fmt::format("note: no photo under {} light; the file has no {} light\n", primary, primary);
  out << "wrote " << file.string() << "\n";
  return kExitOk;
}

int run_photocheck_command(const PhotocheckFlags& flags, std::ostream& out, std::ostream& err) {
  optics::Thresholds thresholds = app::default_thresholds();
  thresholds.min_iou = flags.min_iou.value_or(thresholds.min_iou);
  thresholds.max_leak = flags.max_leak.value_or(thresholds.max_leak);
  auto rgb = calibration::read_photo(flags.photo);
  if (!rgb) return report_error(err, "photocheck", rgb.error());
  auto check = calibration::photocheck(flags.print_dir, *rgb, "\"" + flags.photo + "\"", flags.light, thresholds);
  if (!check) return report_error(err, "photocheck", check.error());
  out << fmt::format("photo check under {} light (background {:.3f} of paper):\n", check->light, check->background);
  for (const auto& f : check->layers)
    out << fmt::format("  {:<12} IoU {:.3f}  Dice {:.3f}  ink {:.3f}  threshold {:.3f}  {}\n", f.layer, f.iou, f.dice,
                       f.ink_level, f.threshold, f.revealed ? "ok" : "FAIL");
  for (const auto& [layer, leak] : check->leak_by_layer) out << fmt::format("  leak of {:<12} {:.3f}\n", layer, leak);
  for (const std::string& failure : check->failures) out << "  failed: " << failure << "\n";
  if (!check->pass) {
    err << fmt::format("edutainer photocheck: the photo does not pass: {} problem(s)\n", check->failures.size());
    return kExitCheckFailed;
  }
  out << "the photo passes: every layer meant for this light shows, no other layer leaks beyond the budget\n";
  return kExitOk;
}

}  // namespace ae::cli
