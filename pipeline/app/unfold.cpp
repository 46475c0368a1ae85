// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/unfold.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/clock/clock.h"
#include "pipeline/mesh/load_meshes.h"
#include "pipeline/papercraft/net_check.h"
#include "pipeline/papercraft/net_obj.h"
#include "pipeline/papercraft/net_pdf.h"
#include "pipeline/papercraft/net_svg.h"
#include "pipeline/papercraft/pack.h"
#include "pipeline/print/output_set.h"
#include "pipeline/print/page.h"

namespace ae::app {
namespace {

constexpr double kMinPrintableMm = 10;

Result<mesh::TriMesh> load_scaled(const UnfoldRun& run) {
  auto meshes = mesh::load_meshes({run.mesh});
  if (!meshes) return meshes.error();
  mesh::TriMesh m = std::move(meshes->front());
  if (!(run.scale > 0) || !std::isfinite(run.scale))
    return fail(ErrorKind::invalid_input, fmt::format("the scale {} is not a positive finite number", run.scale));
  for (mesh::Vec3f& p : m.positions)
    for (float& c : p) {
      const double v = c * run.scale;
      if (!std::isfinite(v) || std::abs(v) > 1e7)
        return fail(ErrorKind::invalid_input, fmt::format("scaled by {:g}, \"{}\" reaches {:g} mm: too large to print",
                                                          run.scale, run.mesh.string(), v));
      c = static_cast<float>(v);
    }
  return m;
}

Status write_outputs(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  auto set = print::OutputSet::open(dir);
  if (!set) return set.error().context("failed to open the output folder " + dir.string());
  for (const auto& [name, bytes] : files)
    AE_TRY(print::write_staged_file(set->stage(name), bytes), "failed to write " + name);
  AE_TRY(set->commit(), "failed to publish the outputs in " + dir.string());
  return ok();
}

}  // namespace

Result<papercraft::Sheet> sheet_for(const std::string& page, double margin_mm) {
  const auto size = print::parse_paper_size(page);
  if (!size) return fail(ErrorKind::invalid_input, fmt::format("unknown page \"{}\" (A4, A3, Letter)", page));
  print::PageSpec spec;
  spec.size = *size;
  spec.margin_mm = 0;
  spec.legend_height_mm = 0;
  auto layout = print::layout_page(spec);
  if (!layout) return layout.error();
  papercraft::Sheet sheet{layout->width_mm, layout->height_mm, margin_mm, page};
  sheet.name = *size == print::PaperSize::letter ? "Letter" : (*size == print::PaperSize::a3 ? "A3" : "A4");
  if (!std::isfinite(margin_mm) || margin_mm < 0 ||
      std::min(sheet.width_mm, sheet.height_mm) - 2 * margin_mm < kMinPrintableMm)
    return fail(ErrorKind::invalid_input,
                fmt::format("a margin of {} mm leaves {} ({:g} x {:g} mm) less than {:g} mm to print on", margin_mm,
                            sheet.name, sheet.width_mm, sheet.height_mm, kMinPrintableMm));
  return sheet;
}

double max_edge_length_error(const mesh::TriMesh& paper, const papercraft::Net& net) {
  double worst = 0;
  for (std::size_t f = 0; f < paper.triangles.size() && f < net.corners.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const mesh::Vec3f& a = paper.positions[paper.triangles[f][k]];
      const mesh::Vec3f& b = paper.positions[paper.triangles[f][(k + 1) % 3]];
      const double d3 = std::sqrt(std::pow(double(a[0]) - b[0], 2) + std::pow(double(a[1]) - b[1], 2) +
                                  std::pow(double(a[2]) - b[2], 2));
      const papercraft::Vec2d p = net.corners[f][k], q = net.corners[f][(k + 1) % 3];
      const double d2 = std::hypot(p[0] - q[0], p[1] - q[1]);
      if (d3 > 0) worst = std::max(worst, std::abs(d2 - d3) / d3);
    }
  return worst;
}

Result<UnfoldResult> run_unfold(const UnfoldRun& run, const Unfolder& unfolder, Progress& progress) {
  const SteadyClock clock;
  const auto started = clock.now();
  if (!(run.tab_mm > 0) || !std::isfinite(run.tab_mm))
    return fail(ErrorKind::invalid_input,
                fmt::format("the tab height {} mm is not a positive finite number", run.tab_mm));

  progress.begin("reading " + run.mesh.filename().string());
  auto paper = load_scaled(run);
  progress.end();
  if (!paper) return paper.error();
  if (Status checked = unfolder.check(*paper); !checked.ok())
    return fail(ErrorKind::invalid_input,
                checked.error().context("\"" + run.mesh.string() + "\" cannot be unfolded").message());

  progress.begin(fmt::format("unfolding {} faces", paper->triangles.size()));
  auto net = unfolder.unfold(*paper, run);
  progress.end();
  if (!net) return net.error().context("failed to unfold \"" + run.mesh.string() + "\"");
  if (net->face_vertices.empty()) net->face_vertices = paper->triangles;
  net->sheet = run.sheet;
  AE_TRY(papercraft::pack_pieces(*net), "failed to pack the pieces onto " + run.sheet.name + " pages");

  progress.begin(fmt::format("writing {} page(s)", net->pages));
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("paper.obj", papercraft::paper_obj_text(*paper));
  files.emplace_back("net.obj", papercraft::net_obj_text(*net));
  for (int page = 1; page <= net->pages; ++page) {
    auto svg = papercraft::net_svg_text(*net, page, nullptr);
    if (!svg) return svg.error().context(fmt::format("failed to make net-{}.svg", page));
    files.emplace_back(fmt::format("net-{}.svg", page), std::move(svg).value());
  }
  auto pdf = papercraft::net_pdf_bytes(*net, nullptr);
  if (!pdf) return pdf.error().context("failed to make net.pdf");
  files.emplace_back("net.pdf", std::move(pdf).value());

  UnfoldResult result;
  result.out_dir = run.out;
  result.report = papercraft::net_counts(*net);
  result.report.mesh = run.mesh.filename().string();
  result.report.tab_mm = run.tab_mm;
  result.report.scale = run.scale;
  result.report.max_edge_length_error = max_edge_length_error(*paper, *net);
  // The independent checker's figures (verify measures them again from the files).
  const papercraft::NetCheck check = papercraft::check_net(*paper, *net);
  result.report.tab_collisions = check.tab_collisions;
  result.report.overlap_area_mm2 = check.overlap_area_mm2;
  result.report.seconds = std::chrono::duration<double>(clock.now() - started).count();
  files.emplace_back("report.json", papercraft::net_report_json(result.report).dump(2) + "\n");
  for (const auto& f : files) result.files.push_back(f.first);
  const Status written = write_outputs(run.out, files);
  progress.end();
  if (!written.ok()) return written.error();
  return result;
}

}  // namespace ae::app
