// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/app/print_outputs.h"

#include <fmt/format.h>

#include "pipeline/print/write_cmyk_pdf.h"
#include "pipeline/print/write_png.h"
#include "pipeline/render/composite.h"
#include "optics/ink_model.h"
#include "optics/light.h"

namespace ae::app {

namespace fs = std::filesystem;

const std::vector<PreviewOutput>& preview_outputs() {
  static const std::vector<PreviewOutput> previews = {
      {"preview-red.png", "red-led"}, {"preview-green.png", "green-led"}, {"preview-blue.png", "blue-led"}};
  return previews;
}

std::string mask_file(const std::string& layer) { return fmt::format("mask-{}.png", layer); }

namespace {

// The encoders' bytes go to the staged file unsynced: OutputSet::commit() flushes the whole set at
// once (one fsync per file here, each waiting for its own journal commit, cost more than a second core's time).
Status write_staged(const fs::path& file, Result<std::string> bytes) {
  if (!bytes.ok()) return bytes.error().context("failed to write " + file.string());
  return print::write_staged_file(file, *bytes);
}

}  // namespace

std::vector<print::OutputWriter<PrintedPage>> print_writers(const PrintedPage& page) {
  std::vector<print::OutputWriter<PrintedPage>> writers;
  writers.push_back({"print.pdf", [](const PrintedPage& p, const fs::path& file) {
                       return write_staged(file, print::render_cmyk_pdf(p.cmy, p.layout, p.spec, p.legend));
                     }});
  // PNGs are made row by row from the page's ink amounts: no page-sized RGB copies.
  writers.push_back({"print.png", [](const PrintedPage& p, const fs::path& file) {
                       return write_staged(
                           file,
                           print::encode_png_rows(p.cmy.cols, p.cmy.rows, 3, p.spec.dpi, [&](int y, std::uint8_t* row) {
                             render::cmy_row_to_rgb8(p.cmy.ptr<cv::Vec3f>(y), p.cmy.cols, row);
                           }));
                     }});
  for (const PreviewOutput& preview : preview_outputs()) {
    writers.push_back({preview.file, [light_name = preview.light](const PrintedPage& p, const fs::path& file) -> Status {
                         auto light = optics::light_by_name(light_name);
                         if (!light) return light.error();
                         const optics::PreviewPainter painter(*light, optics::InkModelKind::measured);  // cmy was checked by prepare_print
                         return write_staged(file, print::encode_png_rows(p.cmy.cols, p.cmy.rows, 3, p.spec.dpi,
                                                                          [&](int y, std::uint8_t* row) {
                                                                            painter.paint_row(p.cmy.ptr<cv::Vec3f>(y),
                                                                                              p.cmy.cols, row);
                                                                          }));
                       }});
  }
  for (std::size_t i = 0; i < page.masks.size(); ++i) {
    writers.push_back({mask_file(page.masks[i].layer), [i](const PrintedPage& p, const fs::path& file) {
                         return write_staged(file, print::encode_png_gray(p.masks[i].mask));
                       }});
  }
  return writers;
}

}  // namespace ae::app
