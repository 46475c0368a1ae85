// SPDX-License-Identifier: GPL-2.0-or-later
// The CMYK PDF: page size in points, one 8-bit DeviceCMYK Flate image with K = 0 at the page's
// dpi, crop marks and boxes, the legend's text and inks, determinism, and error reporting.
// Checked by reading the file independently (pdf_inspect.h) and, where installed, with poppler.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <sys/stat.h>

#include <opencv2/core.hpp>

#include "pdf_inspect.h"
#include "pipeline/print/hpdf_doc.h"
#include "pipeline/print/read_cmyk_pdf.h"
#include "pipeline/print/write_cmyk_pdf.h"
#include "tests/support/peers.h"
#include "tests/support/shared_data.h"

namespace ae::print {
namespace {

using test::find_box;
using test::find_tool;
using test::read_bytes;
using test::run;
using test::streams;

constexpr double kPtPerMm = 72.0 / 25.4;

// A page with three patches (pure C, M+Y, a C ramp) so every channel carries data.
cv::Mat test_sheet(const PageLayout& l) {
  cv::Mat cmy(l.height_px, l.width_px, CV_32FC3, cv::Scalar(0, 0, 0));
  const cv::Rect a = l.image_area_px;
  cmy(cv::Rect(a.x, a.y, a.width / 3, a.height / 2)).setTo(cv::Scalar(1, 0, 0));
  cmy(cv::Rect(a.x + a.width / 3, a.y, a.width / 3, a.height / 2)).setTo(cv::Scalar(0, 1, 1));
  for (int x = 0; x < a.width; ++x) {
    cmy(cv::Rect(a.x + x, a.y + a.height / 2, 1, a.height / 2)).setTo(cv::Scalar(double(x) / a.width, 0, 0.25));
  }
  return cmy;
}

Legend test_legend() {
  Legend legend;
  legend.title = "Pelvis: bones, vessels, organs";
  legend.entries = {{"red light / red filter", "bones", {1, 0, 0}},
                    {"green light / green filter", "arteries", {0, 1, 0}},
                    {"blue light / blue filter", "organs", {0, 0, 1}}};
  legend.mm_per_pixel_of_model = 2.0;
  legend.attribution = "Data: SPL abdominal atlas, CC BY 3.0";
  legend.notes = {"vessels crossing bones print magenta + cyan and look dark under red light"};
  return legend;
}

struct Rendered {
  PageSpec spec;
  PageLayout layout;
  cv::Mat cmy;
  std::string pdf;
};

Rendered render(PageSpec spec, const Legend& legend = test_legend()) {
  Rendered r;
  r.spec = spec;
  auto layout = layout_page(spec);
  EXPECT_TRUE(layout.ok());
  r.layout = *layout;
  r.cmy = test_sheet(r.layout);
  auto pdf = render_cmyk_pdf(r.cmy, r.layout, spec, legend);
  EXPECT_TRUE(pdf.ok()) << (pdf.ok() ? "" : pdf.error().message());
  if (pdf.ok()) r.pdf = *pdf;
  return r;
}

const test::PdfStream* image_stream(const std::vector<test::PdfStream>& all) {
  for (const auto& s : all) {
    if (s.dict.find("/Subtype /Image") != std::string::npos) return &s;
  }
  return nullptr;
}

std::string page_content(const std::vector<test::PdfStream>& all) {
  std::string text;
  for (const auto& s : all) {
    if (s.dict.find("/Subtype /Image") == std::string::npos) text += s.data;
  }
  return text;
}

void expect_box(const std::string& pdf, const std::string& key, std::array<double, 4> expected) {
  auto box = find_box(pdf, key);
  ASSERT_TRUE(box) << key << " missing";
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR((*box)[i], expected[i], 0.01) << key << "[" << i << "]";
}

TEST(PrintPdf, PageIsThePaperInPoints) {
  const Rendered r = render({.dpi = 72});
  ASSERT_FALSE(r.pdf.empty());
  EXPECT_EQ(r.pdf.rfind("%PDF-", 0), 0U);
  expect_box(r.pdf, "/MediaBox", {0, 0, 210 * kPtPerMm, 297 * kPtPerMm});  // 595.28 x 841.89
  expect_box(r.pdf, "/TrimBox", {0, 0, 210 * kPtPerMm, 297 * kPtPerMm});
  EXPECT_EQ(test::count(r.pdf, "/Type /Page\n"), 1U);
}

TEST(PrintPdf, LetterLandscapeIs792By612Points) {
  const Rendered r = render({.size = PaperSize::letter, .orientation = Orientation::landscape, .dpi = 72});
  expect_box(r.pdf, "/MediaBox", {0, 0, 792, 612});
}

TEST(PrintPdf, OneEightBitDeviceCmykFlateImageOfThePageRaster) {
  const Rendered r = render({.dpi = 100});
  const auto all = streams(r.pdf);
  EXPECT_EQ(test::count(r.pdf, "/Subtype /Image"), 1U);
  const auto* image = image_stream(all);
  ASSERT_NE(image, nullptr);
  EXPECT_NE(image->dict.find("/ColorSpace /DeviceCMYK"), std::string::npos) << image->dict;
  EXPECT_NE(image->dict.find("/BitsPerComponent 8"), std::string::npos);
  EXPECT_NE(image->dict.find("/FlateDecode"), std::string::npos);
  EXPECT_EQ(test::count(image->dict, "/Filter"), 1U) << image->dict;  // written by our hook, not twice
  EXPECT_EQ(test::count(image->dict, "/Width"), 1U) << image->dict;   // the placeholder's size replaced
  EXPECT_NE(image->dict.find("/Width " + std::to_string(r.layout.width_px)), std::string::npos);
  EXPECT_NE(image->dict.find("/Height " + std::to_string(r.layout.height_px)), std::string::npos);
  // Drawn at exactly 100 dpi from the paper's top-left corner: "w 0 0 h x y cm".
  const auto cm = test::first_cm(page_content(all));
  ASSERT_TRUE(cm) << "no image matrix";
  EXPECT_NEAR((*cm)[0], r.layout.width_px * 72.0 / 100, 1e-3);   // 827 px -> 595.44 pt
  EXPECT_NEAR((*cm)[3], r.layout.height_px * 72.0 / 100, 1e-3);  // 1169 px -> 841.68 pt
  EXPECT_NEAR((*cm)[4], 0, 1e-3);
  EXPECT_NEAR((*cm)[5] + (*cm)[3], 297 * kPtPerMm, 1e-3);  // top edge on the paper's top edge
  // Compressed: the flat test sheet shrinks a lot.
  EXPECT_LT(r.pdf.size(), image->data.size() / 10);
}

TEST(PrintPdf, ImageHasKZeroAndTheInksOfTheInput) {
  const Rendered r = render({.dpi = 100});
  const auto all = streams(r.pdf);
  const auto* image = image_stream(all);
  ASSERT_NE(image, nullptr);
  const std::string& px = image->data;
  ASSERT_EQ(px.size(), std::size_t(r.layout.width_px) * std::size_t(r.layout.height_px) * 4);
  std::size_t nonzero_k = 0;
  for (std::size_t i = 3; i < px.size(); i += 4) nonzero_k += px[i] != 0 ? 1 : 0;
  EXPECT_EQ(nonzero_k, 0U) << "K must be 0 in every pixel";
  // Spot checks against the input, byte = round(value * 255).
  auto at = [&](int x, int y, int ch) {
    return static_cast<unsigned char>(px[(std::size_t(y) * std::size_t(r.layout.width_px) + std::size_t(x)) * 4 +
                                         std::size_t(ch)]);
  };
  const cv::Rect a = r.layout.image_area_px;
  EXPECT_EQ(at(a.x + 1, a.y + 1, 0), 255);  // cyan patch
  EXPECT_EQ(at(a.x + 1, a.y + 1, 1), 0);
  EXPECT_EQ(at(a.x + a.width / 3 + 1, a.y + 1, 1), 255);  // magenta + yellow patch
  EXPECT_EQ(at(a.x + a.width / 3 + 1, a.y + 1, 2), 255);
  EXPECT_EQ(at(0, 0, 0), 0);  // margin: bare paper
  const int x = a.x + a.width / 2;
  const auto ramp = r.cmy.at<cv::Vec3f>(a.y + a.height - 2, x);
  EXPECT_EQ(at(x, a.y + a.height - 2, 0), static_cast<int>(std::lround(ramp[0] * 255)));
  EXPECT_EQ(at(x, a.y + a.height - 2, 2), 64);  // 0.25 * 255 = 63.75
}

TEST(PrintPdf, ClampsOutOfRangeAndNaNInk) {
  PageSpec spec{.dpi = 72, .legend_height_mm = 0};
  auto layout = layout_page(spec);
  ASSERT_TRUE(layout.ok());
  cv::Mat cmy(layout->height_px, layout->width_px, CV_32FC3, cv::Scalar(1.7, -0.3, 0));
  cmy.at<cv::Vec3f>(0, 0) = {std::nanf(""), 0.5F, 2.0F};
  auto pdf = render_cmyk_pdf(cmy, *layout, spec, {});
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  const auto all = streams(*pdf);
  const auto* image = image_stream(all);
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(static_cast<unsigned char>(image->data[0]), 0);    // NaN
  EXPECT_EQ(static_cast<unsigned char>(image->data[1]), 128);  // 0.5
  EXPECT_EQ(static_cast<unsigned char>(image->data[2]), 255);  // 2.0
  EXPECT_EQ(static_cast<unsigned char>(image->data[4]), 255);  // 1.7
  EXPECT_EQ(static_cast<unsigned char>(image->data[5]), 0);    // -0.3
}

TEST(PrintPdf, TwoWritesGiveIdenticalBytes) {
  ae::test::TempDir dir;
  const Rendered r = render({.dpi = 72, .crop_marks = true});
  auto layout = layout_page(r.spec);
  ASSERT_TRUE(layout.ok());
  ASSERT_TRUE(write_cmyk_pdf(dir / "a.pdf", r.cmy, *layout, r.spec, test_legend()).ok());
  ASSERT_TRUE(write_cmyk_pdf(dir / "b.pdf", r.cmy, *layout, r.spec, test_legend()).ok());
  const std::string a = read_bytes(dir / "a.pdf");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, read_bytes(dir / "b.pdf"));
  EXPECT_EQ(a, r.pdf);
  // Nothing that varies per run: no dates, no /ID, the fixed producer.
  EXPECT_EQ(a.find("/CreationDate"), std::string::npos);
  EXPECT_EQ(a.find("/ModDate"), std::string::npos);
  EXPECT_EQ(a.find("/ID"), std::string::npos);
  EXPECT_NE(a.find("/Producer (Anatomical Edutainer)"), std::string::npos);
}

TEST(PrintPdf, CropMarksEnlargeTheMediaBoxAndSetTheTrimBox) {
  const Rendered r = render({.dpi = 72, .crop_marks = true});
  const double bleed = kCropMarkBleedMm * kPtPerMm;  // 28.35 pt
  expect_box(r.pdf, "/MediaBox", {0, 0, 210 * kPtPerMm + 2 * bleed, 297 * kPtPerMm + 2 * bleed});
  expect_box(r.pdf, "/TrimBox", {bleed, bleed, bleed + 210 * kPtPerMm, bleed + 297 * kPtPerMm});
  expect_box(r.pdf, "/BleedBox", {bleed, bleed, bleed + 210 * kPtPerMm, bleed + 297 * kPtPerMm});
  // Eight hairlines in K: the content has 16 more line segments' points than without marks.
  const std::string with = page_content(streams(r.pdf));
  const std::string without = page_content(streams(render({.dpi = 72}).pdf));
  EXPECT_EQ(test::count(with, " l\n") - test::count(without, " l\n"), 8U);
}

TEST(PrintPdf, LegendSwatchesArePureProcessInkAndTextIsBlack) {
  const Rendered r = render({.dpi = 72});
  const std::string content = page_content(streams(r.pdf));
  EXPECT_NE(content.find("1 0 0 0 k"), std::string::npos) << "cyan swatch";
  EXPECT_NE(content.find("0 1 0 0 k"), std::string::npos) << "magenta swatch";
  EXPECT_NE(content.find("0 0 1 0 k"), std::string::npos) << "yellow swatch";
  EXPECT_NE(content.find("0 0 0 1 k"), std::string::npos) << "black text";
  const std::string text = test::shown_text(content);
  EXPECT_NE(text.find("Pelvis: bones, vessels, organs\n"), std::string::npos) << text;
  EXPECT_NE(text.find("red light / red filter: bones (cyan)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("green light / green filter: arteries (magenta)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("100 mm on the model, scale 1:2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\x95 vessels crossing bones"), std::string::npos) << text;  // WinAnsi bullet
  EXPECT_NE(text.find("Data: SPL abdominal atlas, CC BY 3.0\n"), std::string::npos) << text;
  EXPECT_EQ(content.find(" rg"), std::string::npos) << "no RGB fills";
  EXPECT_EQ(content.find(" RG"), std::string::npos) << "no RGB strokes";
  EXPECT_EQ(content.find(" g\n"), std::string::npos) << "no grey fills";
}

TEST(PrintPdf, PerspectiveLegendHasNoScaleBar) {
  Legend legend = test_legend();
  legend.mm_per_pixel_of_model = 0;
  const Rendered r = render({.dpi = 72}, legend);
  EXPECT_EQ(page_content(streams(r.pdf)).find("on the model"), std::string::npos);
}

TEST(PrintPdf, EmptyLegendDrawsNoText) {
  const Rendered r = render({.dpi = 72}, Legend{});
  EXPECT_EQ(page_content(streams(r.pdf)).find("Tj"), std::string::npos);
}

TEST(PrintPdf, PopplerSeesTheSizeTheImageAndTheText) {
  const auto pdfinfo = find_tool("pdfinfo");
  const auto pdfimages = find_tool("pdfimages");
  AE_REQUIRE_PEER_IF(pdfinfo && pdfimages, "poppler-utils (pdfinfo, pdfimages)");
  ae::test::TempDir dir;
  const PageSpec spec{.dpi = 300, .crop_marks = true};
  auto layout = layout_page(spec);
  ASSERT_TRUE(layout.ok());
  const cv::Mat cmy = test_sheet(*layout);
  const auto file = dir / "sheet.pdf";
  ASSERT_TRUE(write_cmyk_pdf(file, cmy, *layout, spec, test_legend()).ok());

  const std::string info = run(pdfinfo->string() + " -box '" + file.string() + "'");
  EXPECT_NE(info.find("Pages:           1"), std::string::npos) << info;
  EXPECT_NE(info.find("Page size:       651.969 x 898.583 pts"), std::string::npos) << info;  // A4 + 2 x 10 mm
  EXPECT_NE(info.find("TrimBox:            28.35    28.35   623.62   870.24"), std::string::npos) << info;
  EXPECT_NE(info.find("Producer:        Anatomical Edutainer"), std::string::npos) << info;

  // page num type width height color comp bpc enc interp object ID x-ppi y-ppi size ratio
  std::istringstream list(run(pdfimages->string() + " -list '" + file.string() + "'"));
  std::string header, rule, row, extra;
  std::getline(list, header);
  std::getline(list, rule);
  ASSERT_TRUE(std::getline(list, row)) << "no image listed";
  EXPECT_FALSE(std::getline(list, extra) && !extra.empty()) << "more than one image: " << extra;
  std::istringstream fields(row);
  std::string page, num, type, width, height, color, comp, bpc, enc, interp, object, id, xppi, yppi;
  fields >> page >> num >> type >> width >> height >> color >> comp >> bpc >> enc >> interp >> object >> id >> xppi >>
      yppi;
  EXPECT_EQ(type, "image");
  EXPECT_EQ(width, "2480");
  EXPECT_EQ(height, "3508");
  EXPECT_EQ(color, "cmyk");
  EXPECT_EQ(comp, "4");
  EXPECT_EQ(bpc, "8");
  EXPECT_EQ(xppi, "300");
  EXPECT_EQ(yppi, "300");

  if (const auto pdftotext = find_tool("pdftotext")) {
    const std::string text = run(pdftotext->string() + " '" + file.string() + "' -");
    EXPECT_NE(text.find("red light / red filter: bones (cyan)"), std::string::npos) << text;
    EXPECT_NE(text.find("blue light / blue filter: organs (yellow)"), std::string::npos) << text;
    EXPECT_NE(text.find("Data: SPL abdominal atlas, CC BY 3.0"), std::string::npos) << text;
  }
}

TEST(PrintPdf, ScaleBarIsDrawnAtItsPageLength) {
  const Rendered r = render({.dpi = 72});
  // scale 1:2, 100 model mm -> a 50 mm line: "x y m (x + 141.73) y l".
  const std::string content = page_content(streams(r.pdf));
  std::istringstream in(content);
  std::string token;
  std::vector<std::string> tokens;
  while (in >> token) tokens.push_back(token);
  bool found = false;
  for (std::size_t i = 0; i + 5 < tokens.size(); ++i) {
    if (tokens[i + 2] != "m" || tokens[i + 5] != "l") continue;
    const double dx = std::stod(tokens[i + 3]) - std::stod(tokens[i]);
    const double dy = std::stod(tokens[i + 4]) - std::stod(tokens[i + 1]);
    if (std::fabs(dy) < 1e-3 && std::fabs(dx - 50 * kPtPerMm) < 0.01) found = true;
  }
  EXPECT_TRUE(found) << "no 50 mm horizontal line";
}

TEST(PrintPdf, RejectsAWrongImage) {
  const PageSpec spec{.dpi = 72};
  auto layout = layout_page(spec);
  ASSERT_TRUE(layout.ok());
  cv::Mat small(10, 10, CV_32FC3, cv::Scalar(0, 0, 0));
  auto a = render_cmyk_pdf(small, *layout, spec, {});
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().message(), "failed to render pdf: the image is 10 x 10 px, the page is 595 x 842 px");
  cv::Mat bytes(layout->height_px, layout->width_px, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_FALSE(render_cmyk_pdf(bytes, *layout, spec, {}).ok());
  // A layout for another dpi.
  cv::Mat right(layout->height_px, layout->width_px, CV_32FC3, cv::Scalar(0, 0, 0));
  auto c = render_cmyk_pdf(right, *layout, PageSpec{.dpi = 300}, {});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message().find("does not come from this page spec"), std::string::npos);
}

TEST(PrintPdf, ReportsALegendThatDoesNotFit) {
  PageSpec spec{.dpi = 72, .legend_height_mm = 6};
  auto layout = layout_page(spec);
  ASSERT_TRUE(layout.ok());
  const cv::Mat cmy(layout->height_px, layout->width_px, CV_32FC3, cv::Scalar(0, 0, 0));
  Legend legend = test_legend();
  for (int i = 0; i < 40; ++i) legend.entries.push_back({"red light", "structure " + std::to_string(i), {1, 0, 0}});
  auto r = render_cmyk_pdf(cmy, *layout, spec, legend);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message().rfind("failed to render pdf: failed to draw the legend: ", 0), 0U)
      << r.error().message();

  PageSpec none{.dpi = 72, .legend_height_mm = 0};
  auto no_strip = layout_page(none);
  ASSERT_TRUE(no_strip.ok());
  auto n = render_cmyk_pdf(cmy, *no_strip, none, test_legend());
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.error().message().find("no legend strip"), std::string::npos);
}

TEST(PrintPdf, FailedWriteLeavesNoFile) {
  ae::test::TempDir dir;
  const PageSpec spec{.dpi = 72};
  auto layout = layout_page(spec);
  ASSERT_TRUE(layout.ok());
  const cv::Mat cmy(layout->height_px, layout->width_px, CV_32FC3, cv::Scalar(0, 0, 0));
  auto missing = write_cmyk_pdf(dir / "no" / "such" / "dir.pdf", cmy, *layout, spec, {});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("dir.pdf"), std::string::npos) << missing.error().message();
  // A rendering error does not touch an existing file.
  const auto file = dir / "sheet.pdf";
  ASSERT_TRUE(write_cmyk_pdf(file, cmy, *layout, spec, {}).ok());
  const std::string before = read_bytes(file);
  cv::Mat wrong(5, 5, CV_32FC3);
  EXPECT_FALSE(write_cmyk_pdf(file, wrong, *layout, spec, {}).ok());
  EXPECT_EQ(read_bytes(file), before);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
}

TEST(PrintPdf, LibharuErrorsBecomeAStatusWithContext) {
  HpdfDoc doc;
  ASSERT_TRUE(doc.check("create the document").ok());
  HPDF_Page page = HPDF_AddPage(doc.get());
  ASSERT_TRUE(doc.check("add a page").ok());
  EXPECT_NE(HPDF_Page_SetWidth(page, 20000), HPDF_OK);  // above libharu's 14400 pt page limit
  auto st = doc.check("set the page width");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message().rfind("failed to set the page width: invalid page size (libharu 0x1054", 0), 0U)
      << st.error().message();
  // The first error is kept; later ones do not overwrite it.
  HPDF_Page_SetFontAndSize(page, nullptr, -1);
  EXPECT_NE(doc.check("x").error().message().find("invalid page size"), std::string::npos);
}

TEST(PrintPdfReadBack, TheImageReadBackIsTheOneWritten) {
  const Rendered r = render({.dpi = 72});
  auto image = parse_cmyk_pdf_image(r.pdf);
  ASSERT_TRUE(image.ok()) << image.error().message();
  ASSERT_EQ(image->type(), CV_8UC4);
  ASSERT_EQ(image->cols, r.layout.width_px);
  ASSERT_EQ(image->rows, r.layout.height_px);
  const auto all = streams(r.pdf);
  const auto* stream = image_stream(all);
  ASSERT_NE(stream, nullptr);
  const std::string read(reinterpret_cast<const char*>(image->data), image->total() * 4);
  ASSERT_EQ(read.size(), stream->data.size());
  std::size_t first_difference = read.size();
  for (std::size_t i = 0; i < read.size() && first_difference == read.size(); ++i)
    if (read[i] != stream->data[i]) first_difference = i;
  EXPECT_EQ(first_difference, read.size()) << "the bytes read back differ from the stream";
}

TEST(PrintPdfReadBack, HostileFilesAreClearErrorsNeverCrashes) {
  const Rendered r = render({.dpi = 72});
  const auto message = [](std::string_view pdf) {
    auto image = parse_cmyk_pdf_image(pdf);
    return image.ok() ? std::string("ok") : image.error().message();
  };
  const auto has = [&](std::string_view pdf, const std::string& part) {
    const std::string m = message(pdf);
    EXPECT_NE(m.find(part), std::string::npos) << m;
    EXPECT_EQ(parse_cmyk_pdf_image(pdf).ok() ? ErrorKind::failed : parse_cmyk_pdf_image(pdf).error().kind(),
              ErrorKind::invalid_input);
  };
  has("", "not a pdf file");
  has("garbage that is not a pdf", "not a pdf file");
  has("%PDF-1.3\n", "the pdf has no image");
  const std::size_t at = r.pdf.find("/Subtype /Image");
  ASSERT_NE(at, std::string::npos);
  // Truncated anywhere inside the stream.
  const std::size_t body = r.pdf.find("stream", at) + 7;
  for (const std::size_t cut : {body, body + 10, body + (r.pdf.size() - body) / 3}) has(r.pdf.substr(0, cut), "failed to read");
  // Sizes that do not match the stream, or are out of bounds.
  std::string wide = r.pdf;
  const std::size_t w = wide.find("/Width", at);
  ASSERT_NE(w, std::string::npos);
  wide.replace(w, 6, "/Width 99999999 /W");
  has(wide, "outside 1..");
  std::string huge = r.pdf;
  huge.replace(huge.find("/Width", at), 6, "/Width 32768 /Height 32768 /W");
  huge.replace(huge.find("/Height", huge.find("/W ", at)), 7, "/Hx");  // the image's own /Height no longer counts
  has(huge.substr(0, huge.find("stream", at) + 4096), "more than its");
  std::string smaller = r.pdf;
  smaller.replace(smaller.find("/Height", at), 7, "/Height 3 /H");
  has(smaller, "holds more than");
  std::string gray = r.pdf;
  gray.replace(gray.find("/DeviceCMYK", at), 11, "/DeviceGray");
  has(gray, "not /DeviceCMYK");
  std::string two = r.pdf + "/Subtype /Image";
  has(two, "more than one image");
  // Corrupt compressed bytes.
  std::string corrupt = r.pdf;
  for (std::size_t i = body + 2; i < body + 64; ++i) corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5a);
  has(corrupt, "failed to read");
}

TEST(PrintPdfReadBack, FilesThatAreNotRegularAreRefusedWithoutWaiting) {
  ae::test::TempDir dir;
  EXPECT_EQ(read_cmyk_pdf_image(dir / "missing.pdf").error().kind(), ErrorKind::not_found);
  const auto folder = read_cmyk_pdf_image(dir.path());
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message().find("not a regular file"), std::string::npos) << folder.error().message();
  const auto fifo = dir / "fifo.pdf";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(read_cmyk_pdf_image(fifo).ok());  // would block forever if it were opened
  std::filesystem::create_symlink(dir / "loop.pdf", dir / "loop.pdf");
  EXPECT_FALSE(read_cmyk_pdf_image(dir / "loop.pdf").ok());
}

TEST(PrintPdfReadBack, RandomDamageNeverCrashesOrReadsOutOfBounds) {
  // A small fuzz loop (the sanitizer build makes it strict): every truncation point class and
  // byte flips anywhere in the file either read an image of the right size or fail cleanly.
  const Rendered r = render({.dpi = 72});
  std::uint32_t seed = 12345;
  const auto next = [&seed] { return seed = seed * 1664525U + 1013904223U; };
  for (int i = 0; i < 200; ++i) {
    std::string damaged = r.pdf;
    if (i % 2 == 0) {
      damaged.resize(next() % damaged.size());
    } else {
      for (int k = 0; k < 4; ++k) damaged[next() % damaged.size()] = static_cast<char>(next() & 0xFF);
    }
    auto image = parse_cmyk_pdf_image(damaged);
    if (image.ok()) {
      EXPECT_EQ(image->type(), CV_8UC4);
      EXPECT_LE(image->cols, kMaxPdfImageSide);
    } else {
      EXPECT_EQ(image.error().kind(), ErrorKind::invalid_input) << image.error().message();
    }
  }
}

}  // namespace
}  // namespace ae::print
