// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer papercraft` then `edutainer verify` on its folder, as a teacher runs them: the folder
// passes both the net check and the lit-render check (exit 0); a lit render that shows the wrong
// light fails (exit 3) even though the net and report.json are untouched.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/icosphere.h"
#include "tests/support/mesh_obj.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string edutainer() { return quote((bin_dir() / "edutainer").string()); }

TEST(PapercraftCli, VerifyChecksTheNetAndTheLitRendersFromTheFiles) {
  TempDir tmp;
  // Four small cyan spheres at the corners of a square seen from the front, two magenta ones above
  // and below its middle. (One blob alone would be seen through every wrapped triangle, its ink
  // everywhere: nothing to reveal it against.)
  for (int i = 0; i < 4; ++i)
    write_obj(tmp / ("bone" + std::to_string(i) + ".obj"),
              icosphere(3, 10.0, {(i & 1) ? 25.f : -25.f, 0, (i & 2) ? 25.f : -25.f}));
  write_obj(tmp / "muscle0.obj", icosphere(3, 8.0, {0, 0, 32}));
  write_obj(tmp / "muscle1.obj", icosphere(3, 8.0, {0, 0, -32}));
  std::ofstream(tmp / "spheres.toml")
      << "title = \"spheres\"\nseparation = \"direct\"\n"
      << "[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"bone*.obj\"]\n"
      << "[[layers]]\nname = \"muscles\"\nink = \"magenta\"\nfiles = [\"muscle*.obj\"]\n"
      << "[verify]\nmodel = \"ideal\"\n"
      << "[papercraft]\ntriangles = 48\ndpi = 72\nrender_height = 300\n";
  const fs::path dir = tmp / "out";
  const auto made = run_command(edutainer() + " papercraft -q " + quote((tmp / "spheres.toml").string()) + " --out " +
                                quote(dir.string()));
  ASSERT_EQ(made.exit_code, 0) << made.output;

  auto verified = run_command(edutainer() + " verify " + quote(dir.string()));
  EXPECT_EQ(verified.exit_code, 0) << verified.output;
  EXPECT_THAT(verified.output, HasSubstr("topology restored by gluing"));
  EXPECT_THAT(verified.output, HasSubstr("in the lit renders"));

  // The lamp inside shows green where the file says red: the bones are no longer revealed by red.
  fs::copy_file(dir / "internal-green.png", dir / "internal-red.png", fs::copy_options::overwrite_existing);
  verified = run_command(edutainer() + " verify " + quote(dir.string()));
  EXPECT_EQ(verified.exit_code, 3) << verified.output;
  EXPECT_THAT(verified.output, HasSubstr("bones"));
}

}  // namespace
}  // namespace ae::test
