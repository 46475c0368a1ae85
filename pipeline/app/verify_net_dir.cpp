// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/verify_net_dir.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <optional>

#include "common/files/read_file.h"
#include "pipeline/papercraft/read_net_obj.h"

namespace ae::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::uintmax_t kMaxReportBytes = 64U << 20;
constexpr std::uintmax_t kMaxPdfBytes = std::uintmax_t{1} << 30;
constexpr double kMmPerPt = 25.4 / 72;
// A PDF page size is written in points with a few decimals; the SVG's in mm.
constexpr double kPageSizeSlackMm = 0.5;
// net.obj rounds coordinates; a report may state the unrounded error a little below the files'.
constexpr double kEdgeErrorSlack = 1e-4;

bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\0'; }

// A claim of report.json: the key at the top or inside one of its top-level objects.
const json* claim(const json& report, std::initializer_list<const char*> keys) {
  for (const char* key : keys)
    if (report.contains(key)) return &report[key];
  for (const auto& [name, value] : report.items())
    if (value.is_object())
      for (const char* key : keys)
        if (value.contains(key)) return &value[key];
  return nullptr;
}

std::optional<double> number_claim(const json& report, std::initializer_list<const char*> keys) {
  const json* v = claim(report, keys);
  if (v == nullptr || !v->is_number()) return std::nullopt;
  return v->get<double>();
}

// One integer claim against what was measured.
void compare_count(const json& report, std::initializer_list<const char*> keys, int measured, const std::string& what,
                   std::vector<std::string>& failures) {
  const json* v = claim(report, keys);
  if (v == nullptr) {
    failures.push_back(fmt::format("report.json does not say how many {} (\"{}\")", what, *keys.begin()));
    return;
  }
  if (!v->is_number_integer()) {
    failures.push_back(fmt::format("report.json's \"{}\" is {}, not a whole number", *keys.begin(), v->dump()));
    return;
  }
  if (v->get<long long>() != measured)
    failures.push_back(
        fmt::format("report.json says {} {} but the files have {}", v->get<long long>(), what, measured));
}

void compare_report(const json& report, const papercraft::NetCheck& c, std::vector<std::string>& failures) {
  compare_count(report, {"faces"}, c.faces, "faces", failures);
  compare_count(report, {"pieces"}, c.pieces, "pieces", failures);
  compare_count(report, {"pages"}, c.pages, "pages", failures);
  compare_count(report, {"cut_edges"}, c.cut_edges, "cut edges", failures);
  compare_count(report, {"tabs"}, c.tabs, "tabs", failures);
  compare_count(report, {"tab_collisions"}, c.tab_collisions, "tab collisions", failures);
  const auto overlap = number_claim(report, {"overlap_area_mm2", "overlap_mm2", "overlap_area"});
  if (!overlap)
    failures.push_back("report.json does not give the overlap area (\"overlap_area_mm2\")");
  else if (std::abs(*overlap - c.overlap_area_mm2) > c.overlap_tolerance_mm2 + 1e-6 * c.overlap_area_mm2)
    failures.push_back(
        fmt::format("report.json says the faces and tabs overlap by {:.6g} mm² but the files overlap by "
                    "{:.6g} mm²",
                    *overlap, c.overlap_area_mm2));
  const auto edge = number_claim(report, {"max_edge_length_error", "largest_edge_length_error", "edge_length_error"});
  if (!edge)
    failures.push_back("report.json does not give the largest edge-length error (\"max_edge_length_error\")");
  else if (!std::isfinite(*edge) || *edge < 0 || *edge + kEdgeErrorSlack < c.max_edge_length_error)
    failures.push_back(fmt::format("report.json says the largest edge-length error is {:.3g} but the files have {:.3g}",
                                   *edge, c.max_edge_length_error));
}

}  // namespace

Result<PdfPages> parse_pdf_pages(std::string_view pdf) {
  if (pdf.substr(0, 5) != "%PDF-") return fail(ErrorKind::invalid_input, "not a PDF file (no %PDF- header)");
  PdfPages pages;
  for (std::size_t at = pdf.find("/Type"); at != pdf.npos; at = pdf.find("/Type", at + 1)) {
    std::size_t i = at + 5;
    while (i < pdf.size() && is_space(pdf[i])) ++i;
    if (pdf.substr(i, 5) != "/Page") continue;
    const char next = i + 5 < pdf.size() ? pdf[i + 5] : ' ';
    if (is_space(next) || next == '/' || next == '>') ++pages.count;  // not /Pages
  }
  for (std::size_t at = pdf.find("/MediaBox"); at != pdf.npos; at = pdf.find("/MediaBox", at + 1)) {
    std::size_t i = at + 9;
    while (i < pdf.size() && is_space(pdf[i])) ++i;
    if (i >= pdf.size() || pdf[i] != '[') return fail(ErrorKind::invalid_input, "a /MediaBox that is not an array");
    const std::size_t end = pdf.find(']', i);
    if (end == pdf.npos) return fail(ErrorKind::invalid_input, "a /MediaBox without its closing ]");
    std::array<double, 4> box{};
    std::size_t p = i + 1;
    for (double& v : box) {
      while (p < end && is_space(pdf[p])) ++p;
      auto [q, ec] = std::from_chars(pdf.data() + p, pdf.data() + end, v);
      if (ec != std::errc() || !std::isfinite(v))
        return fail(ErrorKind::invalid_input, "a /MediaBox of other than 4 numbers");
      p = static_cast<std::size_t>(q - pdf.data());
    }
    pages.sizes_pt.push_back({box[2] - box[0], box[3] - box[1]});
  }
  if (pages.count == 0) return fail(ErrorKind::invalid_input, "no page (no /Type /Page)");
  if (pages.sizes_pt.empty()) return fail(ErrorKind::invalid_input, "no /MediaBox");
  return pages;
}

Result<NetVerifyOutcome> verify_net_dir(const fs::path& dir) {
  const fs::path report_file = dir / "report.json";
  auto text = files::read_file(report_file, kMaxReportBytes);
  if (!text) return text.error().context("not a net folder");
  const json report = json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (report.is_discarded() || !report.is_object())
    return fail(ErrorKind::invalid_input,
                fmt::format("failed to read \"{}\": not a JSON object", report_file.string()));

  NetVerifyOutcome out;
  std::vector<std::string> failures;
  // The margin is the one figure of the page the files themselves do not show.
  double margin_mm = 0;
  if (const auto m = number_claim(report, {"margin_mm", "margin"}); m && std::isfinite(*m) && *m >= 0)
    margin_mm = *m;
  else
    failures.push_back(
        "report.json does not give the page margin (\"margin_mm\"); the pages were checked up to "
        "their edges");

  auto read = papercraft::read_net_files(dir, margin_mm);
  if (!read) return files::content_error(read.error()).context("failed to verify " + dir.string());
  out.check = papercraft::check_net(read->paper, read->net, read->marks);
  failures.insert(failures.begin(), out.check.problems.begin(), out.check.problems.end());
  for (std::string& p : read->problems) failures.push_back(std::move(p));

  // net.pdf: the same pages, the same size.
  const fs::path pdf_file = dir / "net.pdf";
  auto pdf = files::read_file(pdf_file, kMaxPdfBytes);
  if (!pdf) {
    failures.push_back(pdf.error().message());
  } else if (auto pages = parse_pdf_pages(*pdf); !pages) {
    failures.push_back(fmt::format("{}: {}", pdf_file.string(), pages.error().message()));
  } else {
    if (pages->count != read->net.pages)
      failures.push_back(fmt::format("net.pdf has {} pages but net.obj has {}", pages->count, read->net.pages));
    for (const auto& size : pages->sizes_pt) {
      const double w = size[0] * kMmPerPt, h = size[1] * kMmPerPt;
      if (std::abs(w - read->net.sheet.width_mm) > kPageSizeSlackMm ||
          std::abs(h - read->net.sheet.height_mm) > kPageSizeSlackMm) {
        failures.push_back(
            fmt::format("net.pdf has a {:.1f} x {:.1f} mm page ({:.2f} x {:.2f} pt) but the SVG pages "
                        "are {:.1f} x {:.1f} mm",
                        w, h, size[0], size[1], read->net.sheet.width_mm, read->net.sheet.height_mm));
        break;
      }
    }
  }
  compare_report(report, out.check, failures);
  out.failures = std::move(failures);
  out.pass = out.failures.empty();
  const papercraft::NetCheck& c = out.check;
  out.summary = fmt::format(
      "net check (paper.obj, net.obj, {} SVG page(s) of {}, net.pdf, report.json):\n"
      "  {} faces, {} pieces, {} pages, {} cut edges, {} tabs\n"
      "  largest edge-length error {:.3g} % (bar {:.3g} %)\n"
      "  overlap {:.3g} mm² (snapping bound {:.2g} mm²), {} tab collisions, {} outside the margins\n"
      "  {} missing tabs, {} double tabs, {} label mismatches, topology {}\n",
      read->net.pages, read->net.sheet.name, c.faces, c.pieces, c.pages, c.cut_edges, c.tabs,
      c.max_edge_length_error * 100, papercraft::kMaxEdgeLengthError * 100, c.overlap_area_mm2, c.overlap_tolerance_mm2,
      c.tab_collisions, c.outside_page, c.missing_tabs, c.double_tabs, c.label_mismatches,
      c.topology_restored ? "restored by gluing" : "NOT restored by gluing");
  return out;
}

}  // namespace ae::app
