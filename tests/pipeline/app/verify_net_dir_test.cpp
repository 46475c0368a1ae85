// SPDX-License-Identifier: GPL-2.0-or-later
// verify on a net folder written by hand: the hand-made cube net's files, a report.json and a
// two-page net.pdf skeleton. Good passes; each lie of the report or the PDF fails.
#include "pipeline/app/verify_net_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

#include "pipeline/app/verify_dir.h"
#include "tests/pipeline/papercraft/hand_nets.h"
#include "tests/support/shared_data.h"

namespace ae::app {
namespace {

using nlohmann::json;

json good_report() {
  return {{"faces", 12},
          {"pieces", 6},
          {"pages", 2},
          {"cut_edges", 12},
          {"tabs", 12},
          {"tab_collisions", 0},
          {"overlap_area_mm2", 0},
          {"max_edge_length_error", 1e-6},
          {"page", {{"name", "A4"}, {"width_mm", 210}, {"height_mm", 297}, {"margin_mm", 10}}}};
}

std::string pdf(int pages, double w_pt = 595.276, double h_pt = 841.89) {
  std::string s = "%PDF-1.3\n1 0 obj\n<< /Type /Pages /Count " + std::to_string(pages) + " >>\nendobj\n";
  for (int i = 0; i < pages; ++i)
    s += fmt::format("{} 0 obj\n<<\n/Type /Page\n/MediaBox [ 0 0 {} {} ]\n/Parent 1 0 R\n>>\nendobj\n", i + 2, w_pt,
                     h_pt);
  return s + "%%EOF\n";
}

class VerifyNetDir : public ::testing::Test {
 protected:
  void SetUp() override { write(good_report(), pdf(2)); }
  void write(const json& report, const std::string& pdf_bytes) {
    test::write_net_files(dir_.path(), paper_, net_);
    std::ofstream(dir_ / "report.json") << report.dump(2);
    std::ofstream(dir_ / "net.pdf") << pdf_bytes;
  }
  [[nodiscard]] bool fails_with(const std::string& what) {
    auto outcome = verify_net_dir(dir_.path());
    EXPECT_TRUE(outcome) << outcome.error().message();
    if (!outcome) return false;
    std::string all;
    for (const auto& f : outcome->failures) all += f + "\n";
    EXPECT_FALSE(outcome->pass);
    const bool found = all.find(what) != std::string::npos;
    EXPECT_TRUE(found) << "wanted \"" << what << "\" in:\n" << all;
    return found;
  }
  mesh::TriMesh paper_ = test::cube();
  papercraft::Net net_ = test::cube_net(paper_);
  test::TempDir dir_;
};

TEST_F(VerifyNetDir, HandWrittenFolderPassesThroughTheVerifyDispatch) {
  auto outcome = verify_net_dir(dir_.path());
  ASSERT_TRUE(outcome) << outcome.error().message();
  for (const auto& f : outcome->failures) ADD_FAILURE() << f;
  EXPECT_TRUE(outcome->pass);
  EXPECT_NE(outcome->summary.find("12 faces, 6 pieces, 2 pages, 12 cut edges, 12 tabs"), std::string::npos)
      << outcome->summary;
  auto via_verify = verify_print_dir(dir_.path(), {});
  ASSERT_TRUE(via_verify) << via_verify.error().message();
  EXPECT_TRUE(via_verify->verdict.pass);
  EXPECT_FALSE(via_verify->net_summary.empty());
}

TEST_F(VerifyNetDir, ReportClaimingNoOverlapWhileTheFilesOverlapFails) {
  net_.pieces[3].page = 1;  // square 3 onto page 1 where square 0 is
  for (std::uint32_t f : {6U, 7U})
    for (auto& p : net_.corners[f]) p[1] += 5;
  for (auto& t : net_.tabs)
    if (t.face == 6 || t.face == 7)
      for (auto& p : t.polygon) p[1] += 5;
  net_.pages = 2;
  write(good_report(), pdf(2));
  EXPECT_TRUE(fails_with("report.json says the faces and tabs overlap by 0 mm² but the files overlap by"));
  EXPECT_TRUE(fails_with("report.json says 0 tab collisions"));
}

TEST_F(VerifyNetDir, EachWrongClaimFails) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, json>>{
           {"faces", 11}, {"pieces", 5}, {"pages", 1}, {"cut_edges", 13}, {"tabs", 11}, {"tab_collisions", 1}}) {
    json r = good_report();
    r[key] = value;
    write(r, pdf(2));
    EXPECT_TRUE(fails_with(fmt::format("report.json says {}", value.get<int>()))) << key;
    r.erase(key);
    write(r, pdf(2));
    EXPECT_TRUE(fails_with("report.json does not say how many")) << key;
  }
  json r = good_report();
  r["tabs"] = "twelve";
  write(r, pdf(2));
  EXPECT_TRUE(fails_with("not a whole number"));
  r = good_report();
  r["max_edge_length_error"] = 0;
  r["overlap_area_mm2"] = 3;
  write(r, pdf(2));
  EXPECT_TRUE(fails_with("overlap by 3 mm²"));
  r = good_report();
  r["page"].erase("margin_mm");
  write(r, pdf(2));
  EXPECT_TRUE(fails_with("does not give the page margin"));
}

TEST_F(VerifyNetDir, PdfPagesAndSizeMustMatch) {
  write(good_report(), pdf(1));
  EXPECT_TRUE(fails_with("net.pdf has 1 pages but net.obj has 2"));
  write(good_report(), pdf(2, 841.89, 1190.55));
  EXPECT_TRUE(fails_with("net.pdf has a 297.0 x 420.0 mm page"));
  write(good_report(), "not a pdf");
  EXPECT_TRUE(fails_with("not a PDF file"));
  std::filesystem::remove(dir_ / "net.pdf");
  EXPECT_TRUE(fails_with("net.pdf"));
  EXPECT_FALSE(parse_pdf_pages("%PDF-1.3\n/Type /Pages\n"));
  EXPECT_FALSE(parse_pdf_pages("%PDF-1.3\n/Type /Page /MediaBox [0 0 nan 5]"));
}

TEST_F(VerifyNetDir, BrokenNetsAndFilesFail) {
  net_.tabs.pop_back();
  json r = good_report();
  r["tabs"] = 11;
  write(r, pdf(2));
  EXPECT_TRUE(fails_with("has no tab"));
  std::ofstream(dir_ / "net.obj", std::ios::app) << "f 1 2 999\n";
  auto outcome = verify_net_dir(dir_.path());
  ASSERT_FALSE(outcome);
  EXPECT_NE(outcome.error().message().find("net.obj:"), std::string::npos) << outcome.error().message();
  std::filesystem::remove(dir_ / "report.json");
  EXPECT_FALSE(verify_net_dir(dir_.path()));
  std::ofstream(dir_ / "report.json") << "{ not json";
  EXPECT_FALSE(verify_net_dir(dir_.path()));
}

}  // namespace
}  // namespace ae::app
