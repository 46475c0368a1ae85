// SPDX-License-Identifier: GPL-2.0-or-later
// The unfold run end to end with a hand-made unfolder (net_fixtures.h): every file written, the
// report's figures, scaling, and all-or-nothing output on each kind of failure.
#include "pipeline/app/unfold.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "pipeline/papercraft/net_obj.h"
#include "tests/pipeline/papercraft/net_fixtures.h"
#include "tests/support/icosphere.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class Quiet final : public app::Progress {
 public:
  void begin(std::string_view) override {}
  void update(double) override {}
  void end() override {}
  void warn(std::string_view) override {}
};

app::Unfolder fixture_unfolder(JoinRule join) {
  return {[](const mesh::TriMesh&) { return ok(); },
          [join](const mesh::TriMesh& paper, const app::UnfoldRun& run) -> Result<papercraft::Net> {
            papercraft::Net net = unfold_along(paper, join, run.tab_mm, run.sheet);
            net.face_vertices.clear();  // as an unfolder that does not fill it: the run does
            return net;
          }};
}

fs::path write_mesh(const TempDir& tmp, const std::string& name, const mesh::TriMesh& m) {
  const fs::path file = tmp / name;
  std::ofstream(file) << papercraft::paper_obj_text(m);
  return file;
}

app::UnfoldRun run_for(const fs::path& mesh, const fs::path& out) {
  app::UnfoldRun run;
  run.mesh = mesh;
  run.out = out;
  return run;
}

TEST(UnfoldRun, WritesEveryFileAndTheReport) {
  TempDir tmp;
  Quiet quiet;
  const auto run = run_for(write_mesh(tmp, "ico.obj", icosphere(2, 50)), tmp / "out");
  auto result = app::run_unfold(run, fixture_unfolder(join_none), quiet);
  ASSERT_TRUE(result.ok()) << result.error().message();
  const int pages = result->report.pages;
  ASSERT_GT(pages, 1);
  std::vector<std::string> want = {"paper.obj", "net.obj"};
  for (int p = 1; p <= pages; ++p) want.push_back("net-" + std::to_string(p) + ".svg");
  want.insert(want.end(), {"net.pdf", "report.json"});
  EXPECT_EQ(result->files, want);
  for (const std::string& f : want) EXPECT_TRUE(fs::is_regular_file(tmp / "out" / f)) << f;
  const auto report = nlohmann::json::parse(read_text(tmp / "out" / "report.json"));
  EXPECT_EQ(report["faces"], 320);
  EXPECT_EQ(report["pieces"], 320);
  EXPECT_EQ(report["pages"], pages);
  EXPECT_EQ(report["cut_edges"], 480);
  EXPECT_EQ(report["tabs"], 480);
  EXPECT_LT(report["max_edge_length_error"].get<double>(), 1e-6);
  EXPECT_GE(report["seconds"].get<double>(), 0.0);
  EXPECT_EQ(report["sheet"]["name"], "A4");
  EXPECT_THAT(read_text(tmp / "out" / "net-1.svg"), HasSubstr("class=\"edge-label\""));

  // A smaller net replaces the whole set: the pages it does not have go.
  const auto cube_run = run_for(write_mesh(tmp, "cube.obj", cube()), tmp / "out");
  ASSERT_TRUE(app::run_unfold(cube_run, fixture_unfolder(join_all), quiet).ok());
  EXPECT_TRUE(fs::exists(tmp / "out" / "net-1.svg"));
  EXPECT_FALSE(fs::exists(tmp / "out" / "net-2.svg"));
}

TEST(UnfoldRun, ScaleMultipliesTheMesh) {
  TempDir tmp;
  Quiet quiet;
  auto run = run_for(write_mesh(tmp, "t.obj", tetrahedron(50)), tmp / "out");
  run.scale = 2;
  ASSERT_TRUE(app::run_unfold(run, fixture_unfolder(join_all), quiet).ok());
  EXPECT_THAT(read_text(tmp / "out" / "paper.obj"), HasSubstr("\nv 100 0 0\n"));
}

TEST(UnfoldRun, EveryFailureLeavesNoOutputAndThePreviousSetUntouched) {
  TempDir tmp;
  Quiet quiet;
  const fs::path mesh = write_mesh(tmp, "t.obj", tetrahedron(50));
  const fs::path out = tmp / "out";
  const auto refuse =
      app::Unfolder{[](const mesh::TriMesh&) -> Status { return fail("3 open edges, e.g. between vertices 4 and 9"); },
                    fixture_unfolder(join_all).unfold};
  const auto broken = app::Unfolder{[](const mesh::TriMesh&) { return ok(); },
                                    [](const mesh::TriMesh&, const app::UnfoldRun&) -> Result<papercraft::Net> {
                                      return fail("no tab fits edge 3");
                                    }};
  struct Case {
    app::UnfoldRun run;
    app::Unfolder unfolder;
    std::string want;
  };
  auto huge = run_for(mesh, out);
  huge.scale = 50;  // one face larger than the page
  auto infinite = run_for(mesh, out);
  infinite.scale = 1e38;
  auto no_tab = run_for(mesh, out);
  no_tab.tab_mm = std::nan("");
  const std::vector<Case> cases = {
      {run_for(mesh, out), refuse, "cannot be unfolded: 3 open edges, e.g. between vertices 4 and 9"},
      {run_for(mesh, out), broken, "failed to unfold"},
      {huge, fixture_unfolder(join_none), "the printable area of A4 with 10 mm margins is 190.0 x 277.0 mm"},
      {infinite, fixture_unfolder(join_all), "too large to print"},
      {no_tab, fixture_unfolder(join_all), "tab height nan mm"},
      {run_for(tmp / "missing.obj", out), fixture_unfolder(join_all), "missing.obj"},
      {run_for(tmp.path(), out), fixture_unfolder(join_all), "folder"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.want);
    auto result = app::run_unfold(c.run, c.unfolder, quiet);
    ASSERT_FALSE(result.ok());
    EXPECT_THAT(result.error().message(), HasSubstr(c.want));
    EXPECT_FALSE(fs::exists(out));
  }
  // With a previous set in place, a failure keeps it byte for byte.
  ASSERT_TRUE(app::run_unfold(run_for(mesh, out), fixture_unfolder(join_all), quiet).ok());
  const std::string before = read_text(out / "net.obj");
  for (const Case& c : cases) {
    ASSERT_FALSE(app::run_unfold(c.run, c.unfolder, quiet).ok());
    EXPECT_EQ(read_text(out / "net.obj"), before);
    EXPECT_TRUE(fs::exists(out / "net.pdf"));
  }
}

TEST(UnfoldRun, SheetsByNameAndBadMargins) {
  auto a3 = app::sheet_for("a3", 5);
  ASSERT_TRUE(a3.ok());
  EXPECT_EQ(a3->name, "A3");
  EXPECT_EQ(a3->width_mm, 297);
  EXPECT_EQ(a3->height_mm, 420);
  auto letter = app::sheet_for("Letter", 0);
  ASSERT_TRUE(letter.ok());
  EXPECT_NEAR(letter->width_mm, 215.9, 1e-9);
  EXPECT_FALSE(app::sheet_for("A5", 10).ok());
  for (const double margin : {-1.0, std::nan(""), 101.0, 1e300})
    EXPECT_FALSE(app::sheet_for("A4", margin).ok()) << margin;
}

}  // namespace
}  // namespace ae::test
