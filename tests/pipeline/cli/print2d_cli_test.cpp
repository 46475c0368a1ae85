// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer print2d` and `edutainer verify` end to end, as a user runs them: good scenes make a
// complete print set that verifies; bad input gives a clear error naming the file, a non-zero
// exit, and leaves nothing behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string edutainer() { return quote((bin_dir() / "edutainer").string()); }

// A closed UV sphere as OBJ (outward, counter-clockwise faces).
void write_sphere_obj(const fs::path& file, double cx, double cy, double cz, double r) {
  std::ofstream out(file);
  const int rings = 24, segments = 48;
  out << "v " << cx << " " << cy << " " << cz + r << "\n";
  for (int i = 1; i < rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      out << "v " << cx + r * std::sin(theta) * std::cos(phi) << " " << cy + r * std::sin(theta) * std::sin(phi) << " "
          << cz + r * std::cos(theta) << "\n";
    }
  }
  out << "v " << cx << " " << cy << " " << cz - r << "\n";
  const int south = 1 + (rings - 1) * segments + 1;
  auto ring = [&](int i, int j) { return 2 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) out << "f 1 " << ring(1, j) << " " << ring(1, j + 1) << "\n";
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      out << "f " << ring(i, j) << " " << ring(i + 1, j) << " " << ring(i + 1, j + 1) << "\n";
      out << "f " << ring(i, j) << " " << ring(i + 1, j + 1) << " " << ring(i, j + 1) << "\n";
    }
  for (int j = 0; j < segments; ++j) out << "f " << ring(rings - 1, j) << " " << south << " " << ring(rings - 1, j + 1) << "\n";
}

bool folder_is_empty_or_missing(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

class Print2dCli : public ::testing::Test {
 protected:
  void SetUp() override {
    write_sphere_obj(tmp / "outer.obj", 0, 0, 0, 60);
    write_sphere_obj(tmp / "inner.obj", -20, 0, 10, 25);
    write_sphere_obj(tmp / "side.obj", 25, 0, -25, 20);
  }
  std::string three_layers() const {
    return " --layer skin:magenta:" + (tmp / "outer.obj").string() + " --layer bones:cyan:" +
           (tmp / "inner.obj").string() + " --layer vessels:yellow:" + (tmp / "side.obj").string();
  }
  TempDir tmp;
};

TEST_F(Print2dCli, NestedSpheresMakeACompletePrintSetThatVerifies) {
  const fs::path out = tmp / "out";
  const auto run = run_command(edutainer() + " print2d" + three_layers() + " --dpi 100 --out " + quote(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* name : {"print.pdf", "print.png", "preview-red.png", "preview-green.png", "preview-blue.png",
                           "mask-skin.png", "mask-bones.png", "mask-vessels.png", "report.json"})
    EXPECT_TRUE(fs::exists(out / name)) << name;
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(HasSubstr(".tmp"))) << "stray temporary file";

  std::ifstream report_file(out / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  EXPECT_EQ(report["layers"].size(), 3u);
  EXPECT_EQ(report["page"]["width_px"], 827);  // A4 at 100 dpi: 210 mm / 25.4 * 100

  const auto verify = run_command(edutainer() + " verify " + quote(out.string()));
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  EXPECT_THAT(verify.output, HasSubstr("passes"));
}

TEST_F(Print2dCli, VerifyFailsAndNamesTheLayerWhenAMaskDoesNotMatch) {
  const fs::path out = tmp / "out";
  ASSERT_EQ(run_command(edutainer() + " print2d -q" + three_layers() + " --dpi 72 --out " + quote(out.string())).exit_code, 0);
  // Swap two masks: each layer's dark region no longer matches its truth.
  fs::rename(out / "mask-bones.png", tmp / "swap.png");
  fs::rename(out / "mask-vessels.png", out / "mask-bones.png");
  fs::rename(tmp / "swap.png", out / "mask-vessels.png");
  const auto verify = run_command(edutainer() + " verify " + quote(out.string()));
  EXPECT_GT(verify.exit_code, 0) << verify.output;
  EXPECT_THAT(verify.output, HasSubstr("bones"));
}

TEST_F(Print2dCli, HelpOnEveryCommand) {
  for (const char* command : {"", " print2d", " verify"}) {
    const auto run = run_command(edutainer() + command + " --help");
    EXPECT_EQ(run.exit_code, 0) << command;
    EXPECT_THAT(run.output, HasSubstr("Usage")) << command;
  }
}

struct BadInput {
  const char* name;
  const char* file_name;
  std::string content;
  const char* expected_message;
};

void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.name; }

class Print2dBadInput : public Print2dCli, public ::testing::WithParamInterface<BadInput> {};

TEST_P(Print2dBadInput, ClearErrorNamingTheFileAndNothingLeftBehind) {
  const BadInput& bad = GetParam();
  const fs::path file = tmp / bad.file_name;
  {
    std::ofstream out(file, std::ios::binary);
    out << bad.content;
  }
  const fs::path out = tmp / "out";
  const auto run = run_command(edutainer() + " print2d -q --layer skin:magenta:" + (tmp / "outer.obj").string() +
                               " --layer bad:cyan:" + file.string() + " --dpi 72 --out " + quote(out.string()));
  EXPECT_GT(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr(bad.file_name));
  EXPECT_THAT(run.output, HasSubstr(bad.expected_message));
  EXPECT_TRUE(folder_is_empty_or_missing(out)) << "outputs left behind";
}

std::string binary_garbage() {
  std::string s;
  for (int i = 0; i < 4096; ++i) s.push_back(char((i * 7919 + 13) & 0xFF));
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Files, Print2dBadInput,
    ::testing::Values(
        BadInput{"TruncatedVtk", "truncated.vtk",
                 "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n0 0 0 1 0 0\n", "truncated.vtk"},
        BadInput{"GarbageObj", "garbage.obj", binary_garbage(), "garbage.obj"},
        BadInput{"NanCoordinates", "nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n", "nan.obj"},
        BadInput{"EmptyMesh", "empty.stl", "solid empty\nendsolid empty\n", "empty.stl"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST_F(Print2dCli, MissingFileIsNamed) {
  const fs::path out = tmp / "out";
  const auto run = run_command(edutainer() + " print2d -q --layer bones:cyan:" + (tmp / "nowhere.vtk").string() +
                               " --out " + quote(out.string()));
  EXPECT_GT(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("nowhere.vtk"));
  EXPECT_TRUE(folder_is_empty_or_missing(out));
}

TEST_F(Print2dCli, UnknownInkIsNamed) {
  const auto run = run_command(edutainer() + " print2d -q --layer bones:black:" + (tmp / "inner.obj").string() +
                               " --out " + quote((tmp / "out").string()));
  EXPECT_GT(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("unknown ink \"black\""));
  EXPECT_TRUE(folder_is_empty_or_missing(tmp / "out"));
}

TEST_F(Print2dCli, EmptyLayerIsNamed) {
  const auto run = run_command(edutainer() + " print2d -q --layer bones:cyan: --out " + quote((tmp / "out").string()));
  EXPECT_GT(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("layer \"bones\" is empty"));
}

TEST_F(Print2dCli, RecipeTypoIsNamedWithItsLine) {
  const fs::path recipe = tmp / "typo.toml";
  std::ofstream(recipe) << "[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"inner.obj\"]\n\n[page]\ndpii = 300\n";
  const auto run = run_command(edutainer() + " print2d " + quote(recipe.string()) + " --out " + quote((tmp / "out").string()));
  EXPECT_GT(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("typo.toml:7:1"));
  EXPECT_THAT(run.output, HasSubstr("did you mean \"dpi\""));
  EXPECT_TRUE(folder_is_empty_or_missing(tmp / "out"));
}

TEST_F(Print2dCli, AFailedRunKeepsThePreviousOutputs) {
  const fs::path out = tmp / "out";
  ASSERT_EQ(run_command(edutainer() + " print2d -q" + three_layers() + " --dpi 72 --out " + quote(out.string())).exit_code, 0);
  const auto before = fs::last_write_time(out / "print.pdf");
  std::ofstream(tmp / "broken.obj") << "v 0 0 0\nf 1 2 3\n";
  const auto run = run_command(edutainer() + " print2d -q --layer b:cyan:" + (tmp / "broken.obj").string() +
                               " --dpi 72 --out " + quote(out.string()));
  EXPECT_GT(run.exit_code, 0);
  EXPECT_EQ(fs::last_write_time(out / "print.pdf"), before);
  EXPECT_TRUE(fs::exists(out / "mask-bones.png"));
}

// The seed paper's pelvis scene: bones, muscles and vessels each revealed under their ideal
// filters; under measured cross-talk the report states the leak honestly.
TEST(Print2dPelvis, EachStructureRevealedUnderItsIdealFilter_IoU090) {
  AE_SKIP_UNLESS_EXISTS(shared_data("spl-abdominal-atlas/Data/Model_299_Pelvis.vtk"));
  TempDir tmp;
  const std::filesystem::path src = source_dir();
  const fs::path out = tmp / "pelvis";
  const auto run = run_command("AE_SHARED_DATA=" + quote(shared_data_dir().string()) + " " + edutainer() +
                               " print2d -q " + quote((fs::path(src) / "configs/examples/pelvis.toml").string()) +
                               " --dpi 150 --out " + quote(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream report_file(out / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  const auto& ideal = report["verification"]["ideal"]["layers"];
  ASSERT_EQ(ideal.size(), 3u);
  for (const auto& layer : ideal) {
    SCOPED_TRACE(layer["layer"].get<std::string>());
    EXPECT_GE(layer["iou"].get<double>(), 0.9);
  }
  const auto& measured = report["verification"]["measured"]["layers"];
  ASSERT_EQ(measured.size(), 3u);
  bool some_leak_reported = false;
  for (const auto& layer : measured)
    for (const auto& [other, leak] : layer["leak_by_layer"].items()) some_leak_reported |= leak.get<double>() > 0.0;
  EXPECT_TRUE(some_leak_reported) << "real inks leak; the measured model must say so";
  EXPECT_EQ(run_command(edutainer() + " verify " + quote(out.string()) + " --model ideal").exit_code, 0);
}

}  // namespace
}  // namespace ae::test

namespace ae::test {
namespace {

// The built-in example (README's main command) at a low resolution: bone, skin and the airways
// that the pipeline extracts from the CT itself, each revealed under its ideal light.
TEST(Print2dHeadExample, BoneSkinAndAirwaysEachRevealed_IoU090) {
  const std::filesystem::path inv3 = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
  AE_SKIP_UNLESS_EXISTS(inv3);
  TempDir tmp;
  const std::filesystem::path src = source_dir();
  const std::filesystem::path out = tmp / "head";
  const auto run = run_command(edutainer() + " print2d -q " +
                               quote((std::filesystem::path(src) / "configs/examples/head.toml").string()) +
                               " --dpi 100 --out " + quote(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream report_file(out / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  const auto& ideal = report["verification"]["ideal"]["layers"];
  ASSERT_EQ(ideal.size(), 3u);
  for (const auto& layer : ideal) {
    SCOPED_TRACE(layer["layer"].get<std::string>());
    EXPECT_GE(layer["iou"].get<double>(), 0.9);
  }
  EXPECT_GT(report["layers"][2]["triangles"].get<int>(), 1000) << "the airways were extracted";
}

}  // namespace
}  // namespace ae::test
