// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer verify DIR` on a folder `edutainer unfold` wrote: passes (exit 0) as written, fails
// (exit 3) once a file lies, and a malformed file is an input error (exit 2) naming it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/icosphere.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string edutainer() { return quote((bin_dir() / "edutainer").string()); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(VerifyNetCli, AnUnfoldFolderPassesAndEachLieFails) {
  TempDir tmp;
  {
    const auto m = icosphere(2, 50);
    std::ofstream out(tmp / "ico.obj");
    for (const auto& p : m.positions) out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    for (const auto& t : m.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  const fs::path dir = tmp / "net";
  const auto unfolded =
      run_command(edutainer() + " unfold " + quote((tmp / "ico.obj").string()) + " --out " + quote(dir.string()));
  ASSERT_EQ(unfolded.exit_code, 0) << unfolded.output;

  auto verified = run_command(edutainer() + " verify " + quote(dir.string()));
  EXPECT_EQ(verified.exit_code, 0) << verified.output;
  EXPECT_THAT(verified.output, HasSubstr("320 faces"));
  EXPECT_THAT(verified.output, HasSubstr("topology restored by gluing"));

  // The report claims one piece fewer than the files hold.
  const std::string report = slurp(dir / "report.json");
  const auto at = report.find("\"pieces\": ");
  ASSERT_NE(at, std::string::npos);
  const int pieces = std::stoi(report.substr(at + 10));
  std::string lie = report;
  lie.replace(at, report.find(',', at) - at, "\"pieces\": " + std::to_string(pieces - 1));
  std::ofstream(dir / "report.json") << lie;
  verified = run_command(edutainer() + " verify " + quote(dir.string()));
  EXPECT_EQ(verified.exit_code, 3) << verified.output;
  EXPECT_THAT(verified.output, HasSubstr("report.json says " + std::to_string(pieces - 1) + " pieces"));
  std::ofstream(dir / "report.json") << report;

  // A tab removed from page 1.
  const std::string svg = slurp(dir / "net-1.svg");
  const auto tab = svg.find("<polygon", svg.find("id=\"tabs\""));
  ASSERT_NE(tab, std::string::npos);
  std::ofstream(dir / "net-1.svg") << svg.substr(0, tab) + svg.substr(svg.find("/>", tab) + 2);
  verified = run_command(edutainer() + " verify " + quote(dir.string()));
  EXPECT_EQ(verified.exit_code, 3) << verified.output;
  EXPECT_THAT(verified.output, HasSubstr("has no tab"));

  // net.obj cut short: an input error naming the file.
  const std::string obj = slurp(dir / "net.obj");
  std::ofstream(dir / "net.obj") << obj.substr(0, obj.size() / 2);
  verified = run_command(edutainer() + " verify " + quote(dir.string()));
  EXPECT_EQ(verified.exit_code, 2) << verified.output;
  EXPECT_THAT(verified.output, HasSubstr("net.obj"));
}

}  // namespace
}  // namespace ae::test
