// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainer print2d` and `edutainer verify` end to end, as a user runs them: good scenes make a
// complete print set that verifies; bad input gives a clear error naming the file, a non-zero
// exit, and leaves nothing behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/stat.h>

#include "optics/ink_model.h"
#include "optics/light_set.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"
#include "tests/support/sphere_obj.h"

#include <opencv2/imgproc.hpp>

namespace ae::test {
namespace {

/// A copy of an example recipe (absolute or ${AE_SHARED_DATA} paths) printed direct, quoted: for
/// the checks under the ideal block filters, which a compensated sheet is not made for.
std::string direct_copy(const std::filesystem::path& recipe, const TempDir& tmp) {
  std::ifstream in(recipe);
  std::string text, line;
  while (std::getline(in, line)) text += line + "\n";
  const std::filesystem::path copy = tmp / recipe.filename().string();
  std::ofstream(copy) << "separation = \"direct\"\n" << text;
  return quote(copy.string());
}

/// report.json's ideal verification: three layers, each revealed (IoU >= 0.9).
void expect_three_layers_revealed_ideally(const nlohmann::json& report) {
  const auto& ideal = report["verification"]["ideal"]["layers"];
  ASSERT_EQ(ideal.size(), 3u);
  for (const auto& layer : ideal) {
    SCOPED_TRACE(layer["layer"].get<std::string>());
    EXPECT_GE(layer["iou"].get<double>(), 0.9);
  }
}

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string edutainer() { return quote((bin_dir() / "edutainer").string()); }

bool folder_is_empty_or_missing(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

class Print2dCli : public ::testing::Test {
 protected:
  void SetUp() override {
    write_sphere_obj(tmp / "outer.obj", 0, 0, 0, 60);
    write_sphere_obj(tmp / "inner.obj", -20, 0, 10, 25);
    write_sphere_obj(tmp / "side.obj", 25, 0, -25, 20);
  }
  // The layers (name, ink, mesh in tmp) as a recipe file with the given separation.
  std::string layers_recipe(const std::vector<std::array<std::string, 3>>& layers = {{"skin", "magenta", "outer.obj"},
                                                                                     {"bones", "cyan", "inner.obj"},
                                                                                     {"vessels", "yellow", "side.obj"}},
                            const std::string& separation = "compensated") const {
    const fs::path file = tmp / ("layers-" + separation + ".toml");
    std::ofstream out(file);
    out << "separation = \"" << separation << "\"\n";
    for (const auto& [name, ink, mesh] : layers)
      out << "[[layers]]\nname = \"" << name << "\"\nink = \"" << ink << "\"\nfiles = [\"" << mesh << "\"]\n";
    return " " + quote(file.string());
  }
  std::string three_layers() const {
    return " --layer skin:magenta:" + (tmp / "outer.obj").string() + " --layer bones:cyan:" +
           (tmp / "inner.obj").string() + " --layer vessels:yellow:" + (tmp / "side.obj").string();
  }
  TempDir tmp;
};

TEST_F(Print2dCli, NestedSpheresMakeACompletePrintSetThatVerifies) {
  const fs::path out = tmp / "out";
  const auto run = run_command(edutainer() + " print2d" + layers_recipe() + " --dpi 100 --out " + quote(out.string()));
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

  // Compensated for the LEDs (the default), the yellow vessels inside the magenta skin are revealed
  // under the blue LED and nothing leaks; under ideal block filters, which it is not made for, the
  // compensating inks show as ghosts of the other layers (the ideal verdict is a reference only).
  const auto measured = run_command(edutainer() + " verify " + quote(out.string()));  // the default: measured, LEDs
  EXPECT_EQ(measured.exit_code, 0) << measured.output;
  EXPECT_THAT(measured.output, HasSubstr("passes"));
  const auto ideal = run_command(edutainer() + " verify " + quote(out.string()) + " --model ideal");
  EXPECT_EQ(ideal.exit_code, 3) << ideal.output;
  EXPECT_THAT(ideal.output, HasSubstr("leaks under blue"));
}

// -q printed the reveal table and the list of written files (10 lines): quiet means nothing at all
// on a run that passes.
TEST_F(Print2dCli, QuietPrintsNothingOnASuccessfulRun) {
  const fs::path out = tmp / "out";
  const auto run =
      run_command(edutainer() + " print2d -q" + layers_recipe() + " --dpi 72 --out " + quote(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output, "");
  EXPECT_TRUE(fs::exists(out / "print.pdf"));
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

// No pedestal allowed: magenta's blue density cannot be cancelled, so nothing is reachable. That
// is an input error naming the lights and the contrast asked, and nothing is left behind.
TEST_F(Print2dCli, ACompensationThatCannotBeReachedIsAClearError) {
  const fs::path recipe = tmp / "flat.toml";
  std::ofstream(recipe)
      << "max_pedestal = 0\nmin_contrast = 2.5\n[[layers]]\nname = \"skin\"\nink = \"magenta\"\n"
         "files = [\"outer.obj\"]\n[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"inner.obj\"]\n";
  const auto run = run_command(edutainer() + " print2d -q " + quote(recipe.string()) + " --dpi 72 --out " +
                               quote((tmp / "out").string()));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("red-led, green-led, blue-led"));
  EXPECT_THAT(run.output, HasSubstr("2.50"));
  EXPECT_THAT(run.output, HasSubstr("max_pedestal"));
  EXPECT_TRUE(folder_is_empty_or_missing(tmp / "out"));
}

// ---- verify trusts nothing it checks ----

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

void write_json(const fs::path& file, const nlohmann::json& j) { std::ofstream(file) << j.dump(2); }

// ---- the compensated separation, the default (issue 7 §2) ----

// print.png read back as C, M, Y amounts (1 − R, G, B).
cv::Mat read_print_cmy(const fs::path& png) {
  const cv::Mat bgr = cv::imread(png.string(), cv::IMREAD_COLOR);
  cv::Mat rgb, cmy;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  rgb.convertTo(cmy, CV_32FC3, -1.0 / 255.0, 1.0);
  return cmy;
}

cv::Mat read_mask(const fs::path& png) { return cv::imread(png.string(), cv::IMREAD_GRAYSCALE) > 0; }

// The largest relative difference, under one light, between the background around the figure
// and the mean of each region that lacks the light's own layer (eroded 2 px: edges are shaded).
double worst_leak(const cv::Mat& revealed, const cv::Mat& background, const std::vector<cv::Mat>& regions) {
  const double bg = cv::mean(revealed, background)[0];
  double worst = 0;
  for (cv::Mat region : regions) {
    cv::erode(region, region, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    if (cv::countNonZero(region) == 0) continue;
    worst = std::max(worst, std::abs(cv::mean(revealed, region)[0] - bg) / bg);
  }
  return worst;
}

struct Leaks {
  double red = 0, blue = 0;  // green: the skin covers the figure, so no region lacks it but the background
};

// Under the LEDs, by the printed sheet's model: the skin and vessels vanish under red, the skin and
// bones under blue.
Leaks leaks_of_print(const fs::path& out, const nlohmann::json& report) {
  const cv::Mat cmy = read_print_cmy(out / "print.png");
  const cv::Mat skin = read_mask(out / "mask-skin.png"), bones = read_mask(out / "mask-bones.png"),
                vessels = read_mask(out / "mask-vessels.png");
  const auto& a = report["page"]["image_area_px"];
  cv::Mat area(cmy.size(), CV_8UC1, cv::Scalar(0));
  area(cv::Rect(a[0].get<int>(), a[1].get<int>(), a[2].get<int>(), a[3].get<int>())).setTo(255);
  cv::Mat background = area & ~(skin | bones | vessels);
  cv::erode(background, background, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  const auto leds = optics::builtin_light_set("led").value();
  const auto model = optics::printed_sheet_model();
  const cv::Mat red = optics::reveal(cmy, leds.by_primary.at("red"), optics::InkModelKind::measured, model).value();
  const cv::Mat blue = optics::reveal(cmy, leds.by_primary.at("blue"), optics::InkModelKind::measured, model).value();
  return {worst_leak(red, background, {skin & ~bones & ~vessels, vessels & ~bones}),
          worst_leak(blue, background, {skin & ~bones & ~vessels, bones & ~vessels})};
}

TEST_F(Print2dCli, CompensatedIsTheDefaultAndReallySeparates) {
  const fs::path out = tmp / "out";
  const auto run = run_command(edutainer() + " print2d -q" + three_layers() + " --dpi 72 --out " + quote(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto report = read_json(out / "report.json");
  const auto& sep = report["separation"];
  ASSERT_TRUE(sep.is_object()) << report.dump(2);
  EXPECT_EQ(sep["mode"], "compensated");
  EXPECT_EQ(sep["lights"]["set"], "led");
  EXPECT_EQ(sep["lights"]["blue"], "blue-led");
  EXPECT_EQ(sep["model"]["kind"], "measured");
  EXPECT_GT(sep["model"]["tvi_at_50"]["m"].get<double>(), 0.1);
  EXPECT_TRUE(sep["meets_request"].get<bool>()) << sep.dump(2);
  EXPECT_EQ(sep["unreachable"]["pixels"].get<double>(), 0.0);
  for (const char* light : {"red", "green", "blue"}) {
    EXPECT_NEAR(sep["contrast"][light].get<double>(), 2.0, 0.05) << light;
    EXPECT_GT(sep["background"][light].get<double>(), 0.3) << light;
    EXPECT_LT(sep["background"][light].get<double>(), 1.0) << light;
  }
  EXPECT_GE(sep["build_seconds"].get<double>(), 0.0);
  // The written print: the image area around the figure is the pedestal, the margin bare paper.
  const cv::Mat cmy = read_print_cmy(out / "print.png");
  const auto& a = report["page"]["image_area_px"];
  const cv::Vec3f corner = cmy.at<cv::Vec3f>(a[1].get<int>() + 1, a[0].get<int>() + 1);
  EXPECT_NEAR(corner[0], sep["pedestal"]["c"].get<double>(), 1.0 / 255);
  EXPECT_NEAR(corner[1], sep["pedestal"]["m"].get<double>(), 1.0 / 255);
  EXPECT_NEAR(corner[2], sep["pedestal"]["y"].get<double>(), 1.0 / 255);
  EXPECT_GT(corner[2], 0.1) << "the pedestal is a yellow-heavy tint";
  EXPECT_LT(cv::norm(cmy.at<cv::Vec3f>(1, 1)), 1e-6) << "the margin stays bare paper";
  const Leaks compensated = leaks_of_print(out, report);
  EXPECT_LE(compensated.red, 0.02);
  EXPECT_LE(compensated.blue, 0.02);

  // The same scene printed direct: bare paper around the figure, and the leak shows.
  const fs::path direct_out = tmp / "direct";
  const auto direct = run_command(
      edutainer() + " print2d -q" +
      layers_recipe(
          {{"skin", "magenta", "outer.obj"}, {"bones", "cyan", "inner.obj"}, {"vessels", "yellow", "side.obj"}},
          "direct") +
      " --dpi 72 --out " + quote(direct_out.string()));
  ASSERT_EQ(direct.exit_code, 0) << direct.output;
  const auto direct_report = read_json(direct_out / "report.json");
  EXPECT_EQ(direct_report["separation"]["mode"], "direct");
  EXPECT_FALSE(direct_report["separation"].contains("pedestal"));
  const cv::Mat direct_cmy = read_print_cmy(direct_out / "print.png");
  EXPECT_LT(cv::norm(direct_cmy.at<cv::Vec3f>(a[1].get<int>() + 1, a[0].get<int>() + 1)), 1e-6);
  const Leaks leaky = leaks_of_print(direct_out, direct_report);
  EXPECT_GT(leaky.blue, 0.1) << "a check that cannot fail";
}

class VerifyCli : public Print2dCli {
 protected:
  void SetUp() override {
    Print2dCli::SetUp();
    const auto run =
        run_command(edutainer() + " print2d -q" + layers_recipe() + " --dpi 72 --out " + quote(out.string()));
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  CommandResult verify(const std::string& flags = "") const {
    return run_command(edutainer() + " verify " + quote(out.string()) + flags);
  }
  /// verify exits with `code` and its output says `says`.
  void expect_verify(int code, const std::string& says) const {
    const auto run = verify();
    EXPECT_EQ(run.exit_code, code) << run.output;
    EXPECT_THAT(run.output, HasSubstr(says));
  }
  fs::path out = tmp / "out";
};

TEST_F(VerifyCli, TheUntouchedSetPasses) {
  const auto run = verify();  // measured, under the LEDs it is compensated for
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto report = read_json(out / "report.json");
  EXPECT_THAT(report["files"].dump(), HasSubstr("print.pdf"));
  EXPECT_THAT(report["files"].dump(), HasSubstr("mask-vessels.png"));
}

TEST_F(VerifyCli, FailsWithPrintPdfDeleted) {
  fs::remove(out / "print.pdf");
  expect_verify(3, "print.pdf");
}

TEST_F(VerifyCli, FailsWithPrintPdfGarbage) {
  std::ofstream(out / "print.pdf") << "%PDF-1.3\nnot really\n";
  expect_verify(3, "print.pdf is not the print");
}

TEST_F(VerifyCli, FailsWhenThePdfShowsAnotherPage) {
  const fs::path other = tmp / "other";
  ASSERT_EQ(run_command(edutainer() + " print2d -q --layer bones:cyan:" + (tmp / "side.obj").string() +
                        " --dpi 72 --out " + quote(other.string())).exit_code, 0);
  fs::copy_file(other / "print.pdf", out / "print.pdf", fs::copy_options::overwrite_existing);
  expect_verify(3, "print.pdf does not match print.png");
}

TEST_F(VerifyCli, FailsWithABlankedPreview) {
  const cv::Mat page = cv::imread((out / "preview-green.png").string());
  ASSERT_FALSE(page.empty());
  ASSERT_TRUE(cv::imwrite((out / "preview-green.png").string(), cv::Mat(page.size(), CV_8UC3, cv::Scalar::all(255))));
  expect_verify(3, "preview-green.png does not show the page under green-led");
}

TEST_F(VerifyCli, ThresholdsInTheReportAreIgnored) {
  // A white print.png with the report's thresholds edited to 0 and 1 used to pass.
  const cv::Mat page = cv::imread((out / "print.png").string());
  ASSERT_TRUE(cv::imwrite((out / "print.png").string(), cv::Mat(page.size(), CV_8UC3, cv::Scalar::all(255))));
  auto report = read_json(out / "report.json");
  report["verification"]["min_iou"] = 0;
  report["verification"]["max_leak"] = 1;
  write_json(out / "report.json", report);
  expect_verify(3, "the page has no ink");
  expect_verify(3, "< 0.90");  // verify's own bar
}

TEST_F(VerifyCli, FlagsSetTheThresholds) {
  EXPECT_EQ(verify(" --model measured").exit_code, 0);
  const auto strict = verify(" --model measured --max-leak 0");  // real inks leak a little
  EXPECT_EQ(strict.exit_code, 3) << strict.output;
  EXPECT_THAT(strict.output, HasSubstr("> 0.00"));
  EXPECT_EQ(verify(" --min-iou nan").exit_code, 2);
  EXPECT_EQ(verify(" --max-leak 2").exit_code, 2);
}

TEST_F(VerifyCli, MasksAreReadOnlyInsideTheFolder) {
  fs::copy_file(out / "mask-bones.png", tmp / "elsewhere.png");
  auto report = read_json(out / "report.json");
  for (const std::string& path : {(tmp / "elsewhere.png").string(), std::string("../elsewhere.png"), std::string("/etc/passwd")}) {
    SCOPED_TRACE(path);
    report["layers"][1]["mask"] = path;
    write_json(out / "report.json", report);
    const auto run = verify();
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_THAT(run.output, HasSubstr("verify reads only \"mask-bones.png\""));
  }
}

TEST_F(VerifyCli, AMaskSymlinkOutOfTheFolderIsRefused) {
  fs::rename(out / "mask-bones.png", tmp / "elsewhere.png");
  fs::create_symlink(tmp / "elsewhere.png", out / "mask-bones.png");
  expect_verify(2, "a symlink out of the print folder");
}

TEST_F(VerifyCli, AMaskThatIsAFolderOrAFifoIsRefused) {
  fs::remove(out / "mask-bones.png");
  fs::create_directory(out / "mask-bones.png");
  EXPECT_EQ(verify().exit_code, 2);
  fs::remove(out / "mask-bones.png");
  ASSERT_EQ(::mkfifo((out / "mask-bones.png").c_str(), 0600), 0);
  const auto run = verify();  // would hang if the FIFO were opened
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("not a regular file"));
}

// ---- the lights a print is judged under (issue 7 §1) ----

TEST_F(VerifyCli, TheReportNamesTheLightsThatJudgedIt) {
  const auto report = read_json(out / "report.json");
  const auto& verification = report["verification"];
  EXPECT_EQ(verification["judged_by"], "measured");
  EXPECT_EQ(verification["lights"]["name"], "led");
  EXPECT_EQ(verification["lights"]["lights"], nlohmann::json({"red-led", "green-led", "blue-led"}));
  EXPECT_THAT(verification["lights"]["label"].get<std::string>(), HasSubstr("LEDs"));
  EXPECT_THAT(verification["measured"].dump(), HasSubstr("\"blue-led\""));  // the figures are the LEDs'
  EXPECT_TRUE(verification.contains("ideal"));                              // the reference beside the verdict
  EXPECT_FALSE(verification.contains("measured_gels"));                     // gels judge only a print made for them
}

TEST_F(VerifyCli, GelsAndLedsGiveDifferentVerdicts) {
  const auto led = verify(" --lights led");
  const auto gel = verify(" --lights gel");
  EXPECT_THAT(led.output, HasSubstr("measured model under led"));
  EXPECT_THAT(led.output, HasSubstr("blue-led"));
  EXPECT_THAT(gel.output, HasSubstr("measured model under gel"));
  EXPECT_THAT(gel.output, HasSubstr("blue-gel"));
  EXPECT_THAT(gel.output, ::testing::Not(HasSubstr("blue-led")));
  EXPECT_NE(led.output, gel.output);
  // Compensation holds for the lights it was computed for (the LEDs), not for the gels (issue 7 §2).
  EXPECT_EQ(led.exit_code, 0) << led.output;
  EXPECT_EQ(gel.exit_code, 3) << gel.output;
}

TEST_F(VerifyCli, VerifyDefaultsToTheLightsTheReportNames) {
  auto report = read_json(out / "report.json");
  report["verification"]["lights"]["name"] = "gel";
  write_json(out / "report.json", report);
  EXPECT_THAT(verify().output, HasSubstr("measured model under gel"));
  // A file named there is not trusted to be there: the LEDs judge.
  report["verification"]["lights"]["name"] = "/etc/passwd.toml";
  write_json(out / "report.json", report);
  EXPECT_THAT(verify().output, HasSubstr("measured model under led"));
}

TEST_F(VerifyCli, UnknownOrBrokenLightsAreInputErrors) {
  const auto unknown = verify(" --lights blink2");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_THAT(unknown.output, HasSubstr("\"blink2\": not a light set (known: led, gel, ideal, blink1"));
  const auto missing = verify(" --lights " + quote((tmp / "none.toml").string()));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("none.toml"));
  std::ofstream(tmp / "bad.toml") << "version = 1\nname = \"x\"\nprovenance = \"p\"\n[[light]]\nname = \"r\"\n"
                                     "reveals = \"red\"\nprimaries = { paper = 1, C = nan }\n";
  const auto bad = verify(" --lights " + quote((tmp / "bad.toml").string()));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("bad.toml:7:"));
}

TEST_F(Print2dCli, Print2dJudgesUnderTheLightsItIsMadeFor) {
  const fs::path a = tmp / "a";
  const auto run =
      run_command(edutainer() + " print2d" + three_layers() + " --dpi 72 --lights gel --out " + quote(a.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;  // without --strict a failed check is a warning
  EXPECT_THAT(run.output, HasSubstr("reveal check (measured model under gel"));
  EXPECT_EQ(read_json(a / "report.json")["verification"]["lights"]["name"], "gel");
  // Printed direct, the gels' cross-talk shows: --strict follows the measured verdict.
  const auto strict = run_command(
      edutainer() + " print2d -q --strict" +
      layers_recipe(
          {{"skin", "magenta", "outer.obj"}, {"bones", "cyan", "inner.obj"}, {"vessels", "yellow", "side.obj"}},
          "direct") +
      " --dpi 72 --lights gel --out " + quote((tmp / "b").string()));
  EXPECT_EQ(strict.exit_code, 3) << strict.output;
  const auto unknown =
      run_command(edutainer() + " print2d -q" + three_layers() + " --lights nope --out " + quote((tmp / "c").string()));
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_THAT(unknown.output, HasSubstr("\"nope\""));
  EXPECT_TRUE(folder_is_empty_or_missing(tmp / "c"));
}

TEST_F(Print2dCli, ARecipesLightsResolveBesideTheRecipe) {
  std::ofstream(tmp / "r.toml")
      << "lights = \"inks.toml\"\n[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"inner.obj\"]\n";
  const auto none = run_command(edutainer() + " print2d -q " + quote((tmp / "r.toml").string()) + " --dpi 72 --out " +
                                quote((tmp / "x").string()));
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_THAT(none.output, HasSubstr((tmp / "inks.toml").string()));
  std::ofstream(tmp / "empty.toml") << "lights = \"\"\n";
  const auto empty =
      run_command(edutainer() + " print2d -q " + quote((tmp / "empty.toml").string()) +
                  " --layer bones:cyan:" + (tmp / "inner.obj").string() + " --out " + quote((tmp / "y").string()));
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
  EXPECT_THAT(empty.output, HasSubstr("empty.toml:1:"));
}

TEST_F(VerifyCli, NotAPrintFolderIsAnInputError) {
  fs::remove(out / "report.json");
  expect_verify(2, "not a print folder");
}

TEST_F(VerifyCli, ARerunWithOtherLayersReplacesTheWholeSet) {
  const auto run = run_command(edutainer() + " print2d -q" +
                               layers_recipe({{"skin", "magenta", "outer.obj"}, {"organs", "cyan", "inner.obj"}}) +
                               " --dpi 72 --out " + quote(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_FALSE(fs::exists(out / "mask-bones.png"));
  EXPECT_FALSE(fs::exists(out / "mask-vessels.png"));
  EXPECT_TRUE(fs::exists(out / "mask-organs.png"));
  EXPECT_EQ(verify().exit_code, 0);
}

// ---- the reveal check and the checks before the work ----

TEST_F(Print2dCli, ALayerSeenEdgeOnIsNotRevealed) {
  // One triangle in the x = 0 plane, seen edge-on from the front: it covers nothing.
  std::ofstream(tmp / "edge.obj") << "v 0 -10 0\nv 0 10 0\nv 0 0 10\nf 1 2 3\n";
  const std::string layers = " --layer skin:magenta:" + (tmp / "outer.obj").string() + " --layer flat:cyan:" +
                             (tmp / "edge.obj").string() + " --dpi 72 --view anterior";
  const auto strict = run_command(edutainer() + " print2d -q --strict" + layers + " --out " + quote((tmp / "a").string()));
  EXPECT_EQ(strict.exit_code, 3) << strict.output;
  EXPECT_THAT(strict.output, HasSubstr("flat covers nothing in the view"));
  EXPECT_THAT(strict.output, ::testing::Not(HasSubstr("IoU 1.000  Dice 1.000  SSIM 1.000  leak: none  ok")));
  const auto lax = run_command(edutainer() + " print2d" + layers + " --out " + quote((tmp / "b").string()));
  EXPECT_EQ(lax.exit_code, 0) << lax.output;
  // The open-mesh warning was printed: the report keeps it.
  EXPECT_THAT(lax.output, HasSubstr("warning: layer \"flat\""));
  const auto report = read_json(tmp / "b" / "report.json");
  ASSERT_FALSE(report["warnings"].empty()) << report["warnings"].dump();
  EXPECT_THAT(report["warnings"].dump(), HasSubstr("flat"));
}

TEST_F(Print2dCli, TenLayersWhoseLegendDoesNotFitFailBeforeAnyWork) {
  std::string layers;
  const char* inks[] = {"cyan", "magenta", "yellow"};
  for (int i = 0; i < 10; ++i)
    layers += " --layer structure-number-" + std::to_string(i) + ":" + inks[i % 3] + ":" + (tmp / "inner.obj").string();
  const fs::path out = tmp / "out";
  const auto run = run_command(edutainer() + " print2d" + layers + " --dpi 300 --out " + quote(out.string()));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("does not fit"));
  EXPECT_THAT(run.output, ::testing::Not(HasSubstr("rendering")));  // failed before the work
  EXPECT_TRUE(folder_is_empty_or_missing(out));
}

TEST_F(Print2dCli, NonFiniteViewAndFlagsAreInputErrors) {
  const fs::path recipe = tmp / "inf.toml";
  std::ofstream(recipe) << "[[layers]]\nname = \"bones\"\nink = \"cyan\"\nfiles = [\"inner.obj\"]\n\n[camera]\nazimuth = inf\n";
  const auto inf = run_command(edutainer() + " print2d -q " + quote(recipe.string()) + " --out " + quote((tmp / "o").string()));
  EXPECT_EQ(inf.exit_code, 2) << inf.output;
  EXPECT_THAT(inf.output, HasSubstr("azimuth"));
  EXPECT_TRUE(folder_is_empty_or_missing(tmp / "o"));
  const std::string layer = " --layer bones:cyan:" + (tmp / "inner.obj").string() + " --out " + quote((tmp / "o").string());
  EXPECT_EQ(run_command(edutainer() + " print2d -q --margin-mm nan" + layer).exit_code, 2);
  EXPECT_EQ(run_command(edutainer() + " print2d -q --margin-mm -10" + layer).exit_code, 2);
  EXPECT_EQ(run_command(edutainer() + " print2d -q --layer bad/name:cyan:" + (tmp / "inner.obj").string() + " --out " +
                        quote((tmp / "o").string())).exit_code, 2);
  EXPECT_EQ(run_command(edutainer() + " print2d -q --view sideways" + layer).exit_code, 2);
  EXPECT_EQ(run_command(edutainer() + " print2d --no-such-flag").exit_code, 2);
  EXPECT_EQ(run_command(edutainer()).exit_code, 2);
  EXPECT_TRUE(folder_is_empty_or_missing(tmp / "o"));
}

TEST_F(Print2dCli, HelpListsTheAcceptedValues) {
  const auto run = run_command(edutainer() + " print2d --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("anterior | posterior | left | right | superior | inferior"));
  EXPECT_THAT(run.output, HasSubstr("A4 | A3 | Letter"));
  EXPECT_THAT(run.output, HasSubstr("cyan | magenta | yellow | blue | red | green"));
}

// The seed paper's pelvis scene: bones, muscles and vessels each revealed under their ideal
// filters; under measured cross-talk the report states the leak honestly.
TEST(Print2dPelvis, EachStructureRevealedUnderItsIdealFilter_IoU090) {
  AE_SKIP_UNLESS_EXISTS(shared_data("spl-abdominal-atlas/Data/Model_299_Pelvis.vtk"));
  TempDir tmp;
  const std::filesystem::path src = source_dir();
  const fs::path out = tmp / "pelvis";
  const auto run = run_command("AE_SHARED_DATA=" + quote(shared_data_dir().string()) + " " + edutainer() +
                               " print2d -q " + direct_copy(fs::path(src) / "configs/examples/pelvis.toml", tmp) +
                               " --dpi 150 --out " + quote(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream report_file(out / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  expect_three_layers_revealed_ideally(report);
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
                               direct_copy(std::filesystem::path(src) / "configs/examples/head.toml", tmp) +
                               " --dpi 100 --out " + quote(out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream report_file(out / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  expect_three_layers_revealed_ideally(report);
  EXPECT_GT(report["layers"][2]["triangles"].get<int>(), 1000) << "the airways were extracted";
}

}  // namespace
}  // namespace ae::test
