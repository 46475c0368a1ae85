// SPDX-License-Identifier: GPL-2.0-or-later
#include <gtest/gtest.h>

#include "pipeline/mesh/layer_files.h"
#include "tests/pipeline/mesh/mesh_fixtures.h"
#include "tests/support/shared_data.h"

namespace ae::mesh {
namespace {

TEST(MeshGlob, Patterns) {
  EXPECT_TRUE(glob_match("*psoas*.vtk", "Model_51_right_psoas_major.vtk"));
  EXPECT_FALSE(glob_match("*psoas*.vtk", "Model_51_right_psoas_major.vtp"));
  EXPECT_TRUE(glob_match("Model_50?_*.vtk", "Model_501_L1.vtk"));
  EXPECT_FALSE(glob_match("Model_50?_*.vtk", "Model_50_L1.vtk"));
  EXPECT_TRUE(glob_match("Model_50[1-5]_*", "Model_503_x"));
  EXPECT_FALSE(glob_match("Model_50[1-5]_*", "Model_506_x"));
  EXPECT_TRUE(glob_match("a[!0-9]c", "abc"));
  EXPECT_FALSE(glob_match("a[!0-9]c", "a1c"));
  EXPECT_TRUE(glob_match("a[^x]c", "abc"));
  EXPECT_TRUE(glob_match("*", "anything"));
  EXPECT_FALSE(glob_match("*", ".hidden"));
  EXPECT_TRUE(glob_match(".*", ".hidden"));
  EXPECT_TRUE(glob_match("a*b*c", "aXXbYYc"));
  EXPECT_FALSE(glob_match("a*b*c", "aXXbYY"));
  EXPECT_TRUE(glob_match("[]]x", "]x"));
  EXPECT_TRUE(glob_match("exact.vtk", "exact.vtk"));
}

// A recipe named without a folder ("edutainer print2d pelvis.toml" run where it lies) has an empty
// base folder: its wildcards expand in the working folder (they once failed: no such folder "").
TEST(MeshLayerFilesRelative, AnEmptyBaseIsTheWorkingFolder) {
  ae::test::TempDir dir;
  test::write_file(dir.path() / "bone1.obj", "x");
  test::write_file(dir.path() / "bone2.obj", "x");
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  const auto empty_base = expand_layer_files({"bone*.obj"}, "");
  const auto dot_slash = expand_layer_files({"./bone*.obj", "bone1.obj"}, "");
  std::filesystem::current_path(before);
  ASSERT_TRUE(empty_base.ok()) << empty_base.error().message();
  EXPECT_EQ(empty_base->size(), 2u);
  ASSERT_TRUE(dot_slash.ok()) << dot_slash.error().message();
  EXPECT_EQ(dot_slash->size(), 2u);  // bone1.obj once: sorted and deduplicated
}

class MeshLayerFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_ / "Data");
    for (const char* n : {"Model_51_right_psoas.vtk", "Model_52_left_psoas.vtk", "Model_7_aorta.vtk", "notes.txt"})
      test::write_file(dir_.path() / "Data" / n, "x");
    std::filesystem::create_directories(dir_ / "Data" / "sub_psoas.vtk");  // a folder: never matched
  }
  ae::test::TempDir dir_;
};

TEST_F(MeshLayerFiles, GlobsAndPathsSortedAndDeduplicated) {
  auto r = expand_layer_files({"Data/*psoas*.vtk", "Data/Model_7_aorta.vtk", "Data/Model_52_left_psoas.vtk"}, dir_.path());
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->size(), 3u);
  EXPECT_EQ((*r)[0], dir_.path() / "Data" / "Model_51_right_psoas.vtk");
  EXPECT_EQ((*r)[1], dir_.path() / "Data" / "Model_52_left_psoas.vtk");
  EXPECT_EQ((*r)[2], dir_.path() / "Data" / "Model_7_aorta.vtk");
}

TEST_F(MeshLayerFiles, AbsoluteAndDotDotEntries) {
  auto r = expand_layer_files({(dir_.path() / "Data" / "Model_7_*").string(), "Data/../Data/Model_7_aorta.vtk"}, "/nonexistent");
  ASSERT_FALSE(r.ok());  // the relative one is resolved against the bad base dir
  r = expand_layer_files({(dir_.path() / "Data" / "Model_7_*").string(), "../Data/Model_7_aorta.vtk"}, dir_.path() / "Data");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->size(), 1u);
}

TEST_F(MeshLayerFiles, PatternMatchingNothingIsNamed) {
  auto r = expand_layer_files({"Data/*psoas*.vtk", "Data/*liver*.vtk"}, dir_.path());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "failed to expand \"Data/*liver*.vtk\": no file matches in \"" + (dir_.path() / "Data").string() + "\"");
  r = expand_layer_files({"Data/absent.vtk"}, dir_.path());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "failed to expand \"Data/absent.vtk\": no such file \"" + (dir_.path() / "Data" / "absent.vtk").string() + "\"");
  r = expand_layer_files({"Nope/*.vtk"}, dir_.path());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to expand \"Nope/*.vtk\": no such folder \"" + (dir_.path() / "Nope").string() + "\"");
  r = expand_layer_files({"D*/x.vtk"}, dir_.path());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to expand \"D*/x.vtk\": wildcards are only supported in the file name");
  EXPECT_EQ(r.error().kind(), ErrorKind::failed);
}

TEST_F(MeshLayerFiles, AnEntryThatIsNotAFileSaysWhatItIs) {
  auto r = expand_layer_files({"Data/sub_psoas.vtk"}, dir_.path());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "failed to expand \"Data/sub_psoas.vtk\": \"" +
                                     (dir_.path() / "Data" / "sub_psoas.vtk").string() + "\" is a folder, not a regular file");
  EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
  r = expand_layer_files({"Data/absent.vtk"}, dir_.path());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::not_found);
}

TEST(MeshGlob, HiddenFilesAndEscapes) {
  EXPECT_FALSE(glob_match("?hidden", ".hidden"));
  EXPECT_FALSE(glob_match("[.]hidden", ".hidden"));
  EXPECT_TRUE(glob_match("a\\*b", "a*b"));
  EXPECT_FALSE(glob_match("a\\*b", "axb"));
  EXPECT_TRUE(glob_match("x*", "x.y"));  // a dot that does not lead is an ordinary character
}

}  // namespace
}  // namespace ae::mesh
