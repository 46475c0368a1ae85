// SPDX-License-Identifier: GPL-2.0-or-later
// net.pdf seen by poppler (page count, true page size, text) and by our own CMYK reader (the
// texture as DeviceCMYK with K = 0).
#include "pipeline/papercraft/net_pdf.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <fmt/format.h>

#include "pipeline/papercraft/pack.h"
#include "pipeline/print/page.h"
#include "pipeline/print/read_cmyk_pdf.h"
#include "tests/pipeline/papercraft/net_fixtures.h"
#include "tests/support/icosphere.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
using namespace papercraft;

std::string poppler(const std::string& tool, const std::filesystem::path& file) {
  return run_command(tool + " " + quote(file.string()) + (tool == "pdftotext" ? " -" : ""), Stderr::discard).output;
}

TEST(NetPdf, EveryPageAtTrueSizeWithLabelsHintsAndScaleBar) {
  AE_REQUIRE_PROGRAM("pdfinfo");
  AE_REQUIRE_PROGRAM("pdftotext");
  Net net = unfold_along(icosphere(2, 50), join_none);
  ASSERT_TRUE(pack_pieces(net).ok());
  ASSERT_GT(net.pages, 1);
  auto pdf = net_pdf_bytes(net, nullptr);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  TempDir dir;
  const auto file = dir / "net.pdf";
  std::ofstream(file, std::ios::binary) << *pdf;
  const std::string info = poppler("pdfinfo", file);
  EXPECT_THAT(info, HasSubstr(fmt::format("Pages:           {}\n", net.pages)));
  EXPECT_THAT(info, HasSubstr("Page size:       595.276 x 841.89 pts (A4)"));
  const std::string text = poppler("pdftotext", file);
  EXPECT_THAT(text, HasSubstr("Start with piece P1, then P2"));
  EXPECT_THAT(text, HasSubstr("50 mm: print at 100 %"));
  EXPECT_THAT(text, HasSubstr(fmt::format("page {} of {}", net.pages, net.pages)));
  EXPECT_THAT(text, HasSubstr("mountain"));
  EXPECT_THAT(text, HasSubstr("valley"));
  EXPECT_THAT(text, HasSubstr("P320"));  // the last piece's number
  EXPECT_THAT(text, HasSubstr("480"));   // the last cut edge's label
}

TEST(NetPdf, LetterAndA3Sizes) {
  AE_REQUIRE_PROGRAM("pdfinfo");
  TempDir dir;
  for (const auto& [sheet, size] : {std::pair{Sheet{215.9, 279.4, 10, "Letter"}, "612 x 792 pts (letter)"},
                                    std::pair{Sheet{297, 420, 10, "A3"}, "841.89 x 1190.55 pts (A3)"}}) {
    Net net = unfold_along(cube(), join_all, 5, sheet);
    ASSERT_TRUE(pack_pieces(net).ok());
    auto pdf = net_pdf_bytes(net, nullptr);
    ASSERT_TRUE(pdf.ok()) << pdf.error().message();
    const auto file = dir / "net.pdf";
    std::ofstream(file, std::ios::binary) << *pdf;
    EXPECT_THAT(poppler("pdfinfo", file), HasSubstr(size));
  }
}

TEST(NetPdf, TheTextureIsDeviceCmykWithoutBlack) {
  Net net = unfold_along(tetrahedron(), join_all);
  ASSERT_TRUE(pack_pieces(net).ok());
  NetTextures tex;
  tex.dpi = 30;
  tex.pages.emplace_back(print::mm_to_px(297, 30), print::mm_to_px(210, 30), CV_32FC3, cv::Scalar(1.0, 0.0, 0.6));
  auto pdf = net_pdf_bytes(net, &tex);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message();
  auto image = print::parse_cmyk_pdf_image(*pdf);
  ASSERT_TRUE(image.ok()) << image.error().message();
  ASSERT_EQ(image->cols, tex.pages[0].cols);
  ASSERT_EQ(image->rows, tex.pages[0].rows);
  const cv::Vec4b px = image->at<cv::Vec4b>(5, 5);
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 0);
  EXPECT_EQ(px[2], 153);
  EXPECT_EQ(px[3], 0);
  // Byte-deterministic.
  EXPECT_EQ(*pdf, *net_pdf_bytes(net, &tex));
}

TEST(NetPdf, AnUnpackedNetOrABadTextureIsAnError) {
  const Net loose = unfold_along(tetrahedron(), join_all);
  auto none = net_pdf_bytes(loose, nullptr);
  ASSERT_FALSE(none.ok());
  EXPECT_THAT(none.error().message(), HasSubstr("no pages"));
  Net net = loose;
  ASSERT_TRUE(pack_pieces(net).ok());
  NetTextures tex;
  tex.pages.emplace_back(3, 3, CV_32FC3, cv::Scalar(0, 0, 0));
  auto bad = net_pdf_bytes(net, &tex);
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error().message(), HasSubstr("the texture of page 1 is 3 x 3 px"));
}

}  // namespace
}  // namespace ae::test
