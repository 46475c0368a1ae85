// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer unfold` as a user runs it: every number and name a user types, hostile, refused with
// exit 2 and a message naming the flag or the file, and nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/icosphere.h"
#include "tests/support/mesh_obj.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string edutainer() { return quote((bin_dir() / "edutainer").string()); }

// A closed tetrahedron.
fs::path write_tetrahedron(const TempDir& tmp) {
  const fs::path file = tmp / "tetra.obj";
  std::ofstream(file) << "v 0 0 0\nv 60 0 0\nv 24 54 0\nv 18 21 48\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  return file;
}

TEST(UnfoldCli, AnIcosphereBecomesANetOnItsPages) {
  TempDir tmp;
  const fs::path mesh = tmp / "ico.obj";
  write_obj(mesh, icosphere(2, 50));
  const auto run = run_command(edutainer() + " unfold " + quote(mesh.string()) +
                               " --page a3 --margin 8 --tab 4 --out " + quote((tmp / "out").string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("320 faces"));
  const auto report = nlohmann::json::parse(read_text(tmp / "out" / "report.json"));
  EXPECT_EQ(report["faces"], 320);
  EXPECT_EQ(report["sheet"]["name"], "A3");
  EXPECT_EQ(report["sheet"]["margin_mm"], 8);
  EXPECT_EQ(report["tab_mm"], 4);
  EXPECT_EQ(report["cut_edges"], report["tabs"]);
  EXPECT_LT(report["max_edge_length_error"].get<double>(), 1e-3);
  const int pages = report["pages"];
  ASSERT_GE(pages, 1);
  for (const char* f : {"paper.obj", "net.obj", "net.pdf"}) EXPECT_TRUE(fs::is_regular_file(tmp / "out" / f)) << f;
  for (int p = 1; p <= pages; ++p)
    EXPECT_TRUE(fs::is_regular_file(tmp / "out" / ("net-" + std::to_string(p) + ".svg")));
  EXPECT_FALSE(fs::exists(tmp / "out" / ("net-" + std::to_string(pages + 1) + ".svg")));
  EXPECT_THAT(read_text(tmp / "out" / "net-1.svg"), HasSubstr("width=\"297mm\" height=\"420mm\""));
}

TEST(UnfoldCli, ARealOrganFromTheAtlas) {
  // A closed, non-convex organ surface (1082 faces) straight from the VTK file.
  const fs::path mesh = shared_data("spl-abdominal-atlas/Data/Model_111_right_adrenal_gland.vtk");
  AE_SKIP_UNLESS_EXISTS(mesh);
  TempDir tmp;
  const auto run = run_command(edutainer() + " unfold -q " + quote(mesh.string()) + " --page Letter --out " +
                               quote((tmp / "out").string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto report = nlohmann::json::parse(read_text(tmp / "out" / "report.json"));
  EXPECT_EQ(report["faces"], 1082);
  EXPECT_EQ(report["sheet"]["name"], "Letter");
  EXPECT_GT(report["folds"]["valley"].get<int>(), 0);  // non-convex
  EXPECT_LT(report["max_edge_length_error"].get<double>(), 1e-3);
  EXPECT_TRUE(fs::is_regular_file(tmp / "out" / "net.pdf"));
}

TEST(UnfoldCli, MeshesThatCannotBeUnfoldedExitTwoAndWriteNothing) {
  TempDir tmp;
  mesh::TriMesh open = icosphere(1, 40);
  open.triangles.pop_back();
  write_obj(tmp / "open.obj", open);
  write_obj(tmp / "ico.obj", icosphere(1, 40));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {quote((tmp / "open.obj").string()), "open edge"},
      {quote((tmp / "ico.obj").string()) + " --scale 20", "face"},  // a face wider than the page
  };
  for (const auto& [args, want] : cases) {
    SCOPED_TRACE(args);
    const auto run = run_command(edutainer() + " unfold -q " + args + " --out " + quote((tmp / "out").string()));
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_THAT(run.output, HasSubstr(want));
    EXPECT_FALSE(fs::exists(tmp / "out"));
  }
}

TEST(UnfoldCli, HostileNumbersAndNamesExitTwoNamingTheFlag) {
  TempDir tmp;
  const fs::path mesh = write_tetrahedron(tmp);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--margin nan", "--margin: nan is not a finite number"},
      {"--margin -1", "--margin: -1 is out of range"},
      {"--margin 1e300", "--margin: 1e+300 is out of range"},
      {"--margin inf", "--margin: inf is not a finite number"},
      {"--margin abc", "--margin"},
      {"--tab nan", "--tab: nan is not a finite number"},
      {"--tab 0", "--tab: 0 is out of range"},
      {"--tab -5", "--tab: -5 is out of range"},
      {"--tab 1e9", "--tab: 1e+09 is out of range"},
      {"--scale 0", "--scale: 0 is out of range"},
      {"--scale -2", "--scale: -2 is out of range"},
      {"--scale nan", "--scale: nan is not a finite number"},
      {"--scale 1e300", "--scale: 1e+300 is out of range"},
      {"--page A5", "--page: unknown page \"A5\" (A4, A3, Letter)"},
      {"--page ''", "--page: unknown page \"\""},
  };
  for (const auto& [flags, want] : cases) {
    SCOPED_TRACE(flags);
    const auto run = run_command(edutainer() + " unfold -q " + quote(mesh.string()) + " " + flags + " --out " +
                                 quote((tmp / "out").string()));
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_THAT(run.output, HasSubstr(want));
    EXPECT_FALSE(fs::exists(tmp / "out"));
  }
}

TEST(UnfoldCli, MeshesThatAreNotMeshFilesExitTwoNamingTheFile) {
  TempDir tmp;
  fs::create_directories(tmp / "folder.obj");
  ASSERT_EQ(::mkfifo((tmp / "fifo.obj").c_str(), 0600), 0);
  std::ofstream(tmp / "text.obj") << "this is not a mesh\n";
  std::ofstream(tmp / "mesh.xyz") << "1 2 3\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"folder.obj", "a folder"},        {"fifo.obj", "a FIFO"},
      {"missing.obj", "missing.obj"},    {"text.obj", "text.obj"},
      {"mesh.xyz", "unknown extension"},
  };
  for (const auto& [name, want] : cases) {
    SCOPED_TRACE(name);
    const auto run = run_command(edutainer() + " unfold -q " + quote((tmp / name).string()) + " --out " +
                                 quote((tmp / "out").string()));
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_THAT(run.output, HasSubstr(want));
    EXPECT_FALSE(fs::exists(tmp / "out"));
  }
}

TEST(UnfoldCli, AnOutputPathThatIsAFileOrNoMeshIsAUsageError) {
  TempDir tmp;
  const fs::path mesh = write_tetrahedron(tmp);
  std::ofstream(tmp / "file") << "x";
  auto run =
      run_command(edutainer() + " unfold -q " + quote(mesh.string()) + " --out " + quote((tmp / "file").string()));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("exists and is not a folder"));
  run = run_command(edutainer() + " unfold --out " + quote((tmp / "out").string()));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("mesh"));
}

}  // namespace
}  // namespace ae::test
