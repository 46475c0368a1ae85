// SPDX-License-Identifier: GPL-2.0-or-later
// PNG output and input: channel order, rounding, the pHYs resolution chunk, grey masks, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <zlib.h>

#include "pdf_inspect.h"
#include "pipeline/print/read_png.h"
#include "pipeline/print/write_png.h"
#include "tests/support/shared_data.h"

namespace ae::print {
namespace {

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

struct Chunk {
  std::string type;
  std::string data;
  bool crc_ok = false;
};

// Walks the chunk list (PNG spec §5.3), written independently of the encoder under test.
std::vector<Chunk> chunks(const std::string& png) {
  std::vector<Chunk> out;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = be32(png, at);
    Chunk c;
    c.type = png.substr(at + 4, 4);
    c.data = png.substr(at + 8, length);
    const auto crc = crc32(0L, reinterpret_cast<const Bytef*>(png.data() + at + 4), length + 4);
    c.crc_ok = crc == be32(png, at + 8 + length);
    out.push_back(c);
    at += 12 + length;
  }
  return out;
}

cv::Mat decode(const std::string& png, int flags) {
  std::vector<std::uint8_t> buf(png.begin(), png.end());
  return cv::imdecode(buf, flags);
}

TEST(PrintPng, RgbRoundTripsInRgbOrder) {
  cv::Mat rgb(2, 3, CV_32FC3, cv::Scalar(0, 0, 0));
  rgb.at<cv::Vec3f>(0, 0) = {1, 0, 0};         // red
  rgb.at<cv::Vec3f>(0, 1) = {0, 0.5F, 0};      // half green: 127.5 rounds to 128
  rgb.at<cv::Vec3f>(0, 2) = {0, 0, 1};         // blue
  rgb.at<cv::Vec3f>(1, 0) = {1.5F, -1, 0.2F};  // clamped; 0.2 * 255 = 51
  rgb.at<cv::Vec3f>(1, 1) = {std::nanf(""), 1, std::nanf("")};  // NaN becomes 0
  auto png = encode_png_rgb(rgb, 300);
  ASSERT_TRUE(png.ok()) << png.error().message();
  const cv::Mat bgr = decode(*png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 1), cv::Vec3b(0, 128, 0));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 2), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 0), cv::Vec3b(51, 0, 255));
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 1), cv::Vec3b(0, 255, 0));
}

TEST(PrintPng, ReadsBackWhatItWrote) {
  ae::test::TempDir dir;
  cv::Mat rgb(37, 53, CV_32FC3);
  cv::randu(rgb, 0.0, 1.0);
  ASSERT_TRUE(write_png_rgb(dir / "rgb.png", rgb, 300).ok());
  auto back = read_png(dir / "rgb.png", PngPixels::rgb);
  ASSERT_TRUE(back.ok()) << back.error().message();
  ASSERT_EQ(back->type(), CV_8UC3);
  cv::Mat expected;
  rgb.convertTo(expected, CV_8U, 255.0);
  EXPECT_EQ(cv::norm(*back, expected, cv::NORM_INF), 0);  // R, G, B order, as written

  cv::Mat mask(19, 23, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(3, 4, 10, 7)).setTo(255);
  ASSERT_TRUE(write_png_gray(dir / "mask.png", mask, 300).ok());
  auto grey = read_png(dir / "mask.png", PngPixels::gray);
  ASSERT_TRUE(grey.ok()) << grey.error().message();
  ASSERT_EQ(grey->type(), CV_8UC1);
  EXPECT_EQ(cv::norm(*grey, mask, cv::NORM_INF), 0);
}

TEST(PrintPng, RowsMadeOnDemand) {
  auto png = encode_png_rows(5, 4, 3, 300, [](int y, std::uint8_t* row) {
    for (int x = 0; x < 5; ++x) row[3 * x] = std::uint8_t(10 * y), row[3 * x + 1] = std::uint8_t(x), row[3 * x + 2] = 200;
  });
  ASSERT_TRUE(png.ok()) << png.error().message();
  const cv::Mat bgr = decode(*png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(bgr.size(), cv::Size(5, 4));
  EXPECT_EQ(bgr.at<cv::Vec3b>(3, 2), cv::Vec3b(200, 2, 30));
  const auto list = chunks(*png);
  ASSERT_GE(list.size(), 2U);
  EXPECT_EQ(list[1].type, "pHYs");

  const auto fill = [](int, std::uint8_t*) {};
  EXPECT_FALSE(encode_png_rows(0, 4, 3, 300, fill).ok());
  EXPECT_FALSE(encode_png_rows(5, 4, 2, 300, fill).ok());
  EXPECT_FALSE(encode_png_rows(5, 4, 1, -3, fill).ok());
}

TEST(PrintPng, ReadErrorsNameTheFile) {
  ae::test::TempDir dir;
  auto missing = read_png(dir / "absent.png", PngPixels::gray);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("absent.png"), std::string::npos);

  std::ofstream(dir / "garbage.png", std::ios::binary) << "not a png at all";
  auto garbage = read_png(dir / "garbage.png", PngPixels::rgb);
  ASSERT_FALSE(garbage.ok());
  EXPECT_NE(garbage.error().message().find("garbage.png"), std::string::npos);

  cv::Mat rgb(64, 64, CV_32FC3);
  cv::randu(rgb, 0.0, 1.0);
  auto png = encode_png_rgb(rgb, 0);
  ASSERT_TRUE(png.ok());
  std::ofstream(dir / "cut.png", std::ios::binary) << png->substr(0, png->size() / 2);
  auto cut = read_png(dir / "cut.png", PngPixels::rgb);
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message().find("cut.png"), std::string::npos);
}

TEST(PrintPng, AHeaderClaimingMorePixelsThanItsFileIsRefusedBeforeAllocating) {
  ae::test::TempDir dir;
  cv::Mat rgb(64, 64, CV_32FC3, cv::Scalar::all(0.5));
  auto png = encode_png_rgb(rgb, 0);
  ASSERT_TRUE(png.ok());
  std::string bytes = *png;
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  for (const int at : {16, 20}) {  // width, height: 30000 each (2.7 GB of pixels)
    bytes[at] = 0, bytes[at + 1] = 0, bytes[at + 2] = char(0x75), bytes[at + 3] = char(0x30);
  }
  const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17);
  for (int k = 0; k < 4; ++k) bytes[29 + k] = static_cast<char>((crc >> (24 - 8 * k)) & 0xFF);
  std::ofstream(dir / "huge.png", std::ios::binary) << bytes;
  auto huge = read_png(dir / "huge.png", PngPixels::rgb);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message().find("30000 x 30000 pixels is more than its"), std::string::npos)
      << huge.error().message();
  EXPECT_EQ(huge.error().kind(), ErrorKind::invalid_input);
}

TEST(PrintPng, StoresTheDpiInPhys) {
  cv::Mat rgb(4, 4, CV_32FC3, cv::Scalar(1, 1, 1));
  auto png = encode_png_rgb(rgb, 300);
  ASSERT_TRUE(png.ok());
  const auto list = chunks(*png);
  ASSERT_GE(list.size(), 3U);
  EXPECT_EQ(list[0].type, "IHDR");
  EXPECT_EQ(list[1].type, "pHYs");  // must come before IDAT
  EXPECT_TRUE(list[1].crc_ok);
  ASSERT_EQ(list[1].data.size(), 9U);
  EXPECT_EQ(be32(list[1].data, 0), 11811U);  // 300 / 0.0254 = 11811.02 px per metre
  EXPECT_EQ(be32(list[1].data, 4), 11811U);
  EXPECT_EQ(list[1].data[8], 1);  // unit: metre
  EXPECT_EQ(list.back().type, "IEND");
  for (const auto& c : list) EXPECT_TRUE(c.crc_ok) << c.type;
  int phys = 0;
  for (const auto& c : list) phys += c.type == "pHYs" ? 1 : 0;
  EXPECT_EQ(phys, 1);
  // Still a PNG OpenCV reads.
  EXPECT_EQ(decode(*png, cv::IMREAD_UNCHANGED).size(), cv::Size(4, 4));
}

TEST(PrintPng, ZeroDpiWritesNoPhys) {
  auto png = encode_png_gray(cv::Mat(3, 3, CV_8UC1, cv::Scalar(7)), 0);
  ASSERT_TRUE(png.ok());
  for (const auto& c : chunks(*png)) EXPECT_NE(c.type, "pHYs");
}

TEST(PrintPng, GreyMasksFrom8BitAndFloat) {
  cv::Mat m8(2, 2, CV_8UC1, cv::Scalar(0));
  m8.at<std::uint8_t>(1, 1) = 255;
  auto a = encode_png_gray(m8, 150);
  ASSERT_TRUE(a.ok());
  const cv::Mat da = decode(*a, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(da.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(da, m8, cv::NORM_INF), 0);

  cv::Mat mf(1, 4, CV_32FC1);
  mf.at<float>(0, 0) = 0;
  mf.at<float>(0, 1) = 1;
  mf.at<float>(0, 2) = 2;  // clamped
  mf.at<float>(0, 3) = std::nanf("");
  auto b = encode_png_gray(mf);
  ASSERT_TRUE(b.ok());
  const cv::Mat db = decode(*b, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(db.type(), CV_8UC1);
  EXPECT_EQ(db.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(db.at<std::uint8_t>(0, 1), 255);
  EXPECT_EQ(db.at<std::uint8_t>(0, 2), 255);
  EXPECT_EQ(db.at<std::uint8_t>(0, 3), 0);
}

TEST(PrintPng, RejectsWrongTypesAndEmptyImages) {
  auto a = encode_png_rgb(cv::Mat(2, 2, CV_8UC3), 300);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message().find("expected a CV_32FC3 image"), std::string::npos);
  EXPECT_FALSE(encode_png_rgb(cv::Mat(), 300).ok());
  EXPECT_FALSE(encode_png_rgb(cv::Mat(2, 2, CV_32FC3), -1).ok());
  EXPECT_FALSE(encode_png_gray(cv::Mat(2, 2, CV_16UC1)).ok());
}

TEST(PrintPng, WritesFilesAndIsDeterministic) {
  ae::test::TempDir dir;
  cv::Mat rgb(16, 16, CV_32FC3);
  cv::randu(rgb, 0.0, 1.0);
  ASSERT_TRUE(write_png_rgb(dir / "a.png", rgb, 300).ok());
  ASSERT_TRUE(write_png_rgb(dir / "b.png", rgb, 300).ok());
  EXPECT_EQ(test::read_bytes(dir / "a.png"), test::read_bytes(dir / "b.png"));
  EXPECT_EQ(cv::imread((dir / "a.png").string()).size(), cv::Size(16, 16));
  ASSERT_TRUE(write_png_gray(dir / "mask.png", cv::Mat(8, 8, CV_8UC1, cv::Scalar(255)), 300).ok());
  auto bad = write_png_rgb(dir / "nope" / "c.png", rgb, 300);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("c.png"), std::string::npos);
}

}  // namespace
}  // namespace ae::print
